// The wavefront planner and path following: around a blocking obstacle, and failing with a
// reason (never hanging) for blocked, enclosed, out-of-bounds and NaN goals. Arrival near the
// goal with an error of the documented size, and a belief off the truth by the localisation
// error, with its covariance.
#include "sim/navigation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

// A 6 x 4 m room with a 3 m wall of boxes across the middle between start and goal.
WorldSpec room_with_barrier() {
  WorldSpec w;
  w.room.min = {-3, -2};
  w.room.max = {3, 2};
  w.obstacles.push_back({"barrier", ObstacleKind::Box, {0, -0.5, 0}, {0.2, 3.0, 1.0}});
  w.robot_start = {-1.5, -1.0, 0};
  return w;
}

double polyline_length(const std::vector<Vec2>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += distance(p[i - 1], p[i]);
  return l;
}

TEST(Navigation, ThePathGoesAroundABlockingObstacle) {
  SimWorld w(room_with_barrier(), 1);
  const Pose2 goal{1.5, -1.0, 0};
  const NavigationResult r = navigate(w, goal);
  ASSERT_TRUE(r.ok()) << reason_name(r.reason);
  // Straight through would be 3 m; around the barrier's north end (y = 1) is much longer.
  EXPECT_GT(polyline_length(r.path), 5.0);
  bool passes_north = false;
  for (const Vec2& p : r.path) passes_north |= p.y > 1.0 + w.robot_spec().base_radius;
  EXPECT_TRUE(passes_north);
  // Every leg is free for the real footprint, checked densely.
  for (size_t i = 1; i < r.path.size(); ++i) {
    for (double t = 0; t <= 1.0; t += 0.01) {
      const Pose2 p{r.path[i - 1].x + t * (r.path[i].x - r.path[i - 1].x),
                    r.path[i - 1].y + t * (r.path[i].y - r.path[i - 1].y), 0};
      ASSERT_FALSE(w.base_collision(p).has_value()) << p.x << ", " << p.y;
    }
  }
  // Near the goal, within four standard deviations of the arrival error for this path.
  const double sd = arrival_spread(w.navigation_noise(), r.driven, r.turned).xy;
  EXPECT_GT(r.driven, 5.0);
  EXPECT_NEAR(w.robot_pose().x, goal.x, 4 * sd);
  EXPECT_NEAR(w.robot_pose().y, goal.y, 4 * sd);
  ASSERT_FALSE(w.events().empty());
  EXPECT_EQ(w.events().back().kind, EventKind::LocationChanged);
  EXPECT_DOUBLE_EQ(w.events().back().time, w.now());
  EXPECT_GT(r.duration, w.time_model().navigation_overhead + 5.0 / w.time_model().forward_speed);
}

TEST(Navigation, AGoalInsideAnObstacleIsBlocked) {
  SimWorld w(room_with_barrier(), 1);
  const NavigationResult r = navigate(w, {0.05, -0.5, 0});
  EXPECT_EQ(r.reason, Reason::Blocked);
  EXPECT_EQ(r.blocked_by, "barrier");
  EXPECT_EQ(w.events().back().kind, EventKind::NavigationFailed);
  EXPECT_NEAR(w.robot_pose().x, -1.5, 1e-12);
}

TEST(Navigation, AnEnclosedGoalHasNoPath) {
  WorldSpec spec = room_with_barrier();
  spec.obstacles.clear();
  // A closed pen of four boxes around (1.5, 0).
  spec.obstacles.push_back({"pen-w", ObstacleKind::Box, {0.8, 0, 0}, {0.1, 1.5, 1}});
  spec.obstacles.push_back({"pen-e", ObstacleKind::Box, {2.2, 0, 0}, {0.1, 1.5, 1}});
  spec.obstacles.push_back({"pen-s", ObstacleKind::Box, {1.5, -0.7, 0}, {1.5, 0.1, 1}});
  spec.obstacles.push_back({"pen-n", ObstacleKind::Box, {1.5, 0.7, 0}, {1.5, 0.1, 1}});
  SimWorld w(spec, 1);
  const NavigationResult r = navigate(w, {1.5, 0, 0});
  EXPECT_EQ(r.reason, Reason::NoPath);
}

TEST(Navigation, BadGoalsFailWithAReason) {
  SimWorld w(room_with_barrier(), 1);
  EXPECT_EQ(navigate(w, {NAN, 0, 0}).reason, Reason::InvalidInput);
  EXPECT_EQ(navigate(w, {0, 0, INFINITY}).reason, Reason::InvalidInput);
  EXPECT_EQ(navigate(w, {10, 0, 0}).reason, Reason::OutOfBounds);
  EXPECT_EQ(navigate(w, {-3.5, -1, 0}).reason, Reason::OutOfBounds);
  EXPECT_EQ(navigate(w, {2.95, 0, 0}).reason, Reason::Blocked);  // against the east wall
  EXPECT_NEAR(w.robot_pose().x, -1.5, 1e-12);
}

TEST(Navigation, TheRobotCanLeaveAndReturnToAPlaceHardAgainstTheTable) {
  // Grasping places lie closer to the table than the planner's safety margin.
  SimWorld w(testing::one_table_room(), 1);
  const Pose2 close{0, -0.29, kPi / 2};
  ASSERT_FALSE(w.base_collision(close).has_value());
  ASSERT_TRUE(navigate(w, close).ok());
  ASSERT_TRUE(navigate(w, {1.0, -1.0, 0}).ok());
  ASSERT_TRUE(navigate(w, close).ok());
}

struct Spread {
  double mean = 0, sd = 0;
};

Spread spread(const std::vector<double>& xs) {
  Spread s;
  for (double x : xs) s.mean += x;
  s.mean /= static_cast<double>(xs.size());
  for (double x : xs) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(xs.size() - 1));
  return s;
}

// In the kitchen, from its south-west corner to a place in front of the table: 2.3 m of driving.
constexpr Pose2 kBeforeTheTable{0.05, -0.47, kPi / 2};

TEST(NavigationNoise, TheRobotStopsNearItsGoalNotOnItWithTheDocumentedSpread) {
  std::vector<double> ex, ey, et;
  double sd_xy = 0, sd_theta = 0;
  for (uint64_t seed = 0; seed < 400; ++seed) {
    SimWorld w(testing::kitchen(), seed);
    const NavigationResult r = navigate(w, kBeforeTheTable);
    ASSERT_TRUE(r.ok()) << reason_name(r.reason);
    EXPECT_EQ(r.reached.x, w.robot_pose().x);
    ex.push_back(r.reached.x - kBeforeTheTable.x);
    ey.push_back(r.reached.y - kBeforeTheTable.y);
    et.push_back(wrap_angle(r.reached.theta - kBeforeTheTable.theta));
    EXPECT_NE(ex.back(), 0.0);
    const ArrivalSpread a = arrival_spread(w.navigation_noise(), r.driven, r.turned);
    sd_xy = a.xy;
    sd_theta = a.theta;
  }
  // The path grows the error beyond settling alone.
  const NavigationNoise n;
  EXPECT_GT(sd_xy, 2 * n.settle_xy);
  // 400 draws: the sample's spread is within 15 % of the model's, its mean near zero.
  for (const auto& [e, sd] : {std::pair{ex, sd_xy}, {ey, sd_xy}, {et, sd_theta}}) {
    const Spread s = spread(e);
    EXPECT_NEAR(s.sd, sd, 0.15 * sd);
    EXPECT_NEAR(s.mean, 0, 4 * sd / std::sqrt(400.0));
  }
}

TEST(NavigationNoise, TheArrivalErrorGrowsWithThePath) {
  const NavigationNoise n;
  const ArrivalSpread none = arrival_spread(n, 0, 0);
  EXPECT_DOUBLE_EQ(none.xy, n.settle_xy);
  EXPECT_DOUBLE_EQ(none.theta, n.settle_theta);
  const ArrivalSpread far = arrival_spread(n, 3, 0), turned = arrival_spread(n, 0, kPi);
  EXPECT_DOUBLE_EQ(far.xy, std::hypot(n.settle_xy, 3 * n.xy_per_metre));
  EXPECT_DOUBLE_EQ(turned.theta, std::hypot(n.settle_theta, kPi * n.theta_per_radian));
  EXPECT_GT(arrival_spread(n, 6, 1).xy, far.xy);
}

TEST(NavigationNoise, TheSameSeedArrivesAtTheSamePose) {
  SimWorld a(testing::kitchen(), 5), b(testing::kitchen(), 5), c(testing::kitchen(), 6);
  const NavigationResult ra = navigate(a, kBeforeTheTable), rb = navigate(b, kBeforeTheTable);
  const NavigationResult rc = navigate(c, kBeforeTheTable);
  EXPECT_EQ(ra.reached.x, rb.reached.x);
  EXPECT_EQ(ra.reached.theta, rb.reached.theta);
  EXPECT_EQ(ra.belief.pose.y, rb.belief.pose.y);
  EXPECT_NE(ra.reached.x, rc.reached.x);
  // And again after a reset to the same seed.
  a.reset(5);
  EXPECT_EQ(navigate(a, kBeforeTheTable).reached.y, ra.reached.y);
}

// The belief is off the truth by the localisation error, along and across the heading with the
// documented deviations, and the covariance reported is the one it is drawn from.
TEST(NavigationNoise, TheBeliefDiffersFromTheTruthByTheLocalisationError) {
  const NavigationNoise n;
  std::vector<double> along, across, dtheta;
  for (uint64_t seed = 0; seed < 400; ++seed) {
    SimWorld w(testing::kitchen(), seed);
    const NavigationResult r = navigate(w, kBeforeTheTable);
    ASSERT_TRUE(r.ok());
    const PoseBelief& b = w.robot_belief();
    EXPECT_EQ(b.pose.x, r.belief.pose.x);
    const Vec2 off = to_local(r.reached, {b.pose.x, b.pose.y});
    along.push_back(off.x);
    across.push_back(off.y);
    dtheta.push_back(wrap_angle(b.pose.theta - r.reached.theta));
    const double c = std::cos(r.reached.theta), s = std::sin(r.reached.theta);
    const double va = n.localisation_along * n.localisation_along;
    const double vc = n.localisation_across * n.localisation_across;
    EXPECT_NEAR(b.covariance[0], c * c * va + s * s * vc, 1e-15);
    EXPECT_NEAR(b.covariance[1], c * s * (va - vc), 1e-15);
    EXPECT_NEAR(b.covariance[2], s * s * va + c * c * vc, 1e-15);
    EXPECT_DOUBLE_EQ(b.theta_variance, n.localisation_theta * n.localisation_theta);
  }
  EXPECT_NEAR(spread(along).sd, n.localisation_along, 0.15 * n.localisation_along);
  EXPECT_NEAR(spread(across).sd, n.localisation_across, 0.15 * n.localisation_across);
  EXPECT_NEAR(spread(dtheta).sd, n.localisation_theta, 0.15 * n.localisation_theta);
}

TEST(NavigationNoise, WithoutNoiseTheRobotLandsOnItsGoalAndKnowsIt) {
  SimWorld w(testing::kitchen(), 3, RobotSpec{}, TimeModel{}, PerceptionModel{},
             NavigationNoise::none());
  const NavigationResult r = navigate(w, kBeforeTheTable);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.reached.x, kBeforeTheTable.x, 1e-12);
  EXPECT_NEAR(r.reached.y, kBeforeTheTable.y, 1e-12);
  EXPECT_EQ(r.belief.pose.x, r.reached.x);
  EXPECT_EQ(r.belief.covariance[0], 0);
}

// An error that would push the base into the table stops it short instead.
TEST(NavigationNoise, TheBaseStopsShortOfWhatTheErrorWouldPushItInto) {
  const double touching = -RobotSpec{}.base_radius - 0.002;  // 2 mm off the table's edge
  for (uint64_t seed = 0; seed < 100; ++seed) {
    SimWorld w(testing::kitchen(), seed);
    const NavigationResult r = navigate(w, {0.05, touching, kPi / 2});
    ASSERT_TRUE(r.ok()) << reason_name(r.reason);
    EXPECT_FALSE(w.base_collision(w.robot_pose()).has_value());
  }
}

}  // namespace
}  // namespace arplan::sim
