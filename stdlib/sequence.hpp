// Generic access to sequences (lists, vectors, strings) for the sequence natives: length,
// indexed access, an ordered walk that roots its position, and building a result of a given
// sequence type.
#pragma once

#include <cstddef>
#include <string_view>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"

namespace arplan {

enum class SeqKind : uint8_t { List, Vector, String };

inline SeqKind seq_kind(Ctx& cx, Value s) {
  if (s.is_list()) return SeqKind::List;
  if (s.is(Type::Vector)) return SeqKind::Vector;
  if (s.is(Type::String)) return SeqKind::String;
  type_error(cx, s, "a sequence");
}

inline size_t seq_length(Ctx& cx, Value s) {
  switch (seq_kind(cx, s)) {
    case SeqKind::List:
      return list_length(cx, s);
    case SeqKind::Vector:
      return s.as<Vector>()->items.size();
    default:
      return s.as<String>()->data.size();
  }
}

inline Value char_value(char c) { return Value::character(static_cast<unsigned char>(c)); }

// Element i of a vector or string, or nil when a callback has shrunk it below i.
inline Value array_elt(Value s, size_t i) {
  if (s.is(Type::String)) {
    const std::string& d = s.as<String>()->data;
    return i < d.size() ? char_value(d[i]) : Value::nil();
  }
  const auto& items = s.as<Vector>()->items;
  return i < items.size() ? items[i] : Value::nil();
}
inline size_t array_length(Value s) {
  return s.is(Type::String) ? s.as<String>()->data.size() : s.as<Vector>()->items.size();
}

// The byte a character stores as in a string; strings hold bytes.
char string_byte(Ctx& cx, Value ch);

// A sequence as something indexable: vectors and strings as they are, lists copied into a new
// vector. Root the result if it is held across a call into Lisp.
Value indexable(Ctx& cx, Value s);

// Calls visit(i, elem) for i in [b.start, b.end), backwards when from_end, until it returns
// true. Safe when visit calls Lisp: the walk position is rooted and shrinking vectors end it.
template <class Visit>
void walk(Ctx& cx, Value seq, Bounds b, bool from_end, Visit&& visit) {
  StackMark mark(cx);
  if (seq.is_list()) {
    if (from_end) {
      seq = cx.push(indexable(cx, seq));
    } else {
      Value& p = cx.push(seq);
      for (size_t i = 0; i < b.start && p.is_cons(); ++i) p = p.as<Cons>()->cdr;
      for (size_t i = b.start; i < b.end && p.is_cons(); ++i) {
        Value e = p.as<Cons>()->car;
        p = p.as<Cons>()->cdr;
        if (visit(i, e)) return;
      }
      return;
    }
  }
  if (from_end) {
    for (size_t i = b.end; i-- > b.start;) {
      if (i >= array_length(seq)) continue;
      if (visit(i, array_elt(seq, i))) return;
    }
  } else {
    for (size_t i = b.start; i < b.end && i < array_length(seq); ++i) {
      if (visit(i, array_elt(seq, i))) return;
    }
  }
}

enum class ResultType : uint8_t { List, Vector, String, None };
// Reads a result-type specifier ('list 'vector 'string nil ...).
ResultType result_type(Ctx& cx, Value spec);
// Converts the elements of a list to the result type (the list itself for List).
Value list_to_result(Ctx& cx, Value list, ResultType type);

}  // namespace arplan
