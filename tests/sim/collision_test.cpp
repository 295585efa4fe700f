// Collision cases: the base against the table, the arm against the table, and a grasp whose
// path runs through another cup.
#include <gtest/gtest.h>

#include "sim/manipulation.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

TEST(Collision, TheBaseCannotStandInsideOrAgainstTheTable) {
  SimWorld w(testing::one_table_room(), 1);
  const double r = w.robot_spec().base_radius;
  // The table's front edge is y = 0.
  EXPECT_TRUE(w.base_collision({0, 0.3, 0}).has_value());
  EXPECT_TRUE(w.base_collision({0, -r + 0.01, 0}).has_value());
  EXPECT_FALSE(w.base_collision({0, -r - 0.01, 0}).has_value());
  const auto hit = w.base_collision({0, -0.2, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(w.scene().name(*hit), "table");
  EXPECT_EQ(w.place_robot({0, -0.2, 0}), Reason::Blocked);
  EXPECT_EQ(w.place_robot({0, -0.5, 0}), Reason::None);
}

TEST(Collision, TheBaseHitsWallsAtTheRoomsEdge) {
  SimWorld w(testing::one_table_room(), 1);
  const auto hit = w.base_collision({1.9, -1.0, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(w.scene().name(*hit), "wall-east");
}

TEST(Collision, AnArmPitchedDownIntoTheTableTouchesIt) {
  SimWorld w(testing::one_table_room(), 1);
  ASSERT_EQ(w.place_robot({0, -0.35, kPi / 2}), Reason::None);
  const ArmChain& chain = w.kinematics().chain(Arm::Left);
  const Frame3 B = planar_frame(w.robot_pose());
  const RobotSpec& s = w.robot_spec();
  auto forearm_hit = [&](const JointVector& q) {
    ChainFrames f;
    chain.forward(q, f);
    return w.scene().first_hit(Capsule{B * f[2].p, B * f[3].p, s.forearm_radius}, kAllClasses);
  };
  // Straight out at shoulder height the arm clears the table top (0.75 m) ...
  EXPECT_FALSE(forearm_hit(JointVector{}).has_value());
  // ... pitched 30 degrees down it reaches into it.
  JointVector down{};
  down[1] = 0.5;
  const auto hit = forearm_hit(down);
  ASSERT_TRUE(hit);
  EXPECT_EQ(w.scene().name(*hit), "table");
}

TEST(Collision, AGraspThroughAnotherCupFailsWithCollision) {
  WorldSpec spec = testing::one_table_room();
  spec.cups[0].position = {0.05, 0.35};
  // A second cup right on the line from the left shoulder to the first cup.
  spec.cups.push_back({"blocker", "table", {0.1, 0.17}, 0.04, 0.10});
  SimWorld w(spec, 1);
  ASSERT_EQ(w.place_robot({0.2, -0.35, kPi / 2}), Reason::None);
  const ManipulationResult r = reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position);
  EXPECT_EQ(r.reason, Reason::Collision);
  EXPECT_EQ(r.collided_with, "blocker");
  bool seen = false;
  for (const SimEvent& e : w.events()) {
    seen |= e.kind == EventKind::Collision && e.subject == "left-arm" && e.other == "blocker";
  }
  EXPECT_TRUE(seen);
  // The arm went back home and holds nothing; the blocker stays where it was.
  EXPECT_TRUE(w.arm(Arm::Left).holding.empty());
  EXPECT_DOUBLE_EQ(w.cup("blocker")->position.y, 0.17);
}

TEST(Collision, TheSameGraspWithoutTheBlockerSucceeds) {
  WorldSpec spec = testing::one_table_room();
  spec.cups[0].position = {0.05, 0.35};
  SimWorld w(spec, 1);
  ASSERT_EQ(w.place_robot({0.2, -0.35, kPi / 2}), Reason::None);
  const ManipulationResult r = reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position);
  EXPECT_EQ(r.reason, Reason::None) << r.collided_with;
  EXPECT_EQ(w.arm(Arm::Left).holding, "cup");
}

TEST(Collision, OneHandCannotReachWhereTheOtherHandIs) {
  WorldSpec spec = testing::one_table_room();
  spec.cups[0].position = {0.0, 0.1};
  spec.cups.push_back({"next", "table", {0.16, 0.1}, 0.04, 0.10});
  SimWorld w(spec, 1);
  ASSERT_EQ(w.place_robot({0.08, -0.45, kPi / 2}), Reason::None);
  // The left hand closes on its cup and stays there, not lifted.
  ASSERT_TRUE(reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position).ok());
  const ManipulationResult r = reach_and_grasp(w, Arm::Right, "next", w.cup("next")->position);
  EXPECT_EQ(r.reason, Reason::Collision);
  EXPECT_EQ(r.collided_with, "left-arm");
  // Once the left arm has lifted its cup into the carry posture the right arm gets through.
  ASSERT_TRUE(lift(w, Arm::Left).ok());
  EXPECT_TRUE(reach_and_grasp(w, Arm::Right, "next", w.cup("next")->position).ok());
}

}  // namespace
}  // namespace arplan::sim
