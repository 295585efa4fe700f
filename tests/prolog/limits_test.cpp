// The runtime's limits hold inside proofs: the step budget ends a query that never stops, and
// the heap cap ends one whose terms grow without bound, each with the Lisp error the budget
// or cap signals elsewhere (the fuzzer's sandbox, the REPL's --max-steps).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <string_view>

#include "embedding/interpreter.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan {
namespace {

std::string error_of(Interpreter& lisp, std::string_view code) {
  try {
    lisp.eval(code);
  } catch (const Error& e) {
    return e.condition_type() + ": " + e.message();
  }
  return "no error";
}

// A fresh interpreter with the Prolog engine and the given limits (0: none).
std::unique_ptr<Interpreter> prolog_with(uint64_t steps, size_t heap) {
  Interpreter::Options o;
  o.limits.step_budget = steps;
  o.limits.heap_cap = heap;
  auto lisp = std::make_unique<Interpreter>(o);
  install_prolog(lisp->runtime());
  return lisp;
}

// Found writing fuzz/prolog_fuzzer: its seed hung (fuzz/regressions/prolog/step-budget-retry-loop).
TEST(PrologLimits, TheStepBudgetEndsABacktrackingLoopThatNeverCallsAPredicate) {
  auto lisp = prolog_with(300'000, 0);
  // between retries from its choicepoint and (fail) is compiled inline: no call in the loop.
  EXPECT_EQ(error_of(*lisp, "(prolog '(and (between 1 inf ?x) (fail)))").substr(0, 22),
            "step-budget-exhausted:");
}

TEST(PrologLimits, TheStepBudgetEndsARecursionLongBeforeTheDepthLimit) {
  auto lisp = prolog_with(300'000, 0);
  lisp->eval(
      "(def-fact-group loops () (<- (spin) (spin)) (<- (count ?n) (is ?m (+ ?n 1)) (count ?m)))");
  EXPECT_EQ(error_of(*lisp, "(prolog '(count 0) :depth-limit 1000000000)").substr(0, 22),
            "step-budget-exhausted:");
  EXPECT_EQ(error_of(*lisp, "(prolog '(spin) :depth-limit 1000000000)").substr(0, 22),
            "step-budget-exhausted:");
  // The budget is per evaluation: the next query has its own.
  EXPECT_EQ(lisp->print(lisp->eval("(force-ll (prolog '(between 1 3 ?x)))")),
            "(((?x . 1)) ((?x . 2)) ((?x . 3)))");
}

TEST(PrologLimits, TheHeapCapBoundsTheTermStore) {
  auto lisp = prolog_with(0, size_t{16} << 20);
  lisp->eval("(def-fact-group grow () (<- (grow ?x) (grow (f ?x ?x ?x))))");
  EXPECT_EQ(error_of(*lisp, "(prolog '(grow a) :depth-limit 1000000000)").substr(0, 15),
            "heap-exhausted:");
}

TEST(PrologLimits, TheHeapCapBoundsWhatFindallCollects) {
  auto lisp = prolog_with(0, size_t{16} << 20);
  // Each solution is copied out of the store, which backtracking then empties.
  EXPECT_EQ(error_of(*lisp, "(prolog '(findall (a b c d e f g h) (between 1 inf ?x) ?all))")
                .substr(0, 15),
            "heap-exhausted:");
}

}  // namespace
}  // namespace arplan
