// A host's own C++ exception thrown by one of its natives inside a plan task crosses the task's
// fiber and the scheduler and reaches the host's call of eval as itself (std or not), without
// terminating the process: the run's other tasks evaporate with their cleanups run, and the
// interpreter runs the next plan as usual. (Inside a process module the same exception is
// instead a plan failure naming the module: process_module_faults_test.cpp.)
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "embedding/interpreter.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::plans {
namespace {

struct HostSignal {
  int code;
};

class HostExceptionTest : public ::testing::Test {
 protected:
  HostExceptionTest() {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    lisp.define_native(
        "driver-std",
        [](Interpreter&, const Args&) -> Handle { throw std::runtime_error("the driver is gone"); },
        0, "Throws a std::runtime_error, as a failing driver would.");
    lisp.define_native(
        "driver-odd", [](Interpreter&, const Args&) -> Handle { throw HostSignal{7}; }, 0,
        "Throws an exception that is not a std::exception.");
    lisp.eval("(defvar *log* nil)");
  }
  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }
  static constexpr const char* plan(const char* kind) {
    return kind[0] == 's'
               ? "(top-level (par (unwind-protect (progn (wait-duration 1) (driver-std))"
                 "                  (push :thrower *log*))"
                 "                (unwind-protect (wait-duration 9) (push :waiter *log*))))"
               : "(top-level (par (unwind-protect (progn (wait-duration 1) (driver-odd))"
                 "                  (push :thrower *log*))"
                 "                (unwind-protect (wait-duration 9) (push :waiter *log*))))";
  }
  void expect_next_plan_runs() {
    EXPECT_EQ(ev("(top-level (seq (wait-duration 2) (sim-time)))"), "2.0");
    EXPECT_EQ(ev("(mapcar #'cdr (task-tree))"), "(:succeeded :succeeded :succeeded)");
  }
  Interpreter lisp;
};

TEST_F(HostExceptionTest, AStdExceptionReachesTheHostAndTheNextPlanRuns) {
  try {
    lisp.eval(plan("std"));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the driver is gone");
  }
  EXPECT_EQ(ev("(sort (mapcar #'symbol-name *log*) #'string<)"), "(\"thrower\" \"waiter\")");
  expect_next_plan_runs();
}

TEST_F(HostExceptionTest, AnExceptionOfAnyTypeReachesTheHostAndTheNextPlanRuns) {
  try {
    lisp.eval(plan("odd"));
    FAIL() << "no exception";
  } catch (const HostSignal& e) {
    EXPECT_EQ(e.code, 7);
  }
  EXPECT_EQ(ev("(sort (mapcar #'symbol-name *log*) #'string<)"), "(\"thrower\" \"waiter\")");
  expect_next_plan_runs();
}

}  // namespace
}  // namespace arplan::plans
