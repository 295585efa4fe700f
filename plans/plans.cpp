#include "plans/plans.hpp"

#include "plans/installers.hpp"
#include "plans/lisp_sources.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/trace_predicates.hpp"
#include "runtime/eval.hpp"
#include "runtime/fiber.hpp"

namespace arplan {

void install_plans(Runtime& rt) {
  plans::install_task_natives(rt);
  plans::install_fluent_natives(rt);
  plans::PlanRuntime& plans = plans::PlanRuntime::of(rt);
  plans::install_trace_predicates(rt, [&plans] { return plans.current_trace(); });
  run_on_main_stack(rt, [&] {
    for (const plans::LispSource* s = plans::kPlanLispSources; s->name; ++s)
      eval_source(rt.main(), s->text, s->name);
  });
}

}  // namespace arplan
