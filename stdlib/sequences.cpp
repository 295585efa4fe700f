// The generic sequence functions over lists, vectors and strings: access, searching, counting,
// removing and substituting, reduce, the mapping predicates, map, concatenate and coerce.
// Searching and ordering (search, mismatch, sort) live in sequence_order.cpp.
#include <algorithm>
#include <string>
#include <vector>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/list_builder.hpp"
#include "stdlib/registry.hpp"
#include "stdlib/sequence.hpp"

namespace arplan {

char string_byte(Ctx& cx, Value ch) {
  if (!ch.is_char()) type_error(cx, ch, "a character");
  if (ch.as_char() > 255) type_error(cx, ch, "a character that fits a string byte");
  return static_cast<char>(ch.as_char());
}

Value indexable(Ctx& cx, Value s) {
  if (!s.is_list()) {
    seq_kind(cx, s);
    return s;
  }
  Value v = cx.rt.make_vector(0);
  auto& items = v.as<Vector>()->items;
  items.reserve(list_length(cx, s));
  for (Value p = s; p.is_cons(); p = p.as<Cons>()->cdr) items.push_back(p.as<Cons>()->car);
  return v;
}

ResultType result_type(Ctx& cx, Value spec) {
  std::string_view name = symbol_name(spec);
  if (spec.is_cons()) name = symbol_name(spec.as<Cons>()->car);  // (vector t), (string 3)...
  if (name == "list" || name == "cons") return ResultType::List;
  if (name == "vector" || name == "simple-vector" || name == "array" || name == "simple-array") {
    return ResultType::Vector;
  }
  if (name == "string" || name == "simple-string" || name == "base-string") {
    return ResultType::String;
  }
  if (spec.is_nil()) return ResultType::None;
  type_error(cx, spec, "a sequence type (list, vector or string)");
}

Value list_to_result(Ctx& cx, Value list, ResultType type) {
  switch (type) {
    case ResultType::List:
      return list;
    case ResultType::None:
      return Value::nil();
    case ResultType::Vector: {
      Value v = cx.rt.make_vector(0);
      auto& items = v.as<Vector>()->items;
      for (Value p = list; p.is_cons(); p = p.as<Cons>()->cdr) items.push_back(p.as<Cons>()->car);
      return v;
    }
    case ResultType::String: {
      std::string s;
      for (Value p = list; p.is_cons(); p = p.as<Cons>()->cdr) {
        s.push_back(string_byte(cx, p.as<Cons>()->car));
      }
      return cx.rt.make_string(s);
    }
  }
  return Value::nil();
}

namespace {

inline Value t(Ctx& cx) { return Value::object(cx.rt.sym.t); }
inline Value boolean(Ctx& cx, bool b) { return b ? t(cx) : Value::nil(); }

Value length_(Ctx& cx, const Value* a, int) {
  Value s = a[0];
  if (s.is(Type::Vector)) return Value::fixnum(static_cast<int64_t>(s.as<Vector>()->items.size()));
  if (s.is(Type::String)) return Value::fixnum(static_cast<int64_t>(s.as<String>()->data.size()));
  return Value::fixnum(static_cast<int64_t>(seq_length(cx, s)));
}

[[noreturn]] void index_error(Ctx& cx, size_t i, size_t len) {
  signal_error(cx, cx.rt.sym.type_error,
               "index " + std::to_string(i) + " is out of bounds for a sequence of length " +
                   std::to_string(len));
}

Value elt_(Ctx& cx, const Value* a, int) {
  size_t i = index_arg(cx, a[1]);
  Value s = a[0];
  if (s.is_list()) {
    Value p = s;
    for (size_t k = 0; k < i && p.is_cons(); ++k) p = p.as<Cons>()->cdr;
    if (!p.is_cons()) index_error(cx, i, list_length(cx, s));
    return p.as<Cons>()->car;
  }
  size_t len = seq_length(cx, s);
  if (i >= len) index_error(cx, i, len);
  return array_elt(s, i);
}

Value setelt_(Ctx& cx, const Value* a, int) {
  size_t i = index_arg(cx, a[1]);
  Value s = a[0];
  switch (seq_kind(cx, s)) {
    case SeqKind::List: {
      Value p = s;
      for (size_t k = 0; k < i && p.is_cons(); ++k) p = p.as<Cons>()->cdr;
      if (!p.is_cons()) index_error(cx, i, list_length(cx, s));
      return p.as<Cons>()->car = a[2];
    }
    case SeqKind::Vector: {
      auto& items = s.as<Vector>()->items;
      if (i >= items.size()) index_error(cx, i, items.size());
      return items[i] = a[2];
    }
    case SeqKind::String: {
      std::string& d = s.as<String>()->data;
      if (i >= d.size()) index_error(cx, i, d.size());
      d[i] = string_byte(cx, a[2]);
      return a[2];
    }
  }
  return a[2];
}

// A fresh sequence of seq's kind holding elements [b.start, b.end).
Value subsequence(Ctx& cx, Value s, Bounds b) {
  switch (seq_kind(cx, s)) {
    case SeqKind::List: {
      StackMark mark(cx);
      ListBuilder out(cx);
      Value p = s;
      for (size_t i = 0; i < b.start; ++i) p = p.as<Cons>()->cdr;
      for (size_t i = b.start; i < b.end; ++i, p = p.as<Cons>()->cdr) out.add(p.as<Cons>()->car);
      return out.finish();
    }
    case SeqKind::Vector: {
      const auto& items = s.as<Vector>()->items;
      Value v = cx.rt.make_vector(b.end - b.start);
      std::copy(items.begin() + b.start, items.begin() + b.end, v.as<Vector>()->items.begin());
      return v;
    }
    case SeqKind::String:
      return cx.rt.make_string(
          std::string_view(s.as<String>()->data).substr(b.start, b.end - b.start));
  }
  return Value::nil();
}

Value subseq_(Ctx& cx, const Value* a, int n) {
  Bounds b = resolve_bounds(cx, a[1], n > 2 ? a[2] : Value::nil(), seq_length(cx, a[0]));
  return subsequence(cx, a[0], b);
}
Value copy_seq_(Ctx& cx, const Value* a, int) {
  return subsequence(cx, a[0], {0, seq_length(cx, a[0])});
}

Value reverse_(Ctx& cx, const Value* a, int) {
  Value s = a[0];
  switch (seq_kind(cx, s)) {
    case SeqKind::List: {
      list_length(cx, s);  // rejects circular lists before consing without end
      Value r, p = s;
      for (; p.is_cons(); p = p.as<Cons>()->cdr) r = cx.rt.cons(p.as<Cons>()->car, r);
      if (!p.is_nil()) type_error(cx, s, "a proper list");
      return r;
    }
    case SeqKind::Vector: {
      const auto& items = s.as<Vector>()->items;
      Value v = cx.rt.make_vector(items.size());
      std::reverse_copy(items.begin(), items.end(), v.as<Vector>()->items.begin());
      return v;
    }
    case SeqKind::String: {
      const std::string& d = s.as<String>()->data;
      return cx.rt.make_string(std::string(d.rbegin(), d.rend()));
    }
  }
  return s;
}

Value nreverse_(Ctx& cx, const Value* a, int) {
  Value s = a[0];
  switch (seq_kind(cx, s)) {
    case SeqKind::List: {
      list_length(cx, s);  // refuse dotted and circular lists before relinking anything
      Value prev, p = s;
      while (p.is_cons()) {
        Cons* c = p.as<Cons>();
        Value next = c->cdr;
        c->cdr = prev;
        prev = p;
        p = next;
      }
      return prev;
    }
    case SeqKind::Vector: {
      auto& items = s.as<Vector>()->items;
      std::reverse(items.begin(), items.end());
      return s;
    }
    case SeqKind::String: {
      std::string& d = s.as<String>()->data;
      std::reverse(d.begin(), d.end());
      return s;
    }
  }
  return s;
}

Bounds bounds_kw(Ctx& cx, Value seq, const Keywords& kw) {
  return resolve_bounds(cx, kw.get(Kw::Start), kw.get(Kw::End), seq_length(cx, seq));
}

// --- find, position, count
enum class Want { Find, Position, Count };

template <Want W, class Hit>
Value search_seq(Ctx& cx, Value seq, const Keywords& kw, Hit&& hit) {
  Bounds b = bounds_kw(cx, seq, kw);
  int64_t found_index = -1, count = 0;
  Value found;
  walk(cx, seq, b, kw.get(Kw::FromEnd).truthy(), [&](size_t i, Value e) {
    if (!hit(e)) return false;
    found = e;
    found_index = static_cast<int64_t>(i);
    ++count;
    return W != Want::Count;
  });
  if constexpr (W == Want::Count) return Value::fixnum(count);
  if (found_index < 0) return Value::nil();
  return W == Want::Find ? found : Value::fixnum(found_index);
}

template <Want W>
Value item_search(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot, Kw::Key, Kw::FromEnd, Kw::Start, Kw::End});
  Matcher m(cx, kw);
  return search_seq<W>(cx, a[1], kw, [&](Value e) { return m.match(cx, a[0], e); });
}
template <Want W, bool Negate>
Value pred_search(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Key, Kw::FromEnd, Kw::Start, Kw::End});
  Predicate pred(cx, a[0], Negate, kw.get(Kw::Key));
  return search_seq<W>(cx, a[1], kw, [&](Value e) { return pred(cx, e); });
}

// --- remove, delete, substitute. First choose the elements (which may call Lisp), then
// build the result (which does not).
template <class Hit>
std::vector<bool> choose(Ctx& cx, Value seq, const Keywords& kw, Bounds b, Hit&& hit,
                         size_t* chosen) {
  std::vector<bool> mask(b.end - b.start);
  size_t limit = SIZE_MAX;
  if (kw.get(Kw::Count).truthy()) {
    Value c = kw.get(Kw::Count);
    limit = as_fixnum(cx, c) < 0 ? 0 : static_cast<size_t>(c.as_fixnum());
  }
  *chosen = 0;
  if (limit == 0) return mask;
  walk(cx, seq, b, kw.get(Kw::FromEnd).truthy(), [&](size_t i, Value e) {
    if (!hit(e)) return false;
    mask[i - b.start] = true;
    return ++*chosen >= limit;
  });
  return mask;
}

// seq without the chosen elements, or with them replaced by `replacement` when substituting.
Value rebuild(Ctx& cx, Value seq, Bounds b, const std::vector<bool>& mask, bool substitute,
              Value replacement) {
  auto chosen = [&](size_t i) { return i >= b.start && i < b.end && mask[i - b.start]; };
  switch (seq_kind(cx, seq)) {
    case SeqKind::List: {
      StackMark mark(cx);
      ListBuilder out(cx);
      size_t i = 0;
      for (Value p = seq; p.is_cons(); p = p.as<Cons>()->cdr, ++i) {
        if (!chosen(i)) {
          out.add(p.as<Cons>()->car);
        } else if (substitute) {
          out.add(replacement);
        }
      }
      return out.finish();
    }
    case SeqKind::Vector: {
      Value v = cx.rt.make_vector(0);
      auto& out = v.as<Vector>()->items;
      const auto& in = seq.as<Vector>()->items;
      for (size_t i = 0; i < in.size(); ++i) {
        if (!chosen(i)) {
          out.push_back(in[i]);
        } else if (substitute) {
          out.push_back(replacement);
        }
      }
      return v;
    }
    case SeqKind::String: {
      char r = substitute ? string_byte(cx, replacement) : 0;
      const std::string& in = seq.as<String>()->data;
      std::string out;
      for (size_t i = 0; i < in.size(); ++i) {
        if (!chosen(i)) {
          out.push_back(in[i]);
        } else if (substitute) {
          out.push_back(r);
        }
      }
      return cx.rt.make_string(out);
    }
  }
  return seq;
}

constexpr std::initializer_list<Kw> kRemoveKeys = {Kw::Test,  Kw::TestNot, Kw::Key,  Kw::FromEnd,
                                                   Kw::Start, Kw::End,     Kw::Count};
constexpr std::initializer_list<Kw> kRemoveIfKeys = {Kw::Key, Kw::FromEnd, Kw::Start, Kw::End,
                                                     Kw::Count};

Value remove_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, kRemoveKeys);
  Matcher m(cx, kw);
  Bounds b = bounds_kw(cx, a[1], kw);
  size_t chosen;
  auto mask = choose(
      cx, a[1], kw, b, [&](Value e) { return m.match(cx, a[0], e); }, &chosen);
  return chosen == 0 ? a[1] : rebuild(cx, a[1], b, mask, false, Value::nil());
}
template <bool Negate>
Value remove_if(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, kRemoveIfKeys);
  Predicate pred(cx, a[0], Negate, kw.get(Kw::Key));
  Bounds b = bounds_kw(cx, a[1], kw);
  size_t chosen;
  auto mask = choose(
      cx, a[1], kw, b, [&](Value e) { return pred(cx, e); }, &chosen);
  return chosen == 0 ? a[1] : rebuild(cx, a[1], b, mask, false, Value::nil());
}
Value substitute_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 3, kRemoveKeys);
  Matcher m(cx, kw);
  Bounds b = bounds_kw(cx, a[2], kw);
  size_t chosen;
  auto mask = choose(
      cx, a[2], kw, b, [&](Value e) { return m.match(cx, a[1], e); }, &chosen);
  return chosen == 0 ? a[2] : rebuild(cx, a[2], b, mask, true, a[0]);
}
template <bool Negate>
Value substitute_if(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 3, kRemoveIfKeys);
  Predicate pred(cx, a[1], Negate, kw.get(Kw::Key));
  Bounds b = bounds_kw(cx, a[2], kw);
  size_t chosen;
  auto mask = choose(
      cx, a[2], kw, b, [&](Value e) { return pred(cx, e); }, &chosen);
  return chosen == 0 ? a[2] : rebuild(cx, a[2], b, mask, true, a[0]);
}

// Keeps the last of equal elements, or the first with :from-end, as Common Lisp does.
Value remove_duplicates_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 1, {Kw::Test, Kw::TestNot, Kw::Key, Kw::FromEnd, Kw::Start, Kw::End});
  Matcher m(cx, kw);
  bool from_end = kw.get(Kw::FromEnd).truthy();
  StackMark mark(cx);
  Value view = cx.push(indexable(cx, a[0]));
  Bounds b = bounds_kw(cx, a[0], kw);
  std::vector<bool> mask(b.end - b.start);
  size_t removed = 0;
  for (size_t i = b.start; i < b.end; ++i) {
    size_t lo = from_end ? b.start : i + 1, hi = from_end ? i : b.end;
    for (size_t j = lo; j < hi; ++j) {
      if (from_end && mask[j - b.start]) continue;
      Value earlier = array_elt(view, from_end ? j : i), later = array_elt(view, from_end ? i : j);
      if (m.match_both(cx, earlier, later)) {
        mask[i - b.start] = true;
        ++removed;
        break;
      }
    }
  }
  return removed == 0 ? a[0] : rebuild(cx, a[0], b, mask, false, Value::nil());
}

Value reduce_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Key, Kw::FromEnd, Kw::Start, Kw::End, Kw::InitialValue});
  Value fn = function_designator(cx, a[0]);
  Value key = Predicate::key_fn(cx, kw.get(Kw::Key));
  bool from_end = kw.get(Kw::FromEnd).truthy();
  Bounds b = bounds_kw(cx, a[1], kw);
  StackMark mark(cx);
  Value& acc = cx.push(kw.get(Kw::InitialValue));
  bool have = kw.has(Kw::InitialValue);
  if (!have && b.start == b.end) return cx.call(fn, nullptr, 0);
  walk(cx, a[1], b, from_end, [&](size_t, Value e) {
    Value k = key.is_nil() ? e : call1(cx, key, e);
    if (!have) {
      acc = k;
      have = true;
    } else {
      acc = from_end ? call2(cx, fn, k, acc) : call2(cx, fn, acc, k);
    }
    return false;
  });
  return acc;
}

// --- some, every, notany, notevery, map: walk several sequences in step, shortest first.
// Positions (the list tails) live on the value stack; the index serves vectors and strings.
class Lockstep {
 public:
  Lockstep(Ctx& cx, const Value* seqs, int n) : n_(n) {
    pos_ = cx.sp;
    for (int i = 0; i < n; ++i) {
      seq_kind(cx, seqs[i]);
      cx.push(seqs[i]);
    }
    argv_ = cx.sp;
    for (int i = 0; i < n; ++i) cx.push(Value::nil());
  }
  // Fills the argument slots with the next elements; false when a sequence has run out.
  bool next() {
    for (int i = 0; i < n_; ++i) {
      Value& p = pos_[i];
      if (p.is_list()) {
        if (!p.is_cons()) return false;
        argv_[i] = p.as<Cons>()->car;
        p = p.as<Cons>()->cdr;
      } else {
        if (index_ >= array_length(p)) return false;
        argv_[i] = array_elt(p, index_);
      }
    }
    ++index_;
    return true;
  }
  Value* args() const { return argv_; }
  int count() const { return n_; }

 private:
  int n_;
  Value* pos_;
  Value* argv_;
  size_t index_ = 0;
};

enum class Quantifier { Some, Every, Notany, Notevery };

template <Quantifier Q>
Value quantifier(Ctx& cx, const Value* a, int n) {
  StackMark mark(cx);
  Value& fn = cx.push(function_designator(cx, a[0]));
  Lockstep step(cx, a + 1, n - 1);
  while (step.next()) {
    Value r = cx.call(fn, step.args(), step.count());
    if constexpr (Q == Quantifier::Some) {
      if (r.truthy()) return r;
    } else if constexpr (Q == Quantifier::Every) {
      if (!r.truthy()) return Value::nil();
    } else if constexpr (Q == Quantifier::Notany) {
      if (r.truthy()) return Value::nil();
    } else {
      if (!r.truthy()) return t(cx);
    }
  }
  return Q == Quantifier::Some || Q == Quantifier::Notevery ? Value::nil() : t(cx);
}

Value map_(Ctx& cx, const Value* a, int n) {
  ResultType type = result_type(cx, a[0]);
  StackMark mark(cx);
  Value& fn = cx.push(function_designator(cx, a[1]));
  ListBuilder out(cx);
  Lockstep step(cx, a + 2, n - 2);
  while (step.next()) {
    Value r = cx.call(fn, step.args(), step.count());
    if (type != ResultType::None) out.add(r);
  }
  return list_to_result(cx, out.finish(), type);
}

Value concatenate_(Ctx& cx, const Value* a, int n) {
  ResultType type = result_type(cx, a[0]);
  if (type == ResultType::String) {
    std::string s;
    for (int i = 1; i < n; ++i) {
      if (a[i].is(Type::String)) {
        s += a[i].as<String>()->data;
      } else {
        walk(cx, a[i], {0, seq_length(cx, a[i])}, false, [&](size_t, Value e) {
          s.push_back(string_byte(cx, e));
          return false;
        });
      }
    }
    return cx.rt.make_string(s);
  }
  StackMark mark(cx);
  ListBuilder out(cx);
  for (int i = 1; i < n; ++i) {
    walk(cx, a[i], {0, seq_length(cx, a[i])}, false, [&](size_t, Value e) {
      out.add(e);
      return false;
    });
  }
  return list_to_result(cx, out.finish(), type);
}

Value coerce_(Ctx& cx, const Value* a, int) {
  Value x = a[0], spec = a[1];
  std::string_view name = symbol_name(spec);
  if (name == "t") return x;
  if (name == "character") {
    if (x.is_char()) return x;
    std::string_view s = x.is(Type::String) ? std::string_view(x.as<String>()->data)
                         : x.is_symbol()    ? symbol_name(x)
                                            : std::string_view();
    if (s.size() == 1) return char_value(s[0]);
    type_error(cx, x, "a character designator");
  }
  if (name == "float" || name == "single-float" || name == "double-float" || name == "real" ||
      name == "number") {
    if (name == "real" || name == "number" || x.is(Type::Float)) {
      if (!x.is_number()) type_error(cx, x, "a number");
      return x;
    }
    return cx.rt.make_float(as_double(cx, x));
  }
  if (name == "integer" || name == "fixnum") {
    if (!x.is_fixnum()) type_error(cx, x, "an integer");
    return x;
  }
  if (name == "function") return function_designator(cx, x);
  ResultType type = result_type(cx, spec);
  if (type == ResultType::None) type_error(cx, spec, "a type to coerce to");
  if ((type == ResultType::List && x.is_list()) ||
      (type == ResultType::Vector && x.is(Type::Vector)) ||
      (type == ResultType::String && x.is(Type::String))) {
    return x;
  }
  StackMark mark(cx);
  ListBuilder out(cx);
  walk(cx, x, {0, seq_length(cx, x)}, false, [&](size_t, Value e) {
    out.add(e);
    return false;
  });
  return list_to_result(cx, out.finish(), type);
}

Value fill_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Start, Kw::End});
  Value s = a[0];
  Bounds b = bounds_kw(cx, s, kw);
  switch (seq_kind(cx, s)) {
    case SeqKind::List: {
      Value p = s;
      for (size_t i = 0; i < b.end; ++i, p = p.as<Cons>()->cdr) {
        if (i >= b.start) p.as<Cons>()->car = a[1];
      }
      break;
    }
    case SeqKind::Vector: {
      auto& items = s.as<Vector>()->items;
      std::fill(items.begin() + b.start, items.begin() + b.end, a[1]);
      break;
    }
    case SeqKind::String: {
      std::string& d = s.as<String>()->data;
      std::fill(d.begin() + b.start, d.begin() + b.end, string_byte(cx, a[1]));
      break;
    }
  }
  return s;
}

Value replace_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Start1, Kw::End1, Kw::Start2, Kw::End2});
  Value target = a[0];
  Bounds b1 = resolve_bounds(cx, kw.get(Kw::Start1), kw.get(Kw::End1), seq_length(cx, target));
  Bounds b2 = resolve_bounds(cx, kw.get(Kw::Start2), kw.get(Kw::End2), seq_length(cx, a[1]));
  size_t count = std::min(b1.end - b1.start, b2.end - b2.start);
  // Snapshot the source first so that replacing a sequence with itself is safe.
  std::vector<Value> src;
  src.reserve(count);
  walk(cx, a[1], {b2.start, b2.start + count}, false, [&](size_t, Value e) {
    src.push_back(e);
    return false;
  });
  Value args[3] = {target, Value::nil(), Value::nil()};
  if (target.is_list()) {
    Value p = target;
    for (size_t i = 0; i < b1.start; ++i) p = p.as<Cons>()->cdr;
    for (size_t i = 0; i < count; ++i, p = p.as<Cons>()->cdr) p.as<Cons>()->car = src[i];
    return target;
  }
  for (size_t i = 0; i < count; ++i) {
    args[1] = Value::fixnum(static_cast<int64_t>(b1.start + i));
    args[2] = src[i];
    setelt_(cx, args, 3);
  }
  return target;
}

}  // namespace

void register_sequences(Runtime& rt) {
  rt.define_native("length", length_, 1, "The number of elements of a sequence.");
  rt.define_native("elt", elt_, 2, "(elt SEQUENCE INDEX): the element at INDEX.");
  rt.define_native("%setelt", setelt_, 3,
                   "(setf elt): (%setelt SEQUENCE INDEX VALUE) returns VALUE.");
  rt.define_native("subseq", subseq_, Arity(2, 3),
                   "(subseq SEQUENCE START &optional END): a copy of that part.");
  rt.define_native("copy-seq", copy_seq_, 1, "A copy of a sequence.");
  rt.define_native("reverse", reverse_, 1, "A reversed copy of a sequence.");
  rt.define_native("nreverse", nreverse_, 1, "Reverses a sequence, reusing its storage.");
  rt.define_native("find", item_search<Want::Find>, Arity::at_least(2),
                   "The first element matching ITEM (:test :test-not :key :from-end :start :end).");
  rt.define_native("find-if", pred_search<Want::Find, false>, Arity::at_least(2),
                   "The first element satisfying PRED (:key :from-end :start :end).");
  rt.define_native("find-if-not", pred_search<Want::Find, true>, Arity::at_least(2),
                   "The first element failing PRED (:key :from-end :start :end).");
  rt.define_native("position", item_search<Want::Position>, Arity::at_least(2),
                   "The index of the first element matching ITEM, or nil.");
  rt.define_native("position-if", pred_search<Want::Position, false>, Arity::at_least(2),
                   "The index of the first element satisfying PRED, or nil.");
  rt.define_native("position-if-not", pred_search<Want::Position, true>, Arity::at_least(2),
                   "The index of the first element failing PRED, or nil.");
  rt.define_native("count", item_search<Want::Count>, Arity::at_least(2),
                   "The number of elements matching ITEM.");
  rt.define_native("count-if", pred_search<Want::Count, false>, Arity::at_least(2),
                   "The number of elements satisfying PRED.");
  rt.define_native("count-if-not", pred_search<Want::Count, true>, Arity::at_least(2),
                   "The number of elements failing PRED.");
  rt.define_native("remove", remove_, Arity::at_least(2),
                   "A copy without the elements matching ITEM (:test :key :count :from-end ...).");
  rt.define_native("remove-if", remove_if<false>, Arity::at_least(2),
                   "A copy without the elements satisfying PRED.");
  rt.define_native("remove-if-not", remove_if<true>, Arity::at_least(2),
                   "A copy with only the elements satisfying PRED.");
  rt.define_native("delete", remove_, Arity::at_least(2), "Like remove; may reuse the sequence.");
  rt.define_native("delete-if", remove_if<false>, Arity::at_least(2),
                   "Like remove-if; may reuse the sequence.");
  rt.define_native("delete-if-not", remove_if<true>, Arity::at_least(2),
                   "Like remove-if-not; may reuse the sequence.");
  rt.define_native("substitute", substitute_, Arity::at_least(3),
                   "(substitute NEW OLD SEQUENCE): a copy with OLD elements replaced by NEW.");
  rt.define_native("substitute-if", substitute_if<false>, Arity::at_least(3),
                   "(substitute-if NEW PRED SEQUENCE): replaces elements satisfying PRED.");
  rt.define_native("substitute-if-not", substitute_if<true>, Arity::at_least(3),
                   "(substitute-if-not NEW PRED SEQUENCE): replaces elements failing PRED.");
  rt.define_native("nsubstitute", substitute_, Arity::at_least(3),
                   "Like substitute; may reuse the sequence.");
  rt.define_native("remove-duplicates", remove_duplicates_, Arity::at_least(1),
                   "A copy without duplicates; keeps the last of each (the first with :from-end).");
  rt.define_native("delete-duplicates", remove_duplicates_, Arity::at_least(1),
                   "Like remove-duplicates; may reuse the sequence.");
  rt.define_native("reduce", reduce_, Arity::at_least(2),
                   "Combines the elements with FN (:key :from-end :start :end :initial-value).");
  rt.define_native("some", quantifier<Quantifier::Some>, Arity::at_least(2),
                   "The first true result of PRED over the sequences' elements, or nil.");
  rt.define_native("every", quantifier<Quantifier::Every>, Arity::at_least(2),
                   "True when PRED holds for every element.");
  rt.define_native("notany", quantifier<Quantifier::Notany>, Arity::at_least(2),
                   "True when PRED holds for no element.");
  rt.define_native("notevery", quantifier<Quantifier::Notevery>, Arity::at_least(2),
                   "True when PRED fails for some element.");
  rt.define_native("map", map_, Arity::at_least(3),
                   "(map RESULT-TYPE FN &rest SEQUENCES): FN's results as a list, vector or "
                   "string, or nil for a nil type.");
  rt.define_native("concatenate", concatenate_, Arity::at_least(1),
                   "(concatenate RESULT-TYPE &rest SEQUENCES): the elements of all, in order.");
  rt.define_native("coerce", coerce_, 2,
                   "Converts to a type: list, vector, string, character, float or function.");
  rt.define_native("fill", fill_, Arity::at_least(2),
                   "Stores ITEM into the elements of SEQUENCE (:start :end).");
  rt.define_native("replace", replace_, Arity::at_least(2),
                   "Copies elements of SEQ2 into SEQ1 (:start1 :end1 :start2 :end2).");
}

}  // namespace arplan
