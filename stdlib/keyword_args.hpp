// Keyword arguments of the list, sequence and hash-table natives (:test :key :start ...), and
// the :test/:key protocol they share. The common tests (eq, eql, equal, equalp) and the identity
// key run inline, without a call into Lisp, so `(member x l :test #'equal)` stays tight.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string_view>

#include "runtime/runtime.hpp"
#include "stdlib/registry.hpp"

namespace arplan {

enum class Kw : uint8_t {
  Test,
  TestNot,
  Key,
  FromEnd,
  Start,
  End,
  Start1,
  End1,
  Start2,
  End2,
  Count,
  InitialValue,
  InitialElement,
  InitialContents,
  Adjustable,
  FillPointer,
  ElementType,
  JunkAllowed,
  Radix,
  Size,
  kNumKeywords
};

class Keywords {
 public:
  // Parses args[first..nargs) as keyword/value pairs, accepting only the keywords in `allowed`.
  // The first occurrence of a keyword wins, as in Common Lisp.
  Keywords(Ctx& cx, const Value* args, int nargs, int first, std::initializer_list<Kw> allowed);

  bool has(Kw k) const { return !values_[static_cast<int>(k)].is_unbound(); }
  Value get(Kw k, Value fallback = Value::nil()) const {
    Value v = values_[static_cast<int>(k)];
    return v.is_unbound() ? fallback : v;
  }

 private:
  Value values_[static_cast<int>(Kw::kNumKeywords)];
};

// A function designator: a function, or a symbol whose global value is one (Lisp-1).
Value function_designator(Ctx& cx, Value f);

// A non-negative fixnum index, or a type error naming what was expected.
size_t index_arg(Ctx& cx, Value v);

struct Bounds {
  size_t start, end;
};
// Resolves :start/:end designators (nil end = the length) against a sequence of `length`.
Bounds resolve_bounds(Ctx& cx, Value start, Value end, size_t length);

// Calls into Lisp with the arguments on the value stack, so they stay rooted whatever the
// callee does (the rooting rule in runtime.hpp).
inline Value call1(Ctx& cx, Value fn, Value a) {
  StackMark mark(cx);
  Value* argv = &cx.push(a);
  return cx.call(fn, argv, 1);
}
inline Value call2(Ctx& cx, Value fn, Value a, Value b) {
  StackMark mark(cx);
  Value* argv = &cx.push(a);
  cx.push(b);
  return cx.call(fn, argv, 2);
}

// The :test/:test-not/:key protocol: match(item, elem) is (test item (key elem)).
class Matcher {
 public:
  Matcher(Ctx& cx, const Keywords& kw);
  Matcher(Ctx& cx, Value test, bool negate, Value key);

  Value key(Ctx& cx, Value elem) const { return key_.is_nil() ? elem : call1(cx, key_, elem); }
  bool test(Ctx& cx, Value item, Value keyed) const {
    bool r;
    switch (kind_) {
      case Kind::Eq:
        r = item == keyed;
        break;
      case Kind::Eql:
        r = eql(item, keyed);
        break;
      case Kind::Equal:
        r = equal(cx, item, keyed);
        break;
      case Kind::Equalp:
        r = equalp(cx, item, keyed);
        break;
      default:
        r = call2(cx, fn_, item, keyed).truthy();
        break;
    }
    return r != negate_;
  }
  bool match(Ctx& cx, Value item, Value elem) const { return test(cx, item, key(cx, elem)); }
  // (test (key x) (key y)), for functions that key both sides (search, mismatch, duplicates).
  bool match_both(Ctx& cx, Value x, Value y) const {
    if (key_.is_nil()) return test(cx, x, y);
    StackMark mark(cx);
    Value& kx = cx.push(key(cx, x));
    return match(cx, kx, y);
  }
  // Whether matching may call Lisp code (and so collect garbage).
  bool calls_lisp() const { return kind_ == Kind::Lisp || !key_.is_nil(); }

 private:
  void init(Ctx& cx, Value test, bool negate, Value key);
  enum class Kind : uint8_t { Eq, Eql, Equal, Equalp, Lisp };
  Kind kind_ = Kind::Eql;
  bool negate_ = false;
  Value fn_, key_;
};

// A one-argument predicate with an optional :key, for the -if/-if-not variants.
class Predicate {
 public:
  Predicate(Ctx& cx, Value pred, bool negate, Value key)
      : fn_(function_designator(cx, pred)), key_(key_fn(cx, key)), negate_(negate) {}
  bool operator()(Ctx& cx, Value elem) const {
    Value k = key_.is_nil() ? elem : call1(cx, key_, elem);
    return call1(cx, fn_, k).truthy() != negate_;
  }
  // nil for the identity key, so callers can skip the call.
  static Value key_fn(Ctx& cx, Value key);

 private:
  Value fn_, key_;
  bool negate_;
};

}  // namespace arplan
