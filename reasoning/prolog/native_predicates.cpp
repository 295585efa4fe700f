// Registration of C++ predicates, and `between`, the engine's own native predicate.
#include "reasoning/prolog/native_predicates.hpp"

#include <memory>

#include "reasoning/prolog/builtins.hpp"
#include "reasoning/prolog/database.hpp"

namespace arplan::prolog {

void define_native_predicate(Runtime& rt, std::string_view name, int arity, NativePredicate fn) {
  database_of(rt)->define_native(name, arity, std::move(fn));
}

Answers answer_once(std::function<bool(PredicateCall&)> try_answer) {
  return [try_answer = std::move(try_answer), done = false](PredicateCall& c) mutable {
    if (done) return false;
    done = true;
    return try_answer(c);
  };
}

namespace {

// (between LOW HIGH ?x): the integers LOW..HIGH in order; HIGH may be the symbol inf.
Answers between(PredicateCall& call) {
  Ctx& cx = call.cx();
  Value lo = call.arg(0), hi = call.arg(1);
  if (!lo.is_fixnum()) type_error(cx, lo, "an integer lower bound for between");
  bool infinite = hi.is(Type::Symbol) && symbol_name(hi) == "inf";
  if (!infinite && !hi.is_fixnum())
    type_error(cx, hi, "an integer upper bound (or inf) for between");
  int64_t from = lo.as_fixnum(), to = infinite ? kFixnumMax : hi.as_fixnum();
  if (call.bound(2)) {
    Value x = call.arg(2);
    if (!x.is_fixnum() || x.as_fixnum() < from || x.as_fixnum() > to) return nullptr;
    return answer_once([](PredicateCall&) { return true; });
  }
  return [next = from, to](PredicateCall& c) mutable {
    if (next > to) return false;
    return c.unify(2, Value::fixnum(next++));
  };
}

}  // namespace

void install_native_library(Database& db) { db.define_native("between", 3, between); }

}  // namespace arplan::prolog
