// The dimensions and joint limits of the simulated robot, modelled on the paper's B21r: a round
// differential-drive base carrying two 6-DOF Amtec-style arms with slide grippers at table
// height. The Simbody model, the collision shapes and the renderer are all built from this.
#pragma once

#include <array>

#include "sim/geometry.hpp"

namespace arplan::sim {

enum class Arm { Left, Right };

inline const char* arm_name(Arm a) { return a == Arm::Left ? "left" : "right"; }

constexpr int kArmJoints = 6;
using JointVector = std::array<double, kArmJoints>;

struct JointRange {
  double lo, hi;
};

// Joint order: shoulder yaw, shoulder pitch, elbow pitch, forearm roll, wrist pitch, wrist roll.
// Pitch is positive downwards. The values are for the left arm; the right arm is its mirror
// image in the robot's x-z plane, so yaw and roll limits swap sign.
struct RobotSpec {
  double base_radius = 0.26;  // the B21r is about 0.52 m across
  double base_height = 0.70;  // the body below the arm mounts; it cannot pass under a table
  Vec3 left_shoulder{0.10, 0.22, 0.85};  // on mounts above the body
  double upper_arm = 0.26, forearm = 0.24;
  double hand = 0.14;  // wrist centre to the grasp point between the fingers
  double upper_arm_radius = 0.04, forearm_radius = 0.035, wrist_radius = 0.03;
  double finger_opening = 0.13;  // jaw gap when open; the cup's 8 cm leaves 2.5 cm each side
  double finger_length = 0.07, finger_width = 0.012, finger_height = 0.03;
  // The true cup centre must lie this close to the grasp point along the approach when the
  // jaws close; sideways the jaw gap decides.
  double capture_depth = 0.04;
  double pregrasp_distance = 0.08;  // back along the approach from the grasp point
  double lift_height = 0.08;
  double execution_sigma = 0.003;  // m, where the gripper really ends up around the plan
  // The shoulder yaws only a little outwards (the mount's housing is in the way), so one base
  // position can serve a cup in each hand only when the cups are close together.
  std::array<JointRange, kArmJoints> left_limits{
      {{-0.50, 0.10}, {-1.60, 1.60}, {-2.80, 2.80}, {-2.90, 2.90}, {-2.00, 2.00}, {-2.90, 2.90}}};
  // Folded up with the hand tilted upwards, clear of a table and the cups on it in front.
  JointVector home{0.0, -1.3, 2.7, 0.0, -1.9, 0.0};
  // Folded the same way with the hand level, so a carried cup stays upright above table height
  // and clear of the other arm's reach.
  JointVector carry{0.0, -1.3, 2.7, 0.0, -1.4, 0.0};
};

// The limits and home posture of `arm`, mirrored for the right arm.
inline std::array<JointRange, kArmJoints> joint_limits(const RobotSpec& s, Arm arm) {
  auto l = s.left_limits;
  if (arm == Arm::Right) {
    for (int j : {0, 3, 5}) l[j] = {-l[j].hi, -l[j].lo};
  }
  return l;
}

inline JointVector mirrored(JointVector q, Arm arm) {
  if (arm == Arm::Right) {
    for (int j : {0, 3, 5}) q[j] = -q[j];
  }
  return q;
}

inline JointVector home_posture(const RobotSpec& s, Arm arm) { return mirrored(s.home, arm); }
inline JointVector carry_posture(const RobotSpec& s, Arm arm) { return mirrored(s.carry, arm); }

inline Vec3 shoulder_position(const RobotSpec& s, Arm arm) {
  Vec3 p = s.left_shoulder;
  if (arm == Arm::Right) p.y = -p.y;
  return p;
}

}  // namespace arplan::sim
