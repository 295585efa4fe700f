// Predicates written in C++: the door through which higher layers (the execution trace, the
// ARPLACE maps) answer Prolog queries from their own data structures.
//
//   prolog::define_native_predicate(rt, "entry", 2, [&table](prolog::PredicateCall& call)
//                                                        -> prolog::Answers {
//     if (call.bound(0)) {                       // key given: look it up, no scan
//       auto it = table.find(call.arg(0).as_fixnum());
//       if (it == table.end()) return nullptr;   // no answers
//       return prolog::answer_once([v = it->second](prolog::PredicateCall& c) {
//         return c.unify(1, arplan::Value::fixnum(v)); });
//     }
//     return [&table, it = table.begin()](prolog::PredicateCall& c) mutable {
//       while (it != table.end()) {                // enumerate lazily, one answer per call
//         auto [k, v] = *it++;
//         if (c.unify(0, arplan::Value::fixnum(k)) && c.unify(1, arplan::Value::fixnum(v)))
//           return true;
//       }
//       return false;
//     };
//   });
//
// The opener runs once per call and sees the call's arguments; the Answers it returns is
// called once per answer wanted (on the first try and then on each backtrack into the call)
// and returns true after unifying the arguments with the next answer, false when there are
// no more. A failed unify undoes everything unified in that attempt, so a loop can simply try
// the next candidate. Bindings are undone by the engine between answers.
//
// Values from arg() live until the Answers function returns; keep C++ data, not Values,
// across answers (Lisp may run and collect garbage between them).
#pragma once

#include <functional>
#include <string_view>

#include "runtime/runtime.hpp"

namespace arplan::prolog {

class Machine;

class PredicateCall {
 public:
  PredicateCall(Machine& m, uint32_t args, int arity) : m_(m), args_(args), arity_(arity) {}
  int arity() const { return arity_; }
  bool bound(int i) const;  // instantiated (not an unbound variable)
  bool ground(int i) const;
  Value arg(int i) const;  // as a Lisp value; unbound variables become ?_G symbols
  bool unify(int i, Value v);
  Ctx& cx() const;

 private:
  friend class Machine;
  Machine& m_;
  uint32_t args_;  // the argument cells, in the solver's store
  int arity_;
  size_t trail_mark_ = 0;
  uint32_t heap_mark_ = 0;
};

using Answers = std::function<bool(PredicateCall&)>;
using NativePredicate = std::function<Answers(PredicateCall&)>;

// Registers name/arity; it replaces an earlier native predicate of the same name and arity,
// and errors (a Lisp error) if that predicate already has Prolog clauses or is a builtin.
void define_native_predicate(Runtime& rt, std::string_view name, int arity, NativePredicate fn);

// An Answers that yields at most one answer: `try_answer` runs on the first call only.
Answers answer_once(std::function<bool(PredicateCall&)> try_answer);

}  // namespace arplan::prolog
