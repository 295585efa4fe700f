// Process modules as a C++ host registers them (a real robot's drivers would): the module runs
// in the calling task, sees the action designator, advances the simulated clock, and one
// module serves one action at a time, first come first served; its failures are plan failures.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {
namespace {

class ProcessModuleTest : public ::testing::Test {
 protected:
  ProcessModuleTest() {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    // A gripper driver: takes 2 s per action, records which object it was asked for and
    // when it started, and refuses the object named glass.
    PlanRuntime::of(lisp.runtime())
        .register_process_module("gripper", [this](Ctx& cx, Value action) {
          Value object = cx.call(Value::object(cx.rt.intern("desig-prop-value")),
                                 {action, Value::object(cx.rt.intern("object"))});
          const std::string name(symbol_name(object));
          calls.push_back(name + "@" + std::to_string(plan_time(cx)).substr(0, 3));
          advance_time(cx, 2.0);
          if (name == "glass") simple_error(cx, "the gripper cannot hold glass");
          return Value::object(cx.rt.intern(name));
        });
  }
  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }
  Interpreter lisp;
  std::vector<std::string> calls;
};

TEST_F(ProcessModuleTest, AModuleRunsInTheCallingTaskAndAdvancesTheClock) {
  EXPECT_EQ(ev("(top-level (pm-execute 'gripper (an action (type grasp) (object cup))))"), "cup");
  EXPECT_EQ(calls, std::vector<std::string>{"cup@0.0"});
  EXPECT_EQ(ev("(sim-time)"), "2.0");
}

TEST_F(ProcessModuleTest, OneActionAtATimeInTheOrderAsked) {
  ev("(top-level (par (pm-execute 'gripper (an action (type grasp) (object a)))"
     "                (pm-execute 'gripper (an action (type grasp) (object b)))"
     "                (pm-execute 'gripper (an action (type grasp) (object c)))))");
  EXPECT_EQ(calls, (std::vector<std::string>{"a@0.0", "b@2.0", "c@4.0"}));
  EXPECT_EQ(ev("(sim-time)"), "6.0");
}

TEST_F(ProcessModuleTest, AFailingActionIsAPlanFailureAndFreesTheModule) {
  EXPECT_EQ(ev("(top-level (try-in-order (pm-execute 'gripper (an action (object glass)))"
               "                         (pm-execute 'gripper (an action (object cup)))))"),
            "cup");
  EXPECT_EQ(calls, (std::vector<std::string>{"glass@0.0", "cup@2.0"}));
  // The module's error becomes a plan failure naming the module, in the task it ran in.
  EXPECT_EQ(ev("(top-level (handler-case (seq (pm-execute 'gripper (an action (object glass))))"
               "  (plan-failure (f) (format nil \"~a\" f))))"),
            "\"process module gripper failed: the gripper cannot hold glass "
            "(in task ((seq 0) (top-level anonymous)))\"");
}

TEST_F(ProcessModuleTest, AnActionEvaporatedWhileRunningHandsTheModuleOn) {
  // a is cut short by pursue at 1 s; b, queued since 0.5 s, gets the gripper then.
  ev("(top-level (par (pursue (pm-execute 'gripper (an action (object a))) (wait-duration 1))"
     "                (seq (wait-duration 0.5) (pm-execute 'gripper (an action (object b))))))");
  EXPECT_EQ(calls, (std::vector<std::string>{"a@0.0", "b@1.0"}));
  EXPECT_EQ(ev("(sim-time)"), "3.0");
}

TEST_F(ProcessModuleTest, AnActionEvaporatedWhileQueuedNeverRuns) {
  // b holds the gripper from 0 s; a waits its turn and is evaporated at 1 s, before it comes.
  ev("(top-level (par (pursue (pm-execute 'gripper (an action (object a))) (wait-duration 1))"
     "                (pm-execute 'gripper (an action (object b)))))");
  EXPECT_EQ(calls, std::vector<std::string>{"b@0.0"});
  EXPECT_EQ(ev("(sim-time)"), "2.0");
}

TEST_F(ProcessModuleTest, UnknownModulesAndCallsOutsideTasksAreClearErrors) {
  try {
    lisp.eval("(top-level (pm-execute 'arm (an action (object a))))");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("no process module named arm"), std::string::npos) << e.what();
  }
  try {
    lisp.eval("(pm-execute 'gripper (an action (object a)))");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("inside a plan"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace arplan::plans
