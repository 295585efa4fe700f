// Table-edge frames on tables at any pose, and which table holds a point.
#include "learning/geometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

void expect_near(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  EXPECT_NEAR(a.x(), b.x(), 1e-12);
  EXPECT_NEAR(a.y(), b.y(), 1e-12);
}

TEST(TableEdgeFrame, TheKitchenFrontEdgeIsTheWorldFrame) {
  const TableEdgeFrame f = nearest_edge_frame(testing::kitchen_table(), {0.3, 0.1});
  expect_near(f.origin, {0, 0});
  expect_near(f.along, {1, 0});
  expect_near(f.to_local({0.3, 0.1}), {0.3, 0.1});
  EXPECT_NEAR(f.facing_heading(), M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(f.half_length, 0.8);
}

TEST(TableEdgeFrame, PicksTheNearestEdgeCounterClockwise) {
  const TableGeometry t = testing::kitchen_table();  // x in [-0.8, 0.8], y in [0, 0.8]
  const TableEdgeFrame right = nearest_edge_frame(t, {0.75, 0.4});
  expect_near(right.origin, {0.8, 0.4});
  expect_near(right.along, {0, 1});
  expect_near(right.into(), {-1, 0});
  EXPECT_NEAR(right.facing_heading(), M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(right.half_length, 0.4);
  const TableEdgeFrame back = nearest_edge_frame(t, {0.1, 0.75});
  expect_near(back.origin, {0, 0.8});
  expect_near(back.along, {-1, 0});
  EXPECT_NEAR(back.facing_heading(), -M_PI / 2, 1e-12);
  const TableEdgeFrame left = nearest_edge_frame(t, {-0.78, 0.5});
  expect_near(left.origin, {-0.8, 0.4});
  EXPECT_NEAR(left.facing_heading(), 0, 1e-12);
}

TEST(TableEdgeFrame, RotatedTableRoundTripsAndRotatesTheFrame) {
  TableGeometry t = testing::kitchen_table();
  t.centre = {2, 3};
  t.yaw = 0.7;
  const Eigen::Vector2d cup = t.centre + Eigen::Rotation2Dd(0.7) * Eigen::Vector2d(0.2, -0.2);
  const TableEdgeFrame f = nearest_edge_frame(t, cup);
  expect_near(f.along, {std::cos(0.7), std::sin(0.7)});
  expect_near(f.to_local(cup), {0.2, 0.2});
  expect_near(f.to_world(f.to_local({-4, 1.5})), {-4, 1.5});
  EXPECT_NEAR(f.facing_heading(), 0.7 + M_PI / 2, 1e-12);
  expect_near(f.rotation() * Eigen::Vector2d(0.2, 0.2) + f.origin, cup);
}

TEST(TableGeometry, SupportingTableFindsTheTopOrNothing) {
  TableGeometry a = testing::kitchen_table();
  TableGeometry b = a;
  b.name = "side";
  b.centre = {3, 0};
  b.yaw = M_PI / 2;
  EXPECT_TRUE(on_table_top(b, {3.3, 0.7}));  // 0.8 along its rotated length
  EXPECT_FALSE(on_table_top(b, {3.5, 0}));   // 0.4 across is its edge, 0.5 is off
  EXPECT_FALSE(on_table_top(a, {0.75, 0.4}, 0.1));
  EXPECT_EQ(supporting_table({a, b}, {3.1, -0.5})->name, "side");
  EXPECT_EQ(supporting_table({a, b}, {0, 0.4})->name, "kitchen-table");
  EXPECT_FALSE(supporting_table({a, b}, {1.5, 1.5}).has_value());
}

TEST(TableGeometry, ClampingPutsAPointOnTheTopInsideTheMargin) {
  TableGeometry t;
  t.centre = {1, 2};
  t.yaw = M_PI / 2;  // length along the world's y
  t.length = 1.6;
  t.width = 0.8;
  const Eigen::Vector2d inside(1.1, 2.3);
  EXPECT_TRUE(clamp_to_table_top(t, inside, 0.04).isApprox(inside));
  // 1 m east of the centre lies beyond the top's 0.4 m half width: back to 0.36 m.
  const Eigen::Vector2d off = clamp_to_table_top(t, {2.0, 2.1}, 0.04);
  EXPECT_NEAR(off.x(), 1.36, 1e-12);
  EXPECT_NEAR(off.y(), 2.1, 1e-12);
  EXPECT_TRUE(on_table_top(t, off, 0.04 - 1e-9));
}

}  // namespace
}  // namespace arplan::learning
