// A host that projects plans against its own model of the robot: it registers a navigation
// process module written in C++ (a base that drives straight at 0.5 m/s), runs a top-level plan
// that visits two places, and reads the run back from the execution trace with Prolog.
#include <cmath>
#include <iostream>

#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace {

constexpr double kSpeed = 0.5;  // m/s

// Drives from where the base stands to the action's (goal (X Y)), taking distance / speed of
// simulated time; the plan's clock waits for it.
struct Base {
  double x = 0, y = 0;
  arplan::Value navigate(arplan::Ctx& cx, arplan::Value action) {
    arplan::Value goal = cx.call(arplan::Value::object(cx.rt.intern("desig-prop-value")),
                                 {action, arplan::Value::object(cx.rt.intern("goal"))});
    const double gx = arplan::as_double(cx, arplan::car(goal));
    const double gy = arplan::as_double(cx, arplan::car(arplan::cdr(goal)));
    arplan::plans::advance_time(cx, std::hypot(gx - x, gy - y) / kSpeed);
    x = gx;
    y = gy;
    return goal;
  }
};

}  // namespace

int main() {
  arplan::Interpreter lisp;
  arplan::install_prolog(lisp.runtime());
  arplan::install_plans(lisp.runtime());
  Base base;
  arplan::plans::PlanRuntime::of(lisp.runtime())
      .register_process_module("navigation", [&base](arplan::Ctx& cx, arplan::Value action) {
        return base.navigate(cx, action);
      });
  try {
    lisp.eval(R"lisp(
      (def-top-level-plan visit-two-tables ()
        (seq (pm-execute 'navigation (an action (type navigate) (goal '(3 4))))
             (pm-execute 'navigation (an action (type navigate) (goal '(3 0))))))
      (visit-two-tables))lisp",
              "host.rpl");
    std::cout << "visit-two-tables took " << lisp.print(lisp.eval("(sim-time)"))
              << " s of simulated time\n";
    arplan::Handle tasks =
        lisp.eval("(force-ll (prolog '(and (task-path ?t ?path) (task-ended-at ?t ?end))))");
    std::cout << "tasks (id, path, end): " << lisp.print(tasks) << "\n";
  } catch (const arplan::Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
