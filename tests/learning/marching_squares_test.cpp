#include "learning/marching_squares.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using arplan::learning::Contour;
using arplan::learning::ScalarGrid;
using arplan::learning::zero_contours;
using Eigen::Vector2d;

namespace {

ScalarGrid grid_of(double (*field)(const Vector2d&)) {
  return ScalarGrid::sample([&](const Vector2d& p) { return field(p); }, {-1, -1}, 0.01, 201, 201);
}

double circle(const Vector2d& p) { return 0.5 - (p - Vector2d(0.1, -0.2)).norm(); }

double two_blobs(const Vector2d& p) {
  return std::max(0.2 - (p - Vector2d(-0.5, 0)).norm(), 0.3 - (p - Vector2d(0.4, 0.2)).norm());
}

}  // namespace

TEST(MarchingSquares, CircleIsOneCounterClockwiseContourOnTheCircle) {
  const std::vector<Contour> cs = zero_contours(grid_of(circle));
  ASSERT_EQ(cs.size(), 1u);
  const Contour& c = cs[0];
  for (const Vector2d& p : c.points) EXPECT_NEAR((p - Vector2d(0.1, -0.2)).norm(), 0.5, 1e-3);
  EXPECT_NEAR(c.signed_area(), std::numbers::pi * 0.25, 2e-3);
  EXPECT_NEAR(c.length(), 2 * std::numbers::pi * 0.5, 5e-3);
  EXPECT_TRUE(c.contains({0.1, -0.2}));
  EXPECT_FALSE(c.contains({0.7, 0.4}));
}

TEST(MarchingSquares, TwoBlobsAreTwoContoursOfTheirAreas) {
  std::vector<Contour> cs = zero_contours(grid_of(two_blobs));
  ASSERT_EQ(cs.size(), 2u);
  std::sort(cs.begin(), cs.end(),
            [](const Contour& a, const Contour& b) { return a.signed_area() < b.signed_area(); });
  EXPECT_NEAR(cs[0].signed_area(), std::numbers::pi * 0.04, 2e-3);
  EXPECT_NEAR(cs[1].signed_area(), std::numbers::pi * 0.09, 2e-3);
  EXPECT_TRUE(cs[0].contains({-0.5, 0}));
  EXPECT_TRUE(cs[1].contains({0.4, 0.2}));
}

TEST(MarchingSquares, RegionTouchingTheBorderStillCloses) {
  // Positive on the whole right half: the contour runs along the grid's edge.
  const ScalarGrid g =
      ScalarGrid::sample([](const Vector2d& p) { return p.x(); }, {-1, -1}, 0.1, 21, 21);
  const std::vector<Contour> cs = zero_contours(g);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_GT(cs[0].signed_area(), 1.9);
  EXPECT_LT(cs[0].signed_area(), 2.2);
}

TEST(MarchingSquares, HoleIsClockwise) {
  const ScalarGrid g = ScalarGrid::sample(
      [](const Vector2d& p) {
        const double r = p.norm();
        return std::min(0.8 - r, r - 0.3);
      },
      {-1, -1}, 0.01, 201, 201);
  std::vector<Contour> cs = zero_contours(g);
  ASSERT_EQ(cs.size(), 2u);
  std::sort(cs.begin(), cs.end(),
            [](const Contour& a, const Contour& b) { return a.signed_area() < b.signed_area(); });
  EXPECT_NEAR(cs[0].signed_area(), -std::numbers::pi * 0.09, 2e-3);
  EXPECT_NEAR(cs[1].signed_area(), std::numbers::pi * 0.64, 4e-3);
}

TEST(MarchingSquares, EmptyFieldHasNoContour) {
  const ScalarGrid g =
      ScalarGrid::sample([](const Vector2d&) { return -1.0; }, {0, 0}, 0.1, 10, 10);
  EXPECT_TRUE(zero_contours(g).empty());
}
