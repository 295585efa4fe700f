// Forward kinematics of the Simbody model against poses worked out by hand, the fast chain
// against Simbody, and IK round trips within joint limits.
#include <gtest/gtest.h>

#include <random>

#include "sim/robot_kinematics.hpp"

namespace arplan::sim {
namespace {

constexpr double kTol = 1e-9;

TEST(Kinematics, ZeroPostureStretchesTheArmStraightAhead) {
  RobotKinematics k;
  const RobotSpec& s = k.spec();
  const ChainFrames f = k.arm_frames({0, 0, 0}, Arm::Left, JointVector{});
  const double reach = s.left_shoulder.x + s.upper_arm + s.forearm + s.hand;
  EXPECT_NEAR(f[kArmJoints].p.x(), reach, kTol);
  EXPECT_NEAR(f[kArmJoints].p.y(), s.left_shoulder.y, kTol);
  EXPECT_NEAR(f[kArmJoints].p.z(), s.left_shoulder.z, kTol);
  EXPECT_TRUE(f[kArmJoints].R.isApprox(Eigen::Matrix3d::Identity(), kTol));
}

TEST(Kinematics, ElbowBentDownNinetyDegreesOnATurnedBase) {
  RobotKinematics k;
  const RobotSpec& s = k.spec();
  // Base at (1, 2) facing +y; elbow pitched down 90 degrees, everything else straight.
  JointVector q{};
  q[2] = kPi / 2;
  const ChainFrames f = k.arm_frames({1, 2, kPi / 2}, Arm::Right, q);
  // In the base frame the elbow is straight ahead of the shoulder and the hand hangs below it;
  // the base frame's x is the world's +y and its y is the world's -x.
  const double sx = s.left_shoulder.x, sy = -s.left_shoulder.y, sz = s.left_shoulder.z;
  const Eigen::Vector3d elbow(1 - sy, 2 + sx + s.upper_arm, sz);
  const Eigen::Vector3d tool(1 - sy, 2 + sx + s.upper_arm, sz - s.forearm - s.hand);
  EXPECT_TRUE(f[2].p.isApprox(elbow, kTol)) << f[2].p.transpose();
  EXPECT_TRUE(f[kArmJoints].p.isApprox(tool, kTol)) << f[kArmJoints].p.transpose();
  // The tool's approach axis points straight down.
  EXPECT_NEAR(f[kArmJoints].R.col(0).z(), -1, kTol);
}

TEST(Kinematics, ShoulderYawSwingsTheArmAboutTheVertical) {
  RobotKinematics k;
  const RobotSpec& s = k.spec();
  JointVector q{};
  q[0] = -0.5;
  const ChainFrames f = k.arm_frames({0, 0, 0}, Arm::Left, q);
  const double l = s.upper_arm + s.forearm + s.hand;
  EXPECT_NEAR(f[kArmJoints].p.x(), s.left_shoulder.x + l * std::cos(-0.5), kTol);
  EXPECT_NEAR(f[kArmJoints].p.y(), s.left_shoulder.y + l * std::sin(-0.5), kTol);
}

TEST(Kinematics, FastChainMatchesSimbodyEverywhere) {
  RobotKinematics k;
  std::mt19937_64 rng(7);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmChain& chain = k.chain(arm);
    for (int n = 0; n < 50; ++n) {
      JointVector q;
      for (int i = 0; i < kArmJoints; ++i) {
        const JointRange r = chain.joints()[i].limits;
        q[i] = std::uniform_real_distribution<double>(r.lo, r.hi)(rng);
      }
      const Pose2 base{0.3, -0.2, 0.7};
      const ChainFrames simbody = k.arm_frames(base, arm, q);
      ChainFrames fast;
      chain.forward(q, fast);
      const Frame3 B = planar_frame(base);
      for (int i = 0; i <= kArmJoints; ++i) {
        const Frame3 w = B * fast[i];
        EXPECT_TRUE(w.p.isApprox(simbody[i].p, 1e-9));
        EXPECT_TRUE(w.R.isApprox(simbody[i].R, 1e-9));
      }
    }
  }
}

TEST(Kinematics, IkRoundTripsStayWithinLimits) {
  RobotKinematics k;
  std::mt19937_64 rng(11);
  int solved = 0, total = 0;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmChain& chain = k.chain(arm);
    for (int n = 0; n < 100; ++n) {
      JointVector q;
      for (int i = 0; i < kArmJoints; ++i) {
        const JointRange r = chain.joints()[i].limits;
        // Stay off the limits a little so the sample is not a degenerate corner case.
        q[i] = std::uniform_real_distribution<double>(r.lo + 0.1 * (r.hi - r.lo),
                                                      r.hi - 0.1 * (r.hi - r.lo))(rng);
      }
      const Frame3 target = chain.tool(q);
      const IkResult ik = chain.solve(target, home_posture(k.spec(), arm));
      ++total;
      if (!ik.ok) continue;
      ++solved;
      EXPECT_TRUE(chain.within_limits(ik.q));
      const Frame3 reached = chain.tool(ik.q);
      EXPECT_LT((reached.p - target.p).norm(), 1e-4);
      EXPECT_LT((reached.R - target.R).norm(), 2e-3);
    }
  }
  // A local solver from one seed and two restarts does not find every pose, but most.
  EXPECT_GT(solved, total * 8 / 10) << solved << " of " << total;
}

TEST(Kinematics, IkRefusesAPoseOutOfReach) {
  RobotKinematics k;
  Frame3 far;
  far.p = {2.0, 0.2, 0.8};
  const IkResult ik = k.chain(Arm::Left).solve(far, home_posture(k.spec(), Arm::Left));
  EXPECT_FALSE(ik.ok);
  EXPECT_TRUE(k.chain(Arm::Left).within_limits(ik.q));
}

TEST(Kinematics, FingersSlideApartAcrossTheHand) {
  RobotKinematics k;
  const auto f = k.finger_frames({0, 0, 0}, Arm::Left, JointVector{}, 0.1);
  EXPECT_NEAR((f[0].p - f[1].p).norm(), 0.1, kTol);
  EXPECT_NEAR(std::abs(f[0].p.y() - f[1].p.y()), 0.1, kTol);
}

}  // namespace
}  // namespace arplan::sim
