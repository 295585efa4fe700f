// The manipulation process modules: reach-and-grasp, lift and put-down. A grasp is planned from
// the *estimated* cup pose and the *believed* base pose (IK within joint limits, then a
// collision-checked arm path); the arm moves from the *true* base, and the grasp succeeds only
// if the *true* cup is inside the gripper's capture region when the jaws close.
#pragma once

#include <string>

#include "sim/sim_world.hpp"

namespace arplan::sim {

struct ManipulationResult {
  Reason reason = Reason::None;  // IkFailure, Collision, MissedObject, or an input fault
  std::string collided_with;     // set for Collision
  double duration = 0;           // simulated seconds charged
  bool ok() const { return reason == Reason::None; }
};

// `estimate` is the believed centre of the cup's base, as perception reported it.
ManipulationResult reach_and_grasp(SimWorld& world, Arm arm, const std::string& object,
                                   const Vec3& estimate);
// Raises the carried cup off its support, then brings it in to the carry posture.
ManipulationResult lift(SimWorld& world, Arm arm);
// Sets the carried cup down with its base centre at `place` (planned from the believed base
// pose, so it lands off `place` by the localisation error) on whatever table is there, then
// returns the arm to its home posture.
ManipulationResult put_down(SimWorld& world, Arm arm, Vec2 place);

// The tool pose that grasps a cup whose base centre is `cup` (robot base frame): level, with the
// jaws horizontal, approaching along the line from the shoulder.
Frame3 grasp_frame(const RobotSpec& spec, Arm arm, const Eigen::Vector3d& grasp_point);

}  // namespace arplan::sim
