#include "cli/projection.hpp"

#include <ostream>

#include "cli/rpl_lisp.hpp"
#include "cli/sim_loader.hpp"
#include "plans/plan_runtime.hpp"

namespace arplan::cli {

bool valid_location_strategy(const std::string& name) {
  return name == "arplace" || name == "fixed";
}

bool load_plan(const ProjectionRequest& request, Projection& out, std::ostream& err) {
  if (!valid_location_strategy(request.locations)) {
    err << "rpl: unknown location strategy " << request.locations << " (arplace or fixed)\n";
    return false;
  }
  std::string error;
  const sim::SimModule* sim = load_sim_module(error);
  if (!sim) {
    err << "rpl: " << error << "\n";
    return false;
  }
  out.lisp = std::make_unique<Interpreter>();
  Interpreter& lisp = *out.lisp;
  install_rpl_lisp(lisp);
  if (!sim->install_projection(lisp.runtime(), request.world_file, request.seed, error)) {
    err << error << "\n";
    return false;
  }
  try {
    lisp.call("set", {lisp.symbol("*location-strategy*"), lisp.eval(":" + request.locations)});
    lisp.load_file(request.plan_file);
    out.plan = request.plan.empty() ? lisp.print(lisp.eval("(car (last *top-level-plans*))"), false)
                                    : request.plan;
    if (out.plan == "nil") {
      err << request.plan_file << ": no def-top-level-plan to run\n";
      return false;
    }
    if (!lisp.truthy(
            lisp.call("member", {lisp.symbol(out.plan), lisp.eval("*top-level-plans*")}))) {
      err << request.plan_file << ": no top-level plan named " << out.plan << "\n";
      return false;
    }
  } catch (const Error& e) {
    err << e.what() << "\n";
    return false;
  }
  return true;
}

bool project(const ProjectionRequest& request, Projection& out, std::ostream& err) {
  if (!load_plan(request, out, err)) return false;
  Interpreter& lisp = *out.lisp;
  plans::PlanRuntime& plans = plans::PlanRuntime::of(lisp.runtime());
  plans.run_header()["plan"] = out.plan;
  try {
    lisp.call(out.plan, {});
    out.succeeded = true;
  } catch (const Error& e) {
    out.failure = e.message();
  }
  out.duration = plans.scheduler().now();
  out.trace = &plans.live_trace();
  return true;
}

}  // namespace arplan::cli
