// The scanline fill of ARPLACE boundaries: how many of a set of polygons cover each cell
// centre (even-odd rule). Each polygon costs its rows times its edges, never its cells: a row's
// spans are recorded as differences and summed once, when the counts are read.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "learning/probability_map.hpp"

namespace arplan::learning {

class CoverageGrid {
 public:
  // The grid of `shape` (its origin, resolution and size; its cells are not read).
  explicit CoverageGrid(const ProbabilityMap& shape);

  // Counts `polygon` (closed implicitly, in world coordinates) once at every cell centre it
  // covers. A centre covers when an odd number of the polygon's edges cross its row at or left
  // of it; an edge's row range is half-open, [min y, max y), so shared vertices count once.
  void add(const std::vector<Eigen::Vector2d>& polygon);

  int polygons() const { return polygons_; }
  // The map of `shape` with each cell set to its count times `scale`.
  ProbabilityMap counts(double scale) const;

 private:
  ProbabilityMap shape_;
  int nx_, ny_;
  std::vector<int32_t> deltas_;  // ny rows of nx + 1 differences
  std::vector<double> crossings_;
  int polygons_ = 0;
};

}  // namespace arplan::learning
