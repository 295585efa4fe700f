// The per-cell point-in-polygon test that the scanline fill must equal, kept out of the
// library: the tests check the fill against it and the benchmark times the fill beside it.
// Same conventions as CoverageGrid: even-odd, an edge spans the rows [min y, max y), and a
// crossing at or left of a cell's centre counts.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "learning/probability_map.hpp"

namespace arplan::learning::testing {

inline bool covers_centre(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& c) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    if ((a.y() <= c.y()) == (b.y() <= c.y())) continue;
    const double x = a.x() + (c.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    if (x <= c.x()) inside = !inside;
  }
  return inside;
}

// Adds 1 to every cell of `map` whose centre `polygon` covers.
inline void add_polygon_per_cell(ProbabilityMap& map, const std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.size() < 3) return;
  for (int iy = 0; iy < map.ny(); ++iy) {
    const double y = map.centre(0, iy).y();
    for (int ix = 0; ix < map.nx(); ++ix)
      if (covers_centre(polygon, {map.centre(ix, iy).x(), y})) map.at(ix, iy) += 1;
  }
}

}  // namespace arplan::learning::testing
