#include "plans/plans.hpp"

#include "plans/lisp_sources.hpp"
#include "runtime/eval.hpp"
#include "runtime/fiber.hpp"

namespace arplan {

void install_plans(Runtime& rt) {
  run_on_main_stack(rt, [&] {
    for (const plans::LispSource* s = plans::kPlanLispSources; s->name; ++s)
      eval_source(rt.main(), s->text, s->name);
  });
}

}  // namespace arplan
