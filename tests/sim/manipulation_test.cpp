// Grasp, lift and put-down as process modules: the truth changes with them, each emits its
// timestamped event, and misuse fails with a reason.
#include "sim/manipulation.hpp"

#include <gtest/gtest.h>

#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

SimWorld& at_the_table(SimWorld& w) {
  EXPECT_EQ(w.place_robot({0.1, -0.45, kPi / 2}), Reason::None);
  return w;
}

TEST(Manipulation, GraspLiftAndPutDownMoveTheTrueCup) {
  SimWorld w(testing::one_table_room(), 2);
  at_the_table(w);
  ASSERT_TRUE(reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position).ok());
  EXPECT_EQ(w.cup("cup")->held_by, Arm::Left);
  const double z_held = w.cup("cup")->position.z;
  ASSERT_TRUE(lift(w, Arm::Left).ok());
  // Off the table and brought in to the carry posture, clear of the table top.
  EXPECT_EQ(w.arm(Arm::Left).q, carry_posture(w.robot_spec(), Arm::Left));
  EXPECT_GT(w.cup("cup")->position.z, z_held + 0.03);
  EXPECT_LT(w.cup("cup")->position.y, 0.0);
  const ManipulationResult put = put_down(w, Arm::Left, {0.05, 0.2});
  ASSERT_TRUE(put.ok()) << reason_name(put.reason);
  const CupState& c = *w.cup("cup");
  EXPECT_FALSE(c.held_by);
  EXPECT_EQ(c.on, "table");
  EXPECT_DOUBLE_EQ(c.position.x, 0.05);
  EXPECT_DOUBLE_EQ(c.position.z, 0.75);
  EXPECT_TRUE(w.arm(Arm::Left).holding.empty());

  std::vector<EventKind> kinds;
  double last = 0;
  for (const SimEvent& e : w.events()) {
    kinds.push_back(e.kind);
    EXPECT_GE(e.time, last);
    last = e.time;
  }
  EXPECT_EQ(kinds, (std::vector<EventKind>{EventKind::GraspSucceeded, EventKind::ObjectLifted,
                                           EventKind::ObjectPutDown}));
  EXPECT_GT(w.now(), last);  // the arm's return home after letting go takes time too
}

TEST(Manipulation, MisuseFailsWithAReason) {
  SimWorld w(testing::one_table_room(), 2);
  at_the_table(w);
  EXPECT_EQ(lift(w, Arm::Right).reason, Reason::NotHolding);
  EXPECT_EQ(put_down(w, Arm::Right, {0, 0.2}).reason, Reason::NotHolding);
  EXPECT_EQ(reach_and_grasp(w, Arm::Left, "saucer", {0, 0.1, 0.75}).reason, Reason::UnknownObject);
  EXPECT_EQ(reach_and_grasp(w, Arm::Left, "cup", {NAN, 0.1, 0.75}).reason, Reason::InvalidInput);
  ASSERT_TRUE(reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position).ok());
  EXPECT_EQ(reach_and_grasp(w, Arm::Right, "cup", w.cup("cup")->position).reason, Reason::ArmBusy);
  EXPECT_EQ(put_down(w, Arm::Left, {0, -0.6}).reason, Reason::NoSupport);
  EXPECT_EQ(w.arm(Arm::Left).holding, "cup");
}

TEST(Manipulation, AGraspPlannedFromABadEstimateMissesAndSaysSo) {
  SimWorld w(testing::one_table_room(), 2);
  at_the_table(w);
  const Vec3 truth = w.cup("cup")->position;
  // Six centimetres to the side: the jaws close beside the true cup.
  const ManipulationResult r =
      reach_and_grasp(w, Arm::Left, "cup", {truth.x + 0.06, truth.y, truth.z});
  EXPECT_EQ(r.reason, Reason::MissedObject);
  EXPECT_GT(r.duration, 0);
  EXPECT_EQ(w.events().back().kind, EventKind::GraspFailed);
  EXPECT_EQ(w.events().back().reason, Reason::MissedObject);
  EXPECT_EQ(w.cup("cup")->on, "table");
}

TEST(Manipulation, AnEstimateTooFarAwayDrivesTheForearmIntoTheTrueCup) {
  SimWorld w(testing::one_table_room(), 2);
  at_the_table(w);
  const Vec3 truth = w.cup("cup")->position;
  const ManipulationResult r =
      reach_and_grasp(w, Arm::Left, "cup", {truth.x, truth.y + 0.08, truth.z});
  EXPECT_EQ(r.reason, Reason::Collision);
  EXPECT_EQ(r.collided_with, "cup");
}

TEST(Manipulation, ACupOutOfReachIsAnIkFailure) {
  SimWorld w(testing::one_table_room(), 2);
  ASSERT_EQ(w.place_robot({1.4, -1.2, kPi / 2}), Reason::None);
  const ManipulationResult r = reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position);
  EXPECT_EQ(r.reason, Reason::IkFailure);
  EXPECT_EQ(w.arm(Arm::Left).q, home_posture(w.robot_spec(), Arm::Left));
}

}  // namespace
}  // namespace arplan::sim
