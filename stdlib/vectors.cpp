// One-dimensional arrays. Every vector is adjustable and has a fill pointer: the fill pointer is
// the size of its item vector, and vector-push fails only when the storage (its capacity) is
// full, while vector-push-extend grows it. The dimension reported is the length, since growth
// leaves spare capacity that no program asked for. Strings (character arrays) act the same.
#include <string>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/registry.hpp"
#include "stdlib/sequence.hpp"

namespace arplan {

namespace {

inline Value t(Ctx& cx) { return Value::object(cx.rt.sym.t); }
inline Value boolean(Ctx& cx, bool b) { return b ? t(cx) : Value::nil(); }
inline Value count_value(size_t n) { return Value::fixnum(static_cast<int64_t>(n)); }

bool is_array(Value v) { return v.is(Type::Vector) || v.is(Type::String); }
void check_array(Ctx& cx, Value v) {
  if (!is_array(v)) type_error(cx, v, "an array");
}

[[noreturn]] void index_error(Ctx& cx, size_t i, size_t len) {
  signal_error(cx, cx.rt.sym.type_error,
               "index " + std::to_string(i) + " is out of bounds for an array of length " +
                   std::to_string(len));
}

Value vector_(Ctx& cx, const Value* a, int n) {
  Value v = cx.rt.make_vector(static_cast<size_t>(n));
  auto& items = v.as<Vector>()->items;
  for (int i = 0; i < n; ++i) items[i] = a[i];
  return v;
}

// The dimension of a one-dimensional array: an integer, or a list of one integer.
size_t dimension_arg(Ctx& cx, Value dims) {
  if (dims.is_cons()) {
    if (!dims.as<Cons>()->cdr.is_nil()) {
      signal_error(cx, cx.rt.sym.type_error, "only one-dimensional arrays are supported");
    }
    dims = dims.as<Cons>()->car;
  }
  size_t n = index_arg(cx, dims);
  if (n > (size_t{1} << 32)) type_error(cx, dims, "an array dimension below 2^32");
  return n;
}

bool character_element_type(Value type) {
  std::string_view name = symbol_name(type);
  return name == "character" || name == "base-char" || name == "standard-char";
}

Value make_array_(Ctx& cx, const Value* a, int n) {
  size_t dim = dimension_arg(cx, a[0]);
  Keywords kw(
      cx, a, n, 1,
      {Kw::InitialElement, Kw::InitialContents, Kw::Adjustable, Kw::FillPointer, Kw::ElementType});
  Value fp = kw.get(Kw::FillPointer);
  size_t fill = dim;
  if (fp.is_fixnum()) {
    fill = index_arg(cx, fp);
    if (fill > dim) type_error(cx, fp, "a fill pointer no larger than the dimension");
  }
  Value contents = kw.get(Kw::InitialContents);
  if (kw.has(Kw::InitialContents) && seq_length(cx, contents) != dim) {
    signal_error(cx, cx.rt.sym.type_error,
                 ":initial-contents has " + std::to_string(seq_length(cx, contents)) +
                     " elements, not " + std::to_string(dim));
  }
  if (kw.has(Kw::InitialContents)) contents = indexable(cx, contents);
  if (character_element_type(kw.get(Kw::ElementType))) {
    char c = kw.has(Kw::InitialElement) ? string_byte(cx, kw.get(Kw::InitialElement)) : ' ';
    Value s = cx.rt.make_string(std::string(dim, c));
    std::string& d = s.as<String>()->data;
    if (kw.has(Kw::InitialContents)) {
      for (size_t i = 0; i < dim; ++i) d[i] = string_byte(cx, array_elt(contents, i));
    }
    d.resize(fill);
    return s;
  }
  cx.rt.reserve(cx, dim * sizeof(Value));
  Value v = cx.rt.make_vector(dim, kw.get(Kw::InitialElement));
  auto& items = v.as<Vector>()->items;
  if (kw.has(Kw::InitialContents)) {
    for (size_t i = 0; i < dim; ++i) items[i] = array_elt(contents, i);
  }
  items.resize(fill);  // keeps the capacity: the dimension
  return v;
}

Value aref_(Ctx& cx, const Value* a, int) {
  Value v = a[0];
  size_t i = index_arg(cx, a[1]);
  if (v.is(Type::Vector)) {
    const auto& items = v.as<Vector>()->items;
    if (i >= items.size()) index_error(cx, i, items.size());
    return items[i];
  }
  check_array(cx, v);
  const std::string& d = v.as<String>()->data;
  if (i >= d.size()) index_error(cx, i, d.size());
  return char_value(d[i]);
}

Value aset_(Ctx& cx, const Value* a, int) {
  Value v = a[0];
  size_t i = index_arg(cx, a[1]);
  if (v.is(Type::Vector)) {
    auto& items = v.as<Vector>()->items;
    if (i >= items.size()) index_error(cx, i, items.size());
    return items[i] = a[2];
  }
  check_array(cx, v);
  std::string& d = v.as<String>()->data;
  if (i >= d.size()) index_error(cx, i, d.size());
  d[i] = string_byte(cx, a[2]);
  return a[2];
}

Value svref_(Ctx& cx, const Value* a, int n) {
  if (!a[0].is(Type::Vector)) type_error(cx, a[0], "a simple vector");
  return aref_(cx, a, n);
}

Value vector_push_(Ctx& cx, const Value* a, int) {
  Value v = a[1];
  if (v.is(Type::Vector)) {
    auto& items = v.as<Vector>()->items;
    if (items.size() >= items.capacity()) return Value::nil();
    items.push_back(a[0]);
    return count_value(items.size() - 1);
  }
  check_array(cx, v);
  std::string& d = v.as<String>()->data;
  char c = string_byte(cx, a[0]);
  if (d.size() >= d.capacity()) return Value::nil();
  d.push_back(c);
  return count_value(d.size() - 1);
}

Value vector_push_extend_(Ctx& cx, const Value* a, int n) {
  Value v = a[1];
  size_t extension = n > 2 ? index_arg(cx, a[2]) : 0;
  if (v.is(Type::Vector)) {
    auto& items = v.as<Vector>()->items;
    if (items.size() == items.capacity() && extension > 0) items.reserve(items.size() + extension);
    items.push_back(a[0]);
    cx.rt.heap().note_external(sizeof(Value));
    return count_value(items.size() - 1);
  }
  check_array(cx, v);
  std::string& d = v.as<String>()->data;
  d.push_back(string_byte(cx, a[0]));
  cx.rt.heap().note_external(1);
  return count_value(d.size() - 1);
}

Value vector_pop_(Ctx& cx, const Value* a, int) {
  Value v = a[0];
  if (v.is(Type::Vector)) {
    auto& items = v.as<Vector>()->items;
    if (items.empty()) signal_error(cx, cx.rt.sym.error, "vector-pop: the vector is empty");
    Value last = items.back();
    items.pop_back();
    return last;
  }
  check_array(cx, v);
  std::string& d = v.as<String>()->data;
  if (d.empty()) signal_error(cx, cx.rt.sym.error, "vector-pop: the string is empty");
  Value last = char_value(d.back());
  d.pop_back();
  return last;
}

Value fill_pointer_(Ctx& cx, const Value* a, int) {
  check_array(cx, a[0]);
  return count_value(array_length(a[0]));
}

// (setf fill-pointer): moving it up within the dimension exposes nil (or space) elements.
Value set_fill_pointer_(Ctx& cx, const Value* a, int) {
  Value v = a[0];
  check_array(cx, v);
  size_t fill = index_arg(cx, a[1]);
  if (v.is(Type::Vector)) {
    auto& items = v.as<Vector>()->items;
    if (fill > items.capacity()) type_error(cx, a[1], "a fill pointer within the dimension");
    items.resize(fill);
  } else {
    std::string& d = v.as<String>()->data;
    if (fill > d.capacity()) type_error(cx, a[1], "a fill pointer within the dimension");
    d.resize(fill, ' ');
  }
  return a[1];
}

Value array_dimension_(Ctx& cx, const Value* a, int) {
  check_array(cx, a[0]);
  if (as_fixnum(cx, a[1]) != 0) type_error(cx, a[1], "axis 0 of a one-dimensional array");
  return count_value(array_length(a[0]));
}
Value array_dimensions_(Ctx& cx, const Value* a, int) {
  check_array(cx, a[0]);
  return cx.rt.cons(count_value(array_length(a[0])), Value::nil());
}
Value array_total_size_(Ctx& cx, const Value* a, int) {
  check_array(cx, a[0]);
  return count_value(array_length(a[0]));
}
Value array_rank_(Ctx& cx, const Value* a, int) {
  check_array(cx, a[0]);
  return Value::fixnum(1);
}

Value adjust_array_(Ctx& cx, const Value* a, int n) {
  size_t dim = dimension_arg(cx, a[1]);
  Keywords kw(cx, a, n, 2,
              {Kw::InitialElement, Kw::FillPointer, Kw::ElementType, Kw::InitialContents});
  Value v = a[0];
  check_array(cx, v);
  Value fp = kw.get(Kw::FillPointer);
  size_t fill = fp.is_fixnum() ? index_arg(cx, fp) : dim;
  if (fill > dim) type_error(cx, fp, "a fill pointer no larger than the dimension");
  if (v.is(Type::Vector)) {
    auto& items = v.as<Vector>()->items;
    items.reserve(dim);
    items.resize(fill, kw.get(Kw::InitialElement));
    cx.rt.heap().note_external(dim * sizeof(Value));
  } else {
    std::string& d = v.as<String>()->data;
    char c = kw.has(Kw::InitialElement) ? string_byte(cx, kw.get(Kw::InitialElement)) : ' ';
    d.reserve(dim);
    d.resize(fill, c);
  }
  return v;
}

Value arrayp_(Ctx& cx, const Value* a, int) { return boolean(cx, is_array(a[0])); }
Value array_has_fill_pointer_p_(Ctx& cx, const Value* a, int) {
  check_array(cx, a[0]);
  return t(cx);
}

}  // namespace

void register_vectors(Runtime& rt) {
  rt.define_native("vector", vector_, Arity::at_least(0), "A new vector of the arguments.");
  rt.define_native("make-array", make_array_, Arity::at_least(1),
                   "(make-array SIZE &key initial-element initial-contents adjustable "
                   "fill-pointer element-type): a one-dimensional array; a string when the "
                   "element type is character.");
  rt.define_native("aref", aref_, 2, "(aref ARRAY INDEX): the element at INDEX.");
  rt.define_native("svref", svref_, 2, "(svref VECTOR INDEX): the element at INDEX.");
  rt.define_native("%aset", aset_, 3,
                   "(setf aref), (setf svref): (%aset ARRAY INDEX VALUE) returns VALUE.");
  rt.define_native("vector-push", vector_push_, 2,
                   "(vector-push ITEM VECTOR): stores at the fill pointer and advances it; nil "
                   "when the vector is full.");
  rt.define_native("vector-push-extend", vector_push_extend_, Arity(2, 3),
                   "(vector-push-extend ITEM VECTOR &optional EXTENSION): like vector-push, "
                   "growing the vector when full.");
  rt.define_native("vector-pop", vector_pop_, 1,
                   "Removes and returns the element before the fill pointer.");
  rt.define_native("fill-pointer", fill_pointer_, 1, "The vector's fill pointer (its length).");
  rt.define_native("%set-fill-pointer", set_fill_pointer_, 2,
                   "(setf fill-pointer): (%set-fill-pointer VECTOR N) returns N.");
  rt.define_native("array-dimension", array_dimension_, 2,
                   "(array-dimension ARRAY 0): the array's length.");
  rt.define_native("array-dimensions", array_dimensions_, 1, "The list of the array's sizes.");
  rt.define_native("array-total-size", array_total_size_, 1, "The array's size.");
  rt.define_native("array-rank", array_rank_, 1, "The number of dimensions: always 1.");
  rt.define_native("adjust-array", adjust_array_, Arity::at_least(2),
                   "(adjust-array ARRAY SIZE &key initial-element fill-pointer): resizes in "
                   "place.");
  rt.define_native("arrayp", arrayp_, 1, "True for a vector or string.");
  rt.define_native("array-has-fill-pointer-p", array_has_fill_pointer_p_, 1,
                   "True for every array here: all vectors have fill pointers.");
}

}  // namespace arplan
