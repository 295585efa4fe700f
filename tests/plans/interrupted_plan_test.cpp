// Ctrl-C during a plan (Interpreter::interrupt, as the REPL's SIGINT handler calls it): the
// whole run ends, every task evaporating with its cleanups run, even where the plan would
// retry a failure; the top-level plan signals `interrupted`, and the next plan runs normally.
#include <gtest/gtest.h>

#include <string>

#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {
namespace {

class InterruptedPlanTest : public ::testing::Test {
 protected:
  InterruptedPlanTest() {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    // Presses Ctrl-C once, the first time it is asked to, then takes `wait` seconds (or none).
    PlanRuntime::of(lisp.runtime()).register_process_module("ctrl-c", [this](Ctx& cx, Value a) {
      if (!pressed) lisp.interrupt();
      pressed = true;
      if (a.is_fixnum()) advance_time(cx, static_cast<double>(a.as_fixnum()));
      return Value::nil();
    });
    ev("(defvar *log* nil)");
  }
  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }
  std::string failure_of(std::string_view plan) {
    try {
      lisp.eval(plan);
    } catch (const Error& e) {
      return e.message();
    }
    ADD_FAILURE() << "no failure from " << plan;
    return "";
  }
  void expect_next_plan_runs() {
    EXPECT_EQ(ev("(top-level (par (wait-duration 2) (seq (wait-duration 1) (sim-time))))"),
              "(nil 1.0)");
    EXPECT_EQ(ev("(mapcar #'cdr (task-tree))"),
              "(:succeeded :succeeded :succeeded :succeeded :succeeded)");
  }

  Interpreter lisp;
  bool pressed = false;
};

// The plan retries every failure: were the interruption a failure, it would run on.
constexpr const char* kRetryingPlan =
    "(top-level (with-failure-handling ((plan-failure () (push :retry *log*) (retry)))"
    "  (par (progn (wait-duration 1) (pm-execute 'ctrl-c %s) (dotimes (i 100000) i) (wait-duration "
    "5))"
    "       (unwind-protect (wait-duration 1000) (push :cleanup *log*)))))";

std::string retrying_plan(const char* module_argument) {
  char text[512];
  std::snprintf(text, sizeof text, kRetryingPlan, module_argument);
  return text;
}

TEST_F(InterruptedPlanTest, AnInterruptReachingATaskEvaporatesTheWholeRun) {
  // The module answers at once; the task's own Lisp loop meets the interruption.
  const std::string message = failure_of(retrying_plan("nil"));
  EXPECT_EQ(message.rfind("interrupted at t=1.000000 s of the plan", 0), 0u) << message;
  EXPECT_EQ(ev("*log*"), "(:cleanup)");
  EXPECT_EQ(ev("(mapcar #'cdr (task-tree))"), "(:evaporated :failed :evaporated)");
  expect_next_plan_runs();
}

TEST_F(InterruptedPlanTest, AnInterruptWhileEveryTaskWaitsEvaporatesTheWholeRun) {
  // The module waits 3 s: no Lisp runs until then, the scheduler itself sees the interruption.
  const std::string message = failure_of(retrying_plan("3"));
  EXPECT_EQ(message.rfind("interrupted at t=1.000000 s of the plan", 0), 0u) << message;
  EXPECT_EQ(ev("*log*"), "(:cleanup)");
  expect_next_plan_runs();
}

TEST_F(InterruptedPlanTest, TheInterruptionIsNotAnErrorAPlanCanIgnore) {
  EXPECT_EQ(ev("(handler-case (top-level (seq (pm-execute 'ctrl-c 1) (wait-duration 9)))"
               "  (error () :error) (interrupted () :interrupted))"),
            ":interrupted");
  expect_next_plan_runs();
}

}  // namespace
}  // namespace arplan::plans
