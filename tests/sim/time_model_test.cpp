// The time model against the paper's Section VII: two cups picked with two navigations and two
// grasps take about 48 s, with one navigation and two grasps about 32 s, whatever their spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sim/manipulation.hpp"
#include "sim/navigation.hpp"
#include "sim/perception.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

// Perceive a cup from where the robot stands, grasp it with `arm` from the estimate, lift it.
void pick(SimWorld& w, const std::string& cup, Arm arm) {
  const PerceptionResult seen = perceive(w, cup);
  ASSERT_TRUE(seen.ok()) << reason_name(seen.reason);
  const ManipulationResult g = reach_and_grasp(w, arm, cup, seen.detections.front().position);
  ASSERT_TRUE(g.ok()) << reason_name(g.reason) << " " << g.collided_with;
  ASSERT_TRUE(lift(w, arm).ok());
}

WorldSpec kitchen_with_cups(double separation) {
  WorldSpec spec = testing::kitchen();
  spec.cups[0].position = {-separation / 2, 0.1};
  spec.cups[1].position = {separation / 2, 0.1};
  return spec;
}

// Where the robot stands for one cup: behind it and a little towards the grasping arm's side
// (the left arm's cups lie on the robot's left), facing the table, as a fixed offset would.
Pose2 place_for(Vec2 cup, Arm arm) {
  return {cup.x + (arm == Arm::Left ? 0.05 : -0.05), -0.47, kPi / 2};
}

double two_navigations(double separation, uint64_t seed) {
  SimWorld w(kitchen_with_cups(separation), seed);
  EXPECT_TRUE(navigate(w, place_for({-separation / 2, 0.1}, Arm::Left)).ok());
  pick(w, "cup-1", Arm::Left);
  EXPECT_TRUE(navigate(w, place_for({separation / 2, 0.1}, Arm::Right)).ok());
  pick(w, "cup-2", Arm::Right);
  return w.now();
}

double one_navigation(double separation, uint64_t seed) {
  SimWorld w(kitchen_with_cups(separation), seed);
  EXPECT_TRUE(navigate(w, {0, -0.47, kPi / 2}).ok());
  pick(w, "cup-1", Arm::Left);
  pick(w, "cup-2", Arm::Right);
  return w.now();
}

// Prints the range of durations measured, so the test's output is where the figures are read
// (sim/README.md quotes none), and records it in the test's XML report.
void report(const char* what, double lo, double hi, double paper) {
  char line[160];
  std::snprintf(line, sizeof line, "%.2f-%.2f s (the paper: %.0f s)", lo, hi, paper);
  std::printf("[ figures  ] %s: %s\n", what, line);
  ::testing::Test::RecordProperty(what, line);
}

TEST(TimeModel, TwoCupsTakeAboutFortyEightSecondsWithTwoNavigations) {
  double lo = 1e9, hi = 0;
  for (double sep : {0.20, 0.30, 0.40, 0.45}) {
    const double t = two_navigations(sep, 3);
    EXPECT_NEAR(t, 48.0, 3.0) << "cups " << sep << " m apart";
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  report("two cups 0.20-0.45 m apart, a navigation for each", lo, hi, 48);
}

TEST(TimeModel, TwoCupsTakeAboutThirtyTwoSecondsFromOnePlace) {
  double lo = 1e9, hi = 0;
  for (double sep : {0.20, 0.30, 0.40}) {
    const double t = one_navigation(sep, 3);
    EXPECT_NEAR(t, 32.0, 3.0) << "cups " << sep << " m apart";
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  report("two cups 0.20-0.40 m apart, one navigation for both", lo, hi, 32);
}

TEST(TimeModel, NavigationChargesOverheadTurnsAndDistance) {
  // Without arrival errors, so each leg is exactly the one asked for.
  SimWorld w(testing::one_table_room(), 1, RobotSpec{}, TimeModel{}, PerceptionModel{},
             NavigationNoise::none());
  const TimeModel& tm = w.time_model();
  // Straight ahead along the heading the robot already has: overhead plus distance only.
  const Pose2 start = w.robot_pose();
  const NavigationResult r = navigate(w, {start.x, start.y + 0.5, start.theta});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.duration, tm.navigation_overhead + 0.5 / tm.forward_speed, 1e-6);
  // Turning in place only: overhead plus the turn.
  const NavigationResult turn = navigate(w, {start.x, start.y + 0.5, 0});
  ASSERT_TRUE(turn.ok());
  EXPECT_NEAR(turn.duration, tm.navigation_overhead + (kPi / 2) / tm.turn_speed, 1e-6);
}

}  // namespace
}  // namespace arplan::sim
