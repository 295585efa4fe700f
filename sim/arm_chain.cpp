// Damped least squares over the arm chain. The step is clamped to the joint limits after every
// iteration (a projected method), which keeps the answer inside the limits without the
// oscillation that penalty terms cause near a limit.
#include "sim/arm_chain.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace arplan::sim {

namespace {

Frame3 rotation_z(double q) {
  Frame3 f;
  const double c = std::cos(q), s = std::sin(q);
  f.R << c, -s, 0, s, c, 0, 0, 0, 1;
  return f;
}

// Radians count as this many metres in the task-space error, so neither part dominates.
constexpr double kOrientationWeight = 0.2;
constexpr int kMaxIterations = 80;
constexpr double kDamping = 0.03;
constexpr double kMaxStep = 0.4;

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& target) {
  return 0.5 * (R.col(0).cross(target.col(0)) + R.col(1).cross(target.col(1)) +
                R.col(2).cross(target.col(2)));
}

}  // namespace

void ArmChain::forward(const JointVector& q, ChainFrames& out) const {
  Frame3 parent;
  for (int i = 0; i < kArmJoints; ++i) {
    const RevoluteJoint& j = joints_[i];
    parent = parent * j.parent_to_fixed * rotation_z(q[i]) * j.moving_to_child;
    out[i] = parent;
  }
  out[kArmJoints] = parent * tool_;
}

Frame3 ArmChain::tool(const JointVector& q) const {
  ChainFrames f;
  forward(q, f);
  return f[kArmJoints];
}

bool ArmChain::within_limits(const JointVector& q) const {
  for (int i = 0; i < kArmJoints; ++i) {
    if (!(q[i] >= joints_[i].limits.lo && q[i] <= joints_[i].limits.hi)) return false;
  }
  return true;
}

IkResult ArmChain::descend(const Frame3& target, JointVector q, double tolerance) const {
  IkResult r;
  for (int i = 0; i < kArmJoints; ++i) {
    q[i] = std::clamp(q[i], joints_[i].limits.lo, joints_[i].limits.hi);
  }
  double best = std::numeric_limits<double>::infinity();
  int since_best = 0;
  for (int it = 0; it < kMaxIterations; ++it) {
    Frame3 parent;
    Eigen::Matrix<double, 6, kArmJoints> J;
    std::array<Eigen::Vector3d, kArmJoints> axis, origin;
    for (int i = 0; i < kArmJoints; ++i) {
      const RevoluteJoint& j = joints_[i];
      const Frame3 fixed = parent * j.parent_to_fixed;
      axis[i] = fixed.R.col(2);
      origin[i] = fixed.p;
      parent = fixed * rotation_z(q[i]) * j.moving_to_child;
    }
    const Frame3 tool = parent * tool_;
    const Eigen::Vector3d ep = target.p - tool.p;
    const Eigen::Vector3d er = orientation_error(tool.R, target.R);
    r.position_error = ep.norm();
    r.orientation_error = er.norm();
    r.iterations = it;
    if (r.position_error < tolerance && r.orientation_error < 10 * tolerance) {
      r.ok = true;
      r.q = q;
      return r;
    }
    const double err = r.position_error + kOrientationWeight * r.orientation_error;
    if (err < best - 1e-9) {
      best = err;
      since_best = 0;
    } else if (++since_best > 8) {
      break;  // stalled against a limit or a singularity; another seed may do better
    }
    for (int i = 0; i < kArmJoints; ++i) {
      J.block<3, 1>(0, i) = axis[i].cross(tool.p - origin[i]);
      J.block<3, 1>(3, i) = kOrientationWeight * axis[i];
    }
    Eigen::Matrix<double, 6, 1> e;
    e << ep, kOrientationWeight * er;
    const Eigen::Matrix<double, 6, 6> A =
        J * J.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::Matrix<double, kArmJoints, 1> dq = J.transpose() * A.ldlt().solve(e);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > kMaxStep) dq *= kMaxStep / step;
    for (int i = 0; i < kArmJoints; ++i) {
      q[i] = std::clamp(q[i] + dq[i], joints_[i].limits.lo, joints_[i].limits.hi);
    }
  }
  r.q = q;
  return r;
}

IkResult ArmChain::solve(const Frame3& target, const JointVector& seed, double tolerance) const {
  IkResult best = descend(target, seed, tolerance);
  if (best.ok) return best;
  // Deterministic restarts: the middle of the limits, then the seed with the elbow flipped.
  JointVector middle, flipped = seed;
  for (int i = 0; i < kArmJoints; ++i) {
    middle[i] = 0.5 * (joints_[i].limits.lo + joints_[i].limits.hi);
  }
  middle[0] = seed[0];
  flipped[2] = -seed[2];
  flipped[1] = seed[1] + seed[2];
  for (const JointVector& s : {middle, flipped}) {
    IkResult r = descend(target, s, tolerance);
    if (r.ok) return r;
    if (r.position_error < best.position_error) best = r;
  }
  return best;
}

}  // namespace arplan::sim
