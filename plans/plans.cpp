#include "plans/plans.hpp"

#include "plans/installers.hpp"
#include "plans/lisp_sources.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/trace_predicates.hpp"
#include "runtime/eval.hpp"

namespace arplan {

void install_plans(Runtime& rt) {
  plans::install_task_natives(rt);
  plans::install_fluent_natives(rt);
  plans::install_task_object_natives(rt);
  plans::PlanRuntime& plans = plans::PlanRuntime::of(rt);
  plans::install_trace_predicates(rt, [&plans] { return plans.current_trace(); });
  // The Lisp half loads when a program first needs it: rpl -e and scripts that never touch
  // the plan layer start as fast as without it. A user's definition of one of its names wins,
  // before or after it loads (runtime/libraries.hpp).
  rt.defer_library("the plan layer", [](Ctx& cx) {
    for (const plans::LispSource* s = plans::kPlanLispSources; s->name; ++s)
      eval_library_source(cx, s->text, s->name);
  });
}

}  // namespace arplan
