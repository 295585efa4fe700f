// Parsing of keyword arguments and the :test/:key protocol (see keyword_args.hpp).
#include "stdlib/keyword_args.hpp"

#include <string>

namespace arplan {

namespace {

// Indexed by Kw.
constexpr std::string_view kNames[] = {
    "test",
    "test-not",
    "key",
    "from-end",
    "start",
    "end",
    "start1",
    "end1",
    "start2",
    "end2",
    "count",
    "initial-value",
    "initial-element",
    "initial-contents",
    "adjustable",
    "fill-pointer",
    "element-type",
    "junk-allowed",
    "radix",
    "size",
};
static_assert(std::size(kNames) == static_cast<size_t>(Kw::kNumKeywords));

bool is_native(Value f, NativeFn fn) { return f.is(Type::Native) && f.as<Native>()->fn == fn; }

}  // namespace

Keywords::Keywords(Ctx& cx, const Value* args, int nargs, int first,
                   std::initializer_list<Kw> allowed) {
  for (Value& v : values_) v = Value::unbound();
  if ((nargs - first) % 2 != 0)
    signal_error(cx, cx.rt.sym.program_error, "odd number of keyword arguments");
  for (int i = first; i < nargs; i += 2) {
    Value k = args[i];
    if (!k.is(Type::Symbol) || !k.as<Symbol>()->is_keyword()) type_error(cx, k, "a keyword");
    std::string_view name = k.as<Symbol>()->name;  // ":test"
    if (!name.empty() && name[0] == ':') name.remove_prefix(1);
    bool known = false;
    for (Kw a : allowed) {
      if (kNames[static_cast<int>(a)] == name) {
        Value& slot = values_[static_cast<int>(a)];
        if (slot.is_unbound()) slot = args[i + 1];
        known = true;
        break;
      }
    }
    if (!known) {
      signal_error(cx, cx.rt.sym.program_error, "unknown keyword argument :" + std::string(name));
    }
  }
}

Value function_designator(Ctx& cx, Value f) {
  if (is_function(f)) return f;
  if (f.is(Type::Symbol)) {
    Value v = f.as<Symbol>()->value;
    if (is_function(v)) return v;
    signal_error(cx, cx.rt.sym.undefined_function,
                 "undefined function " + std::string(symbol_name(f)));
  }
  type_error(cx, f, "a function");
}

size_t index_arg(Ctx& cx, Value v) {
  if (!v.is_fixnum() || v.as_fixnum() < 0) type_error(cx, v, "a non-negative integer");
  return static_cast<size_t>(v.as_fixnum());
}

Bounds resolve_bounds(Ctx& cx, Value start, Value end, size_t length) {
  size_t s = start.is_nil() ? 0 : index_arg(cx, start);
  size_t e = end.is_nil() ? length : index_arg(cx, end);
  if (e > length) {
    signal_error(
        cx, cx.rt.sym.type_error,
        ":end " + std::to_string(e) + " is beyond the sequence length " + std::to_string(length));
  }
  if (s > e) {
    signal_error(cx, cx.rt.sym.type_error,
                 ":start " + std::to_string(s) + " is after :end " + std::to_string(e));
  }
  return {s, e};
}

Matcher::Matcher(Ctx& cx, const Keywords& kw) {
  Value test = kw.get(Kw::Test), test_not = kw.get(Kw::TestNot);
  if (test.truthy() && test_not.truthy()) {
    signal_error(cx, cx.rt.sym.program_error, "both :test and :test-not given");
  }
  init(cx, test_not.truthy() ? test_not : test, test_not.truthy(), kw.get(Kw::Key));
}

Matcher::Matcher(Ctx& cx, Value test, bool negate, Value key) { init(cx, test, negate, key); }

void Matcher::init(Ctx& cx, Value test, bool negate, Value key) {
  negate_ = negate;
  key_ = Predicate::key_fn(cx, key);
  if (test.is_nil()) {
    kind_ = Kind::Eql;
    return;
  }
  fn_ = function_designator(cx, test);
  if (is_native(fn_, natives::eq)) {
    kind_ = Kind::Eq;
  } else if (is_native(fn_, natives::eql)) {
    kind_ = Kind::Eql;
  } else if (is_native(fn_, natives::equal)) {
    kind_ = Kind::Equal;
  } else if (is_native(fn_, natives::equalp)) {
    kind_ = Kind::Equalp;
  } else {
    kind_ = Kind::Lisp;
  }
}

Value Predicate::key_fn(Ctx& cx, Value key) {
  if (key.is_nil()) return key;
  Value f = function_designator(cx, key);
  return is_native(f, natives::identity) ? Value::nil() : f;
}

}  // namespace arplan
