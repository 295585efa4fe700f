// The layers the plan harness adds to a ReusableInterpreter: Prolog and the plan layer, the
// plan layer's Lisp loaded at setup, and the reset of its state outside the Lisp heap.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "fuzz/reusable_interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/database.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::fuzz {

// The top-level plan setup runs, which loads the plan layer's Lisp.
constexpr const char* kWarmUpPlan = "(top-level (par 1 2))";

// What a run leaves behind in the plan layer: the scheduler's tasks (cleared only when the next
// run starts, so the reset runs setup's plan again when an input ran one; the Lisp state that
// run changes is restored after it), the trace and the code it recorded.
inline bool reset_plan_layer(Interpreter& lisp, uint64_t& runs_seen) {
  auto& plans = plans::PlanRuntime::of(lisp.runtime());
  bool ran = plans.scheduler().run_number() != runs_seen;
  if (ran) lisp.eval(kWarmUpPlan, "<plan-layers>");
  runs_seen = plans.scheduler().run_number();
  plans.use_live_trace();
  plans.recorder().clear(plans.run_header());
  plans.code_tree().clear_recorded();
  plans.code_tree().clear_replacements();
  return ran;
}

// `code` runs at setup, after the layers are installed and the warm-up plan has run.
inline ReusableInterpreter::Layers plan_layers(std::string code) {
  auto runs_seen = std::make_shared<uint64_t>(0);
  return {[code = std::move(code), runs_seen](Interpreter& lisp) {
            install_prolog(lisp.runtime());
            install_plans(lisp.runtime());
            if (!code.empty()) lisp.eval(code, "<plan-layers>");
            lisp.eval(kWarmUpPlan, "<plan-layers>");
            *runs_seen = plans::PlanRuntime::of(lisp.runtime()).scheduler().run_number();
            reset_plan_layer(lisp, *runs_seen);
          },
          // Fact groups, assert and retract: the database's generation counts each change.
          [](Interpreter& lisp) { return prolog::database_of(lisp.runtime())->generation; },
          [runs_seen](Interpreter& lisp) { return reset_plan_layer(lisp, *runs_seen); }};
}

}  // namespace arplan::fuzz
