// Every duration the simulator charges, in one place. Calibrated against the paper's Section VII:
// picking two cups with two navigations and two grasps takes about 48 s, with one navigation
// and two grasps about 32 s (tests/sim/time_model_test.cpp holds the check).
#pragma once

namespace arplan::sim {

struct TimeModel {
  // Navigation: localising, planning and settling cost a fixed overhead per goal, so a short
  // hop costs nearly as much as a long drive, as the paper observed.
  double navigation_overhead = 11.3;  // s
  double forward_speed = 0.35;        // m/s
  double turn_speed = 0.6;            // rad/s
  double perceive = 1.5;              // s per perception request
  double arm_joint_speed = 1.0;       // rad/s for the joint that moves furthest
  double arm_settle = 0.4;            // s at the end of each arm motion
  double gripper_close = 1.0;         // s
  double gripper_open = 0.7;          // s
};

}  // namespace arplan::sim
