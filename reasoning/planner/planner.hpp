// Layer 6, transformational planning: behaviour flaws (def-behavior-flaw, the flaw classes,
// find-flaws) over the plan layer's execution traces. Needs the Prolog engine and the plan
// layer installed first, and the learning layer's Lisp for the shipped Listing 1 flaw (its query
// calls optimized-action-location); its Lisp half loads on first need, so start-up pays only
// for a few natives.
//
//   arplan::install_prolog(rt);
//   arplan::install_plans(rt);
//   arplan::learning::install_arplace_lisp(rt);
//   arplan::planner::install_planner(rt);
#pragma once

#include <string>

#include "runtime/runtime.hpp"

namespace arplan::planner {

void install_planner(Runtime& rt);

}  // namespace arplan::planner
