#include "cli/rpl_lisp.hpp"

#include "cli/sim_loader.hpp"
#include "learning/arplace_lisp.hpp"
#include "plans/plans.hpp"
#include "reasoning/planner/planner.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::cli {

void install_rpl_lisp(Interpreter& lisp) {
  install_prolog(lisp.runtime());
  install_plans(lisp.runtime());
  learning::install_arplace_lisp(lisp.runtime());
  planner::install_planner(lisp.runtime());
  define_use_world(lisp);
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
      "its random source seeded with SEED.",
      NativeAccess::FileSystem);
}

}  // namespace arplan::cli
