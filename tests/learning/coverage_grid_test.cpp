// The scanline fill against the per-cell point-in-polygon reference, on random polygons.
#include "learning/coverage_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polygon_reference.hpp"

namespace arplan::learning {
namespace {

std::vector<Eigen::Vector2d> random_polygon(std::mt19937_64& rng, bool star_shaped) {
  std::uniform_real_distribution<double> u(-1.2, 1.2), radius(0.05, 1.0);
  std::uniform_int_distribution<int> count(3, 24);
  const int n = count(rng);
  std::vector<Eigen::Vector2d> p;
  const Eigen::Vector2d centre(u(rng), u(rng));
  for (int i = 0; i < n; ++i) {
    if (star_shaped) {
      const double a = 2 * M_PI * i / n;
      p.push_back(centre + radius(rng) * Eigen::Vector2d(std::cos(a), std::sin(a)));
    } else {
      p.push_back({u(rng), u(rng)});  // self-intersecting in general: even-odd matters
    }
  }
  return p;
}

TEST(CoverageGrid, EqualsPerCellPointInPolygonOnRandomPolygons) {
  std::mt19937_64 rng(42);
  const ProbabilityMap shape({-1.0, -1.0}, 0.025, 81, 81);
  for (int trial = 0; trial < 200; ++trial) {
    const auto polygon = random_polygon(rng, trial % 2 == 0);
    CoverageGrid fill(shape);
    fill.add(polygon);
    ProbabilityMap reference = shape;
    testing::add_polygon_per_cell(reference, polygon);
    const ProbabilityMap filled = fill.counts(1);
    ASSERT_EQ(filled.cells(), reference.cells()) << "polygon " << trial;
  }
}

TEST(CoverageGrid, VerticesOnCellCentresAgreeWithTheReference) {
  // Vertices exactly on centre rows and columns: the half-open conventions must match.
  const ProbabilityMap shape({0, 0}, 0.1, 20, 20);
  const std::vector<Eigen::Vector2d> diamond = {{1.0, 0.2}, {1.8, 1.0}, {1.0, 1.8}, {0.2, 1.0}};
  const std::vector<Eigen::Vector2d> square = {{0.3, 0.3}, {1.3, 0.3}, {1.3, 1.3}, {0.3, 1.3}};
  for (const auto& polygon : {diamond, square}) {
    CoverageGrid fill(shape);
    fill.add(polygon);
    ProbabilityMap reference = shape;
    testing::add_polygon_per_cell(reference, polygon);
    EXPECT_EQ(fill.counts(1).cells(), reference.cells());
  }
  CoverageGrid fill(shape);
  fill.add(square);
  double covered = 0;
  const ProbabilityMap counted = fill.counts(1);
  for (float c : counted.cells()) covered += c;
  EXPECT_EQ(covered, 100);  // centres 0.3 .. 1.2 in x and y: 10 x 10
}

TEST(CoverageGrid, CountsOverlappingPolygonsAndClipsToTheGrid) {
  const ProbabilityMap shape({0, 0}, 0.1, 10, 10);
  CoverageGrid fill(shape);
  const std::vector<Eigen::Vector2d> big = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  fill.add(big);
  fill.add(big);
  EXPECT_EQ(fill.polygons(), 2);
  const ProbabilityMap halved = fill.counts(0.5);
  for (float c : halved.cells()) EXPECT_FLOAT_EQ(c, 1.0f);
}

}  // namespace
}  // namespace arplan::learning
