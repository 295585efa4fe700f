// Limits end in clear Lisp errors, never crashes: depth, C stack, step budget, heap cap,
// interrupts, and pathological reader input.
#include <gtest/gtest.h>

#include <string>

#include "embedding/interpreter.hpp"

namespace arplan {
namespace {

std::string error_of(Interpreter& lisp, const std::string& code) {
  try {
    lisp.eval(code, "limits.rpl");
  } catch (const Error& e) {
    return e.condition_type() + ": " + e.message();
  }
  return "no error";
}

TEST(Limits, HundredThousandDeepNonTailRecursionWorks) {
  Interpreter lisp;
  lisp.eval("(defun down (n) (if (= n 0) 0 (+ 1 (down (- n 1)))))");
  EXPECT_EQ(lisp.print(lisp.eval("(down 100000)")), "100000");
}

TEST(Limits, InfiniteRecursionIsAStackExhaustedError) {
  Interpreter lisp;
  lisp.eval("(defun forever (n) (+ 1 (forever n)))");
  EXPECT_EQ(error_of(lisp, "(forever 1)").rfind("stack-exhausted: stack exhausted", 0), 0u);
  EXPECT_EQ(lisp.print(lisp.eval("(+ 1 2)")), "3");  // the interpreter is still usable
}

TEST(Limits, DepthLimitIsConfigurable) {
  Interpreter::Options options;
  options.limits.max_depth = 500;
  Interpreter lisp(options);
  lisp.eval("(defun down (n) (if (= n 0) 0 (+ 1 (down (- n 1)))))");
  EXPECT_EQ(lisp.print(lisp.eval("(down 400)")), "400");
  EXPECT_NE(error_of(lisp, "(down 600)").find("deeper than 500 calls"), std::string::npos);
}

TEST(Limits, StepBudgetStopsARunawayLoop) {
  Interpreter::Options options;
  options.limits.step_budget = 100000;
  Interpreter lisp(options);
  EXPECT_EQ(error_of(lisp, "(loop)").rfind("step-budget-exhausted", 0), 0u);
  // The budget is per evaluation: the next one starts afresh.
  EXPECT_EQ(lisp.print(lisp.eval("(+ 1 2)")), "3");
}

TEST(Limits, HeapCapStopsRunawayAllocation) {
  Interpreter::Options options;
  options.limits.heap_cap = size_t{32} << 20;
  Interpreter lisp(options);
  EXPECT_EQ(
      error_of(lisp, "(let ((l nil)) (loop (push (list 1 2 3) l)))").rfind("heap-exhausted", 0),
      0u);
}

TEST(Limits, InterruptEndsTheEvaluation) {
  Interpreter lisp;
  lisp.define_native(
      "request-interrupt",
      [](Interpreter& in, const Args&) {
        in.interrupt();
        return in.nil();
      },
      0, "Asks for an interrupt, as Ctrl-C does.");
  EXPECT_EQ(error_of(lisp, "(progn (request-interrupt) (loop))"), "interrupted: interrupted");
  EXPECT_EQ(lisp.print(lisp.eval("(+ 1 2)")), "3");
}

TEST(Limits, HundredThousandNestedParenthesesDoNotCrash) {
  Interpreter lisp;
  std::string deep(100000, '(');
  deep += std::string(100000, ')');
  std::string quoted = "(quote " + deep + ")";
  std::string outcome;
  try {
    lisp.eval(quoted);
    outcome = "read";
  } catch (const Error& e) {
    outcome = e.condition_type();
  }
  EXPECT_TRUE(outcome == "read" || outcome == "stack-exhausted") << outcome;
  std::string unclosed(100000, '(');
  EXPECT_EQ(error_of(lisp, unclosed).rfind("end-of-file", 0), 0u);
}

}  // namespace
}  // namespace arplan
