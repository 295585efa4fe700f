// The Prolog predicate line 9 of the paper's Listing 1 calls, over the current execution trace
// (a live run's or a loaded file's):
//
//   (optimized-action-location ?object-1 ?object-2 ?location)
//
// holds when the best joint place for grasping the two objects, placed by the latest beliefs
// the trace holds for them, has a probability of success above *optimized-location-threshold*
// (0.85). ?location is bound to (:pose (x y theta) :probability P :arms ((O1 ARM) (O2 ARM))).
// The objects are as the trace names them (what task-goal binds, e.g. cup-1); unbound, they
// range over every pair of different objects with beliefs. The tables are those the trace's
// header records ("supporting-planes"), else *supporting-planes*; the robot's pose covariance
// the last value of the traced fluent robot-pose-covariance, when the trace has one.
#pragma once

#include "runtime/runtime.hpp"

namespace arplan::learning {

void install_arplace_prolog(Runtime& rt);

}  // namespace arplan::learning
