// Process modules that fail around the runtime: a C++ exception (std or not), a Lisp error, a
// callback into Lisp that fails, and a module that does not answer within the plan's timeout.
// Each ends the plan with a plan failure naming the module and the task path, and the next plan
// runs as if nothing had happened.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {
namespace {

struct NotAStdException {};

class ProcessModuleFaultTest : public ::testing::Test {
 protected:
  ProcessModuleFaultTest() {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    PlanRuntime& plans = PlanRuntime::of(lisp.runtime());
    plans.register_process_module("gripper", [](Ctx& cx, Value) {
      advance_time(cx, 1.0);
      return Value::object(cx.rt.intern("done"));
    });
    plans.register_process_module("std-thrower", [](Ctx& cx, Value) -> Value {
      advance_time(cx, 1.0);
      throw std::runtime_error("the driver's socket closed");
    });
    plans.register_process_module("odd-thrower",
                                  [](Ctx&, Value) -> Value { throw NotAStdException{}; });
    plans.register_process_module(
        "lisp-error", [](Ctx& cx, Value) -> Value { type_error(cx, Value::fixnum(3), "a pose"); });
    // Calls the Lisp function the action names, as a driver calling a plan's callback would.
    plans.register_process_module("caller-back", [](Ctx& cx, Value action) {
      Value fn = cx.call(Value::object(cx.rt.intern("desig-prop-value")),
                         {action, Value::object(cx.rt.intern("callback"))});
      return cx.call(Value::object(cx.rt.intern("funcall")), {fn});
    });
  }

  // The message of the plan's failure, as the caller of the top-level plan sees it.
  std::string failure_of(std::string_view plan) {
    try {
      lisp.eval(plan);
    } catch (const Error& e) {
      return e.message();
    }
    ADD_FAILURE() << "no failure from " << plan;
    return "";
  }

  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }

  // The runtime is usable afterwards: another plan runs, from time 0, with the module free.
  void expect_next_plan_runs() {
    EXPECT_EQ(ev("(top-level (seq (pm-execute 'gripper (an action (type grasp))) (sim-time)))"),
              "1.0");
  }

  Interpreter lisp;
};

TEST_F(ProcessModuleFaultTest, AStdExceptionIsAPlanFailureNamingTheModuleAndTask) {
  EXPECT_EQ(failure_of("(top-level (seq (pm-execute 'std-thrower (an action (type grasp)))))"),
            "process module std-thrower failed: a C++ exception: the driver's socket closed "
            "(in task ((seq 0) (top-level anonymous)))");
  expect_next_plan_runs();
}

TEST_F(ProcessModuleFaultTest, AnExceptionOfAnyTypeIsCaughtAtTheModule) {
  EXPECT_EQ(failure_of("(top-level (par (pm-execute 'odd-thrower (an action (type grasp)))"
                       "                (wait-duration 5)))"),
            "process module odd-thrower failed: a C++ exception that is not a std::exception "
            "(in task ((par 0) (top-level anonymous)))");
  expect_next_plan_runs();
}

TEST_F(ProcessModuleFaultTest, PlansHandleAModuleFaultAsAPlanFailure) {
  EXPECT_EQ(ev("(top-level (with-failure-handling"
               "              ((process-module-failure (f) (return (failure-module f))))"
               "            (pm-execute 'std-thrower (an action (type grasp)))))"),
            "std-thrower");
  // Its unwind-protect cleanups ran, and what the plan wrote before is kept.
  EXPECT_EQ(ev("(let ((log nil))"
               "  (handler-case (top-level (unwind-protect"
               "                  (progn (push :before log) (pm-execute 'odd-thrower '(go)))"
               "                  (push :cleanup log)))"
               "    (plan-failure () (reverse log))))"),
            "(:before :cleanup)");
}

TEST_F(ProcessModuleFaultTest, ALispErrorKeepsTheOriginalAndNamesTheModule) {
  EXPECT_EQ(failure_of("(top-level (pm-execute 'lisp-error (an action (type grasp))))"),
            "process module lisp-error failed: type error: expected a pose, got 3 "
            "(in task ((top-level anonymous)))");
  EXPECT_EQ(ev("(top-level (handler-case (pm-execute 'lisp-error '(go))"
               "  (process-module-failure (f) (type-of (process-module-original f)))))"),
            "type-error");
  expect_next_plan_runs();
}

TEST_F(ProcessModuleFaultTest, ALispModuleThatSignalsAnError) {
  ev("(register-process-module 'arm (lambda (action) (error \"arm ~a is stuck\" action)))");
  EXPECT_EQ(failure_of("(top-level (seq (pm-execute 'arm 'left)))"),
            "process module arm failed: arm left is stuck "
            "(in task ((seq 0) (top-level anonymous)))");
  expect_next_plan_runs();
}

TEST_F(ProcessModuleFaultTest, ACallbackIntoLispThatFails) {
  EXPECT_EQ(failure_of("(top-level (seq (pm-execute 'caller-back"
                       "  (an action (callback (lambda () (car 7)))))))"),
            "process module caller-back failed: type error: expected a list, got 7 "
            "(in task ((seq 0) (top-level anonymous)))");
  // A callback's plan failure is the module's answer and passes as it is.
  EXPECT_EQ(failure_of("(top-level (pm-execute 'caller-back"
                       "  (an action (callback (lambda () (fail \"no cup here\"))))))"),
            "no cup here (in task ((top-level anonymous)))");
  expect_next_plan_runs();
}

TEST_F(ProcessModuleFaultTest, AModuleThatDoesNotAnswerInTimeIsEvaporated) {
  // The module waits forever (a driver that never replies); the plan gives it 3 s.
  ev("(defvar *cleaned* nil)");
  ev("(register-process-module 'silent"
     "  (lambda (a) (unwind-protect (wait-duration 1000) (setq *cleaned* (sim-time)))))");
  EXPECT_EQ(failure_of("(top-level (seq (pm-execute 'silent '(go) :timeout 3)))"),
            "process module silent did not answer within 3 s "
            "(in task ((seq 0) (top-level anonymous)))");
  EXPECT_EQ(ev("*cleaned*"), "3.0");
  EXPECT_EQ(ev("(top-level (handler-case (pm-execute 'silent '(go) :timeout 0.5)"
               "  (process-module-timeout (f) (list (failure-module f) (failure-timeout f)"
               "                                    (sim-time)))))"),
            "(silent 0.5 0.5)");
  expect_next_plan_runs();
}

TEST_F(ProcessModuleFaultTest, AModuleThatAnswersInTimeGivesItsAnswer) {
  EXPECT_EQ(ev("(top-level (list (pm-execute 'gripper '(go) :timeout 5) (sim-time)))"),
            "(done 1.0)");
  // The timeout hands the module on: a task queued behind the silent call gets it then.
  EXPECT_EQ(ev("(top-level (par (handler-case (pm-execute 'gripper '(go) :timeout 0.5)"
               "                  (process-module-timeout () :timed-out))"
               "                (seq (pm-execute 'gripper '(go)) (sim-time))))"),
            "(:timed-out 1.5)");
}

TEST_F(ProcessModuleFaultTest, BadTimeoutsAreClearErrors) {
  EXPECT_NE(failure_of("(top-level (pm-execute 'gripper '(go) :timeout -1))")
                .find("expected a timeout: a finite number of seconds, at least 0, got -1"),
            std::string::npos);
  EXPECT_NE(failure_of("(top-level (pm-execute 'gripper '(go) :deadline 1))")
                .find("only :timeout SECONDS may follow"),
            std::string::npos);
  EXPECT_NE(failure_of("(top-level (pm-execute 'nothing '(go) :timeout 1))")
                .find("no process module named nothing"),
            std::string::npos);
}

}  // namespace
}  // namespace arplan::plans
