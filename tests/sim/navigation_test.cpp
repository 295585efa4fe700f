// The wavefront planner and path following: around a blocking obstacle, and failing with a
// reason (never hanging) for blocked, enclosed, out-of-bounds and NaN goals.
#include "sim/navigation.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_NEAR(w.robot_pose().x, goal.x, 1e-9);
  EXPECT_NEAR(w.robot_pose().y, goal.y, 1e-9);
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

}  // namespace
}  // namespace arplan::sim
