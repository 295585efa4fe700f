// One arm as a serial chain of revolute joints, with forward kinematics, the geometric
// Jacobian and a damped-least-squares IK that respects joint limits. The joint frames are
// read out of the Simbody model (robot_kinematics.cpp), so this is a fast solver over that
// model: Simbody's Assembler is exact but too slow for thousands of episodes per second.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "sim/robot_spec.hpp"

namespace arplan::sim {

// A rigid transform: x_parent = R * x_child + p.
struct Frame3 {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  Frame3 operator*(const Frame3& o) const { return {R * o.R, R * o.p + p}; }
  Eigen::Vector3d operator*(const Eigen::Vector3d& v) const { return R * v + p; }
  Frame3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
};

// The robot base frame for a floor pose (z up, at floor level).
inline Frame3 planar_frame(const Pose2& p) {
  Frame3 f;
  f.R = Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.p = {p.x, p.y, 0};
  return f;
}

// A Pin joint as Simbody defines it: the child body's frame is
// X_PF * Rz(q) * inverse(X_BM), rotating about the shared z axis of the F and M frames.
struct RevoluteJoint {
  Frame3 parent_to_fixed;  // X_PF
  Frame3 moving_to_child;  // inverse(X_BM)
  JointRange limits;
};

using ChainFrames = std::array<Frame3, kArmJoints + 1>;  // the six links, then the tool

struct IkResult {
  bool ok = false;
  JointVector q{};
  double position_error = 0;     // metres
  double orientation_error = 0;  // radians
  int iterations = 0;
};

class ArmChain {
 public:
  ArmChain() = default;
  ArmChain(std::array<RevoluteJoint, kArmJoints> joints, Frame3 link6_to_tool)
      : joints_(joints), tool_(link6_to_tool) {}

  // Frames of each link and of the tool, in the robot base frame.
  void forward(const JointVector& q, ChainFrames& out) const;
  Frame3 tool(const JointVector& q) const;

  // A tool pose within `tolerance` metres (and about ten times that in radians) of `target`,
  // with every joint inside its limits, starting from `seed`; further seeds are tried when the
  // first one stalls against a limit.
  IkResult solve(const Frame3& target, const JointVector& seed, double tolerance = 1e-4) const;

  bool within_limits(const JointVector& q) const;
  const std::array<RevoluteJoint, kArmJoints>& joints() const { return joints_; }

 private:
  IkResult descend(const Frame3& target, JointVector q, double tolerance) const;

  std::array<RevoluteJoint, kArmJoints> joints_{};
  Frame3 tool_;
};

}  // namespace arplan::sim
