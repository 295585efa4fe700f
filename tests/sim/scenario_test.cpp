// The learning scenario: the shape of the success region (graspable from in front of a cup at
// the edge, never for a cup 0.5 m deep, left arm's region to the cup's right seen from the
// robot), determinism, estimate errors that miss, and bad input that fails cleanly.
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sweep.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

SweepRequest request(Vec2 cup, Arm arm) {
  SweepRequest rq;
  rq.cup = cup;
  rq.arm = arm;
  rq.half_extent = 0.8;
  rq.seed = 9;
  return rq;
}

struct Region {
  int cells = 0;
  double mean_x = 0, mean_y = 0;
};

Region region(const SuccessMap& m) {
  Region r;
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      if (m.at(ix, iy) != Reason::None) continue;
      const Vec2 c = m.centre(ix, iy);
      ++r.cells;
      r.mean_x += c.x;
      r.mean_y += c.y;
    }
  }
  if (r.cells) r.mean_x /= r.cells, r.mean_y /= r.cells;
  return r;
}

// In the one-table room the robot in front of the table faces +y, so its right is +x.
TEST(SuccessRegion, ACupAtTheEdgeIsGraspableFromInFront) {
  const WorldSpec w = testing::one_table_room();
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const SuccessMap m = sweep_success_map(w, request({0, 0.1}, arm));
    const Region r = region(m);
    EXPECT_GT(r.cells, 60) << arm_name(arm);
    // In front of the table, not inside it, and within arm's reach of the cup.
    EXPECT_LT(r.mean_y, -0.3);
    EXPECT_GT(r.mean_y, -0.75);
    for (int iy = 0; iy < m.ny; ++iy) {
      for (int ix = 0; ix < m.nx; ++ix) {
        if (m.at(ix, iy) != Reason::None) continue;
        const Vec2 c = m.centre(ix, iy);
        EXPECT_LT(c.y, -RobotSpec{}.base_radius);
        EXPECT_LT(distance(c, {0, 0.1}), 1.0);
      }
    }
  }
}

TEST(SuccessRegion, ACupHalfAMetreIntoTheTableIsOutOfReach) {
  // A 1 m deep table, so the cup is half a metre from the front and from the back edge.
  WorldSpec w = testing::one_table_room();
  w.tables[0].pose = {0, 0.5, 0};
  w.tables[0].width = 1.0;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    SweepRequest rq = request({0, 0.5}, arm);
    rq.half_extent = 1.2;
    // The reach itself, from exactly where the robot was sent.
    rq.noise = NavigationNoise::none();
    const SuccessMap m = sweep_success_map(w, rq);
    EXPECT_EQ(m.successes(), 0) << arm_name(arm);
    // Not for want of trying: most places around the table are open floor, where the arm
    // simply cannot reach.
    EXPECT_GT(std::count(m.outcome.begin(), m.outcome.end(), Reason::IkFailure), 1000);
  }
}

TEST(SuccessRegion, EachArmsRegionLiesToTheOtherSideOfTheCup) {
  const WorldSpec w = testing::one_table_room();
  // Without navigation's errors, which come from one start on one side, the robot's own
  // symmetry shows exactly.
  SweepRequest l = request({0, 0.1}, Arm::Left), r = request({0, 0.1}, Arm::Right);
  l.noise = r.noise = NavigationNoise::none();
  const Region left = region(sweep_success_map(w, l));
  const Region right = region(sweep_success_map(w, r));
  // Seen from the robot facing the table (+y), its right is +x: the left arm's region lies to
  // the cup's right, the right arm's to its left.
  EXPECT_GT(left.mean_x, 0.05);
  EXPECT_LT(right.mean_x, -0.05);
  // The robot is symmetric, so the regions mirror each other.
  EXPECT_EQ(left.cells, right.cells);
  EXPECT_NEAR(left.mean_x, -right.mean_x, 1e-9);
}

TEST(SuccessRegion, DeeperCupsNeedTheRobotCloserAndSucceedLess) {
  const WorldSpec w = testing::one_table_room();
  const Region edge = region(sweep_success_map(w, request({0, 0.1}, Arm::Left)));
  const Region deep = region(sweep_success_map(w, request({0, 0.3}, Arm::Left)));
  EXPECT_GT(deep.cells, 0);
  EXPECT_LT(deep.cells, edge.cells);
  EXPECT_GT(deep.mean_y, edge.mean_y);
}

ScenarioInput in_front(Arm arm) {
  ScenarioInput in;
  in.goal = {0.1, -0.45, 0};
  in.cup_true = {0, 0.1};
  in.cup_estimate = {0, 0.1};
  in.arm = arm;
  in.seed = 4;
  return in;
}

TEST(Scenario, SucceedsFromAGoodPlaceAndTakesSimulatedTime) {
  const ScenarioOutcome o = execute_scenario(testing::one_table_room(), in_front(Arm::Left));
  EXPECT_TRUE(o.success) << reason_name(o.reason);
  EXPECT_EQ(o.reason, Reason::None);
  // Navigation from the start 1.2 m back, then reach, grasp and lift.
  EXPECT_GT(o.duration, TimeModel{}.navigation_overhead + 2.0);
  EXPECT_LT(o.duration, TimeModel{}.navigation_overhead + 15.0);
  // The goal was turned to face the table's edge.
  EXPECT_NEAR(o.goal.theta, kPi / 2, 1e-12);
  EXPECT_EQ(o.goal.x, 0.1);
  EXPECT_EQ(o.goal.y, -0.45);
}

// The robot drives to its goal and stops near it, not on it, and believes it stands elsewhere
// again: three poses, all within a few standard deviations of each other.
TEST(Scenario, RecordsTheGoalThePoseReachedAndTheBelief) {
  ScenarioRunner runner(testing::one_table_room());
  const NavigationNoise n;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    ScenarioInput in = in_front(Arm::Left);
    in.seed = seed;
    const ScenarioOutcome o = runner.run(in);
    ASSERT_NE(o.reason, Reason::Blocked);
    const double off = distance({o.reached.x, o.reached.y}, {o.goal.x, o.goal.y});
    EXPECT_GT(off, 1e-6) << "seed " << seed;
    EXPECT_LT(off, 0.15);
    const double wrong = distance({o.belief.pose.x, o.belief.pose.y}, {o.reached.x, o.reached.y});
    EXPECT_GT(wrong, 1e-6);
    EXPECT_LT(wrong, 5 * n.localisation_along);
    EXPECT_GT(o.belief.covariance[0], 0);
    EXPECT_GT(o.belief.covariance[2], 0);
  }
}

TEST(Scenario, StartsFromTheGivenStart) {
  ScenarioRunner runner(testing::one_table_room());
  ScenarioInput in = in_front(Arm::Left);
  const ScenarioOutcome from_world_start = runner.run(in);
  in.start = Pose2{-1.0, -1.4, 0};  // further away: a longer drive
  const ScenarioOutcome further = runner.run(in);
  EXPECT_GT(further.duration, from_world_start.duration + 1.0);
  in.start = Pose2{0, 0.4, 0};  // inside the table
  EXPECT_EQ(runner.run(in).reason, Reason::Blocked);
}

TEST(Scenario, AWrongEstimateMissesTheTrueCup) {
  ScenarioInput in = in_front(Arm::Left);
  in.cup_estimate = {0.06, 0.1};
  const ScenarioOutcome o = execute_scenario(testing::one_table_room(), in);
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.reason, Reason::MissedObject);
}

TEST(Scenario, TheSameSeedGivesTheSameOutcome) {
  ScenarioRunner runner(testing::one_table_room());
  ScenarioInput in = in_front(Arm::Left);
  // At the edge of the capture region, where execution noise decides.
  in.cup_estimate = {0.026, 0.1};
  int successes = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    in.seed = seed;
    const ScenarioOutcome a = runner.run(in);
    const ScenarioOutcome b = runner.run(in);
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.duration, b.duration);
    successes += a.success;
  }
  // The noise matters here: some seeds succeed and some miss.
  EXPECT_GT(successes, 0);
  EXPECT_LT(successes, 40);
}

TEST(Scenario, BadInputFailsWithAReason) {
  ScenarioRunner runner(testing::one_table_room());
  ScenarioInput in = in_front(Arm::Right);
  in.goal.x = NAN;
  EXPECT_EQ(runner.run(in).reason, Reason::InvalidInput);
  in = in_front(Arm::Right);
  in.cup_estimate.y = INFINITY;
  EXPECT_EQ(runner.run(in).reason, Reason::InvalidInput);
  in = in_front(Arm::Right);
  in.goal = {0, 0.4, 0};  // inside the table
  const ScenarioOutcome inside = runner.run(in);
  EXPECT_EQ(inside.reason, Reason::Blocked);
  EXPECT_EQ(inside.collided_with, "table");
  in.goal = {7, 0, 0};
  EXPECT_EQ(runner.run(in).reason, Reason::OutOfBounds);
  in = in_front(Arm::Right);
  in.cup_true = {3, 3};  // off the table
  EXPECT_EQ(runner.run(in).reason, Reason::NoSupport);
  EXPECT_THROW(ScenarioRunner(testing::one_table_room(), "teapot"), std::invalid_argument);
  // The runner is still usable after all that.
  EXPECT_TRUE(runner.run(in_front(Arm::Left)).success);
}

}  // namespace
}  // namespace arplan::sim
