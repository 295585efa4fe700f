// An ARPLACE: the probability that a grasp succeeds from each base position, on a regular grid
// in the world frame. Grids at one resolution are aligned to multiples of it, so maps for
// different objects multiply cell by cell.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

namespace arplan::learning {

struct MapCell {
  Eigen::Vector2d position{0, 0};  // the cell's centre
  double probability = 0;
};

class ProbabilityMap {
 public:
  ProbabilityMap() = default;
  // nx x ny cells of `resolution` metres; cell (0, 0)'s centre is at `origin`. All zero.
  // Throws std::invalid_argument for a grid too large to hold (see kMaxCells).
  ProbabilityMap(Eigen::Vector2d origin, double resolution, int nx, int ny);

  static constexpr long kMaxCells = 16'000'000;  // 64 MB of floats: 100 x 100 m at 2.5 cm

  const Eigen::Vector2d& origin() const { return origin_; }
  double resolution() const { return resolution_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  bool empty() const { return cells_.empty(); }
  Eigen::Vector2d centre(int ix, int iy) const {
    return origin_ + resolution_ * Eigen::Vector2d(ix, iy);
  }
  float& at(int ix, int iy) { return cells_[static_cast<size_t>(iy) * nx_ + ix]; }
  float at(int ix, int iy) const { return cells_[static_cast<size_t>(iy) * nx_ + ix]; }
  std::vector<float>& cells() { return cells_; }
  const std::vector<float>& cells() const { return cells_; }

  // The heading the base should have at every cell: facing the table edge.
  double heading = 0;

  // The probability at a world point: its cell's, or 0 off the grid.
  double probability(const Eigen::Vector2d& p) const;
  double max() const;
  // The best cell. Of several at the maximum (a plateau), the one nearest their centroid, and
  // of those the first in row-major order, so the answer is deterministic.
  MapCell argmax() const;
  // A cell centre drawn in proportion to probability; throws std::domain_error on an all-zero map.
  Eigen::Vector2d sample(std::mt19937_64& rng) const;
  // A copy with every cell below `p` set to zero.
  ProbabilityMap thresholded(double p) const;

  // "x,y,probability" lines, one per cell, with a header line.
  std::string csv() const;
  void write_csv(const std::string& path) const;  // atomic; throws std::runtime_error

 private:
  Eigen::Vector2d origin_{0, 0};
  double resolution_ = 0.025;
  int nx_ = 0, ny_ = 0;
  std::vector<float> cells_;
};

}  // namespace arplan::learning
