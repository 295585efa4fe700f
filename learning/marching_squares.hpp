// The zero set of a sampled 2-D field as closed contours (marching squares). Outside the grid
// the field counts as negative, so every contour closes, even one that touches the border.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace arplan::learning {

// Values at the points origin + cell * (ix, iy), row-major from iy = 0.
struct ScalarGrid {
  Eigen::Vector2d origin{0, 0};
  double cell = 0.01;
  int nx = 0, ny = 0;
  std::vector<double> values;

  double at(int ix, int iy) const { return values[static_cast<size_t>(iy) * nx + ix]; }
  Eigen::Vector2d point(int ix, int iy) const { return origin + cell * Eigen::Vector2d(ix, iy); }
  // Samples `field` on nx x ny points starting at `origin`.
  static ScalarGrid sample(const std::function<double(const Eigen::Vector2d&)>& field,
                           Eigen::Vector2d origin, double cell, int nx, int ny);
};

struct Contour {
  std::vector<Eigen::Vector2d> points;  // closed: the last point joins the first
  // Counter-clockwise round a positive region (area > 0), clockwise round a negative hole.
  double signed_area() const;
  bool contains(const Eigen::Vector2d& p) const;  // even-odd rule
  double length() const;
};

// The contours where the field crosses zero, the positive side on their left. Saddle cells are
// resolved by the mean of their corners. The order is deterministic (by the first cell met).
std::vector<Contour> zero_contours(const ScalarGrid& grid);

}  // namespace arplan::learning
