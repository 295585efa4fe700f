// Projection: the simulator's process modules, registered into a runtime's plan layer. Plans
// then run against a SimWorld: navigation drives the base, perception reports noisy beliefs,
// manipulation reaches, grasps, lifts and puts down, each advancing the plan's simulated clock
// and recording the world's events in the run's trace. Every top-level plan starts from the
// world as its file describes it, with the random source reseeded, so runs are reproducible.
//
// Action designators the modules accept:
//   navigation    (an action (type navigate) (goal-pose (X Y THETA)))  -> (:pose (x y theta)
//                 :covariance (xx xy yy)): where the robot believes it arrived, near the goal
//                 but not on it; the world's location-changed events carry the true pose
//   perception    (an action (type detect) (object OBJECT))           -> belief data (:name N
//                 :position (x y z) :covariance (xx xy yy)) of the nearest match in view
//   manipulation  (an action (type grasp) (object OBJECT) (arm :left)) -> t, planned from the
//                 belief (OBJECT's current designator's :position), judged against the truth;
//                 (an action (type lift) (arm A)); (an action (type put-down) (arm A)
//                 (position (X Y)))
// A failure signals navigation-failure, perception-failure or manipulation-failure, each with
// the reason (:reason ik-failure, collision, missed-object, no-path, ...). An action the plan
// evaporates (a pursue, a deadline) stops in the world at that instant (interruption.hpp): the
// trace gets a location-changed where the base stopped, which *robot-pose* (the belief) then
// holds too, and an action-interrupted for the base or the arm.
#pragma once

#include <cstdint>
#include <string>

#include "runtime/runtime.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

// Call after install_plans. A second call replaces the world and the seed.
void install_projection(Runtime& rt, const WorldSpec& world, uint64_t seed);

}  // namespace arplan::sim
