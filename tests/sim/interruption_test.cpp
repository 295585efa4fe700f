// Actions cut short in the world: an action is computed in full, then cut at an instant of it;
// the world must then be as it was at that instant. The base stops part-way along its path,
// an arm part-way along its motion, a grasp cut before its gripper closed holds nothing, and
// what other actions changed meanwhile stays as they left it.
#include "sim/interruption.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/manipulation.hpp"
#include "sim/navigation.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

const Pose2 kReachCup1{-0.078318, -0.433893, 1.5708};  // where the plans stand to grasp cup-1

// Runs `act` as a projection does: recorded, and finished; the events stay in the world's log.
template <typename Act>
std::vector<SimEvent> recorded(SimWorld& w, ActionRecording& rec, Act act) {
  act();
  rec.finish();
  return w.take_events();
}

std::vector<SimEvent> events_up_to(const std::vector<SimEvent>& all, double t) {
  std::vector<SimEvent> out;
  for (const SimEvent& e : all)
    if (e.time <= t) out.push_back(e);
  return out;
}

TEST(Interruption, ANavigationCutShortLeavesTheRobotPartWayAlongItsPath) {
  SimWorld w(testing::kitchen(), 1);
  const Pose2 start = w.robot_pose();
  const TimeModel& tm = w.time_model();
  NavigationResult r;
  ActionRecording rec(w);
  const auto events = recorded(w, rec, [&] { r = navigate(w, kReachCup1); });
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.path.size(), 2u) << "the kitchen's straight drive to the table";
  const Vec2 to = r.path[1];
  const double heading = std::atan2(to.y - start.y, to.x - start.x);
  const double drive_from =
      tm.navigation_overhead + std::abs(wrap_angle(heading - start.theta)) / tm.turn_speed;
  const double cut = drive_from + 2.0;
  rec.cut_short(cut, events_up_to(events, cut), {});

  const Pose2 at = w.robot_pose();
  EXPECT_NEAR(distance({start.x, start.y}, {at.x, at.y}), 2.0 * tm.forward_speed, 1e-9);
  const double off_line = (to.x - start.x) * (at.y - start.y) - (to.y - start.y) * (at.x - start.x);
  EXPECT_NEAR(off_line, 0, 1e-9) << "on the straight leg";
  EXPECT_NEAR(at.theta, heading, 1e-9);
  EXPECT_DOUBLE_EQ(w.now(), cut);
  const auto stop = w.take_events();
  ASSERT_EQ(stop.size(), 2u);
  EXPECT_EQ(stop[0].kind, EventKind::LocationChanged);
  EXPECT_DOUBLE_EQ(stop[0].pose.x, at.x);
  EXPECT_DOUBLE_EQ(stop[0].time, cut);
  EXPECT_EQ(stop[1].kind, EventKind::ActionInterrupted);
  EXPECT_EQ(stop[1].subject, "robot");

  // The rest of the way costs the overhead and the rest of the drive, not the overhead alone.
  const NavigationResult again = navigate(w, kReachCup1);
  ASSERT_TRUE(again.ok());
  const double rest = distance({at.x, at.y}, to) / tm.forward_speed;
  EXPECT_GT(again.duration, tm.navigation_overhead + rest);
  EXPECT_NEAR(w.robot_pose().x, kReachCup1.x,
              4 * arrival_spread(w.navigation_noise(), again.driven, again.turned).xy);
}

TEST(Interruption, ANavigationCutDuringItsOverheadOrTurnHasNotDriven) {
  SimWorld w(testing::kitchen(), 1);
  const Pose2 start = w.robot_pose();
  ActionRecording rec(w);
  const auto events = recorded(w, rec, [&] { navigate(w, kReachCup1); });
  rec.cut_short(5.0, events_up_to(events, 5.0), {});
  EXPECT_DOUBLE_EQ(w.robot_pose().x, start.x);
  EXPECT_DOUBLE_EQ(w.robot_pose().theta, start.theta);
  const auto stop = w.take_events();
  ASSERT_EQ(stop.size(), 1u) << "no location change: the robot is where it was";
  EXPECT_EQ(stop[0].kind, EventKind::ActionInterrupted);

  // Half-way through the turn towards the table, in place.
  SimWorld v(testing::kitchen(), 1);
  ActionRecording turn(v);
  NavigationResult r;
  const auto turning = recorded(v, turn, [&] { r = navigate(v, kReachCup1); });
  const double heading = std::atan2(r.path[1].y - start.y, r.path[1].x - start.x);
  const double half = 0.5 * std::abs(wrap_angle(heading - start.theta)) / v.time_model().turn_speed;
  turn.cut_short(v.time_model().navigation_overhead + half,
                 events_up_to(turning, v.time_model().navigation_overhead + half), {});
  EXPECT_DOUBLE_EQ(v.robot_pose().x, start.x);
  EXPECT_NEAR(v.robot_pose().theta, 0.5 * (start.theta + heading), 1e-9);
}

SimWorld& at_the_table(SimWorld& w) {
  EXPECT_EQ(w.place_robot({0.1, -0.45, kPi / 2}), Reason::None);
  return w;
}

TEST(Interruption, AGraspCutBeforeTheGripperClosedHoldsNothing) {
  SimWorld w(testing::one_table_room(), 2);
  at_the_table(w);
  const Vec3 cup = w.cup("cup")->position;
  const JointVector home = w.arm(Arm::Left).q;
  ManipulationResult r;
  ActionRecording rec(w);
  const auto events = recorded(w, rec, [&] { r = reach_and_grasp(w, Arm::Left, "cup", cup); });
  ASSERT_TRUE(r.ok());
  const JointVector grasping = w.arm(Arm::Left).q;
  const double end = w.now();  // the gripper closed at the end of the action
  const double closing = end - 0.5 * w.time_model().gripper_close;
  rec.cut_short(closing, events_up_to(events, closing), {Arm::Left, "cup"});

  const CupState& c = *w.cup("cup");
  EXPECT_FALSE(c.held_by);
  EXPECT_EQ(c.on, "table");
  EXPECT_DOUBLE_EQ(c.position.x, cup.x);
  EXPECT_DOUBLE_EQ(c.position.y, cup.y);
  EXPECT_TRUE(w.arm(Arm::Left).holding.empty());
  EXPECT_EQ(w.arm(Arm::Left).q, grasping) << "the arm is out at the cup, its gripper open";
  EXPECT_NE(w.arm(Arm::Left).q, home);
  // The cup is an obstacle again: it stands in the scene, in the way of the base.
  EXPECT_TRUE(w.base_collision({cup.x, cup.y, 0}).has_value());
  const auto stop = w.take_events();
  ASSERT_EQ(stop.size(), 1u);
  EXPECT_EQ(stop[0].kind, EventKind::ActionInterrupted);
  EXPECT_EQ(stop[0].subject, "left-arm");
  EXPECT_EQ(stop[0].other, "cup");
  // A second grasp from where the arm stopped succeeds.
  EXPECT_TRUE(reach_and_grasp(w, Arm::Left, "cup", cup).ok());
}

TEST(Interruption, AGraspCutAtTheInstantItClosedHoldsTheCupOnlyIfThePlanSawIt) {
  for (bool seen : {false, true}) {
    SimWorld w(testing::one_table_room(), 2);
    at_the_table(w);
    ActionRecording rec(w);
    const auto events =
        recorded(w, rec, [&] { reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position); });
    ASSERT_EQ(events.back().kind, EventKind::GraspSucceeded);
    const double closed = events.back().time;
    rec.cut_short(closed, seen ? events : std::vector<SimEvent>{}, {Arm::Left, "cup"});
    EXPECT_EQ(w.cup("cup")->held_by.has_value(), seen);
    EXPECT_EQ(w.arm(Arm::Left).holding, seen ? "cup" : "");
  }
}

TEST(Interruption, AnArmMotionCutShortLeavesTheArmAndItsLoadPartWay) {
  SimWorld w(testing::one_table_room(), 2);
  at_the_table(w);
  ASSERT_TRUE(reach_and_grasp(w, Arm::Left, "cup", w.cup("cup")->position).ok());
  w.take_events();
  const JointVector before = w.arm(Arm::Left).q;
  const double z_before = w.cup("cup")->position.z;
  const double t0 = w.now();
  ActionRecording rec(w);
  const auto events = recorded(w, rec, [&] { ASSERT_TRUE(lift(w, Arm::Left).ok()); });
  const JointVector after = w.arm(Arm::Left).q;
  const double cut = t0 + 0.1;  // early in the motion that raises the cup
  rec.cut_short(cut, events_up_to(events, cut), {Arm::Left, "cup"});

  const JointVector q = w.arm(Arm::Left).q;
  EXPECT_NE(q, before);
  EXPECT_NE(q, after);
  EXPECT_EQ(w.arm(Arm::Left).holding, "cup");
  // Still carried, and carried with the gripper: it left the table but has not reached the top.
  const CupState& c = *w.cup("cup");
  const Eigen::Vector3d g =
      (planar_frame(w.robot_pose()) * w.kinematics().chain(Arm::Left).tool(q)).p;
  EXPECT_NEAR(c.position.z, g.z() - c.height / 2, 1e-9);
  EXPECT_GT(c.position.z, z_before);
  EXPECT_LT(c.position.z, z_before + w.robot_spec().lift_height);
  const auto stop = w.take_events();
  ASSERT_EQ(stop.size(), 1u);
  EXPECT_NEAR(stop[0].position.z, g.z(), 1e-9) << "the event says where the gripper stopped";
}

TEST(Interruption, ACutLeavesWhatOtherActionsChangedMeanwhile) {
  SimWorld w(testing::kitchen(), 1);
  ActionRecording rec(w);
  const auto events = recorded(w, rec, [&] { navigate(w, kReachCup1); });
  // Another module moved the right arm while the navigation's events were being replayed.
  JointVector raised = w.arm(Arm::Right).q;
  raised[1] += 0.3;
  WorldState s = w.state();
  s.arms[static_cast<int>(Arm::Right)].q = raised;
  w.restore(s, w.now());
  rec.cut_short(14.0, events_up_to(events, 14.0), {});
  EXPECT_EQ(w.arm(Arm::Right).q, raised);
  EXPECT_NE(w.robot_pose().x, kReachCup1.x);
}

}  // namespace
}  // namespace arplan::sim
