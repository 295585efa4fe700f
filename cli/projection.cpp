#include "cli/projection.hpp"

#include <ostream>

#include "cli/sim_loader.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::cli {

bool project(const ProjectionRequest& request, Projection& out, std::ostream& err) {
  std::string error;
  const sim::SimModule* sim = load_sim_module(error);
  if (!sim) {
    err << "rpl: " << error << "\n";
    return false;
  }
  out.lisp = std::make_unique<Interpreter>();
  Interpreter& lisp = *out.lisp;
  install_prolog(lisp.runtime());
  install_plans(lisp.runtime());
  define_use_world(lisp);
  if (!sim->install_projection(lisp.runtime(), request.world_file, request.seed, error)) {
    err << error << "\n";
    return false;
  }
  try {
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

void define_use_world(Interpreter& lisp) {
  lisp.define_native(
      "use-world",
      [](Interpreter& in, const Args& args) {
        const std::string file = in.to_string(args[0]);
        const int64_t seed = args.size() > 1 ? in.to_integer(args[1]) : 1;
        if (seed < 0) in.call("error", {in.string("use-world: the seed must be at least 0")});
        std::string error;
        const sim::SimModule* sim = load_sim_module(error);
        if (!sim ||
            !sim->install_projection(in.runtime(), file, static_cast<uint64_t>(seed), error))
          in.call("error", {in.string("~a"), in.string(error)});
        return in.symbol("t");
      },
      Arity(1, 2),
      "(use-world FILE &optional (SEED 1)): project later top-level plans in the world of FILE, "
      "its random source seeded with SEED.");
}

}  // namespace arplan::cli
