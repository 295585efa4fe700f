// The ARPLACE grid: lookup, the best cell, sampling in proportion to probability, thresholding
// and CSV export.
#include "learning/probability_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "learning/atomic_file.hpp"

namespace arplan::learning {

ProbabilityMap::ProbabilityMap(Eigen::Vector2d origin, double resolution, int nx, int ny)
    : origin_(origin), resolution_(resolution), nx_(nx), ny_(ny) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw std::invalid_argument(
        "probability map: the resolution must be a positive number of metres");
  if (!origin.allFinite()) throw std::invalid_argument("probability map: the origin is not finite");
  if (nx < 0 || ny < 0) throw std::invalid_argument("probability map: a negative number of cells");
  const long cells = static_cast<long>(nx) * ny;
  if (cells > kMaxCells)
    throw std::invalid_argument("probability map: " + std::to_string(nx) + " x " +
                                std::to_string(ny) + " cells exceed the limit of " +
                                std::to_string(kMaxCells) + " cells (" +
                                std::to_string(kMaxCells * sizeof(float) >> 20) + " MB)");
  cells_.assign(static_cast<size_t>(cells), 0.0f);
}

double ProbabilityMap::probability(const Eigen::Vector2d& p) const {
  const double fx = std::round((p.x() - origin_.x()) / resolution_);
  const double fy = std::round((p.y() - origin_.y()) / resolution_);
  if (!(fx >= 0 && fx < nx_ && fy >= 0 && fy < ny_)) return 0;
  return at(static_cast<int>(fx), static_cast<int>(fy));
}

double ProbabilityMap::max() const {
  return cells_.empty() ? 0.0 : *std::max_element(cells_.begin(), cells_.end());
}

MapCell ProbabilityMap::argmax() const {
  if (cells_.empty()) throw std::domain_error("probability map: argmax of an empty map");
  // A map often has a plateau of (near) certainty; its first cell in row order lies on its
  // rim, next to the decline the ARPLACE exists to keep away from. So of the cells at the
  // maximum, the one nearest their centroid wins, the first in row order among equals.
  constexpr float kTie = 1e-6f;
  const float best = *std::max_element(cells_.begin(), cells_.end());
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  int tied = 0;
  for (size_t i = 0; i < cells_.size(); ++i) {
    if (cells_[i] < best - kTie) continue;
    centroid += centre(static_cast<int>(i % nx_), static_cast<int>(i / nx_));
    ++tied;
  }
  centroid /= tied;
  size_t chosen = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < cells_.size(); ++i) {
    if (cells_[i] < best - kTie) continue;
    const double d =
        (centre(static_cast<int>(i % nx_), static_cast<int>(i / nx_)) - centroid).squaredNorm();
    if (d < nearest - 1e-12) {
      nearest = d;
      chosen = i;
    }
  }
  return {centre(static_cast<int>(chosen % nx_), static_cast<int>(chosen / nx_)), cells_[chosen]};
}

Eigen::Vector2d ProbabilityMap::sample(std::mt19937_64& rng) const {
  double total = 0;
  for (float c : cells_) total += c;
  if (!(total > 0)) throw std::domain_error("probability map: cannot sample an all-zero map");
  const double r = std::uniform_real_distribution<double>(0, total)(rng);
  double running = 0;
  size_t last = 0;
  for (size_t i = 0; i < cells_.size(); ++i) {
    if (cells_[i] <= 0) continue;
    last = i;
    running += cells_[i];
    if (running > r) break;
  }
  const auto i = static_cast<int>(last);
  return centre(i % nx_, i / nx_);
}

ProbabilityMap ProbabilityMap::thresholded(double p) const {
  ProbabilityMap out = *this;
  for (float& c : out.cells_)
    if (c < p) c = 0;
  return out;
}

std::string ProbabilityMap::csv() const {
  std::string out = "x,y,probability\n";
  out.reserve(out.size() + cells_.size() * 24);
  char line[96];
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d c = centre(ix, iy);
      const int n = std::snprintf(line, sizeof line, "%.4f,%.4f,%.6g\n", c.x(), c.y(), at(ix, iy));
      out.append(line, static_cast<size_t>(n));
    }
  return out;
}

void ProbabilityMap::write_csv(const std::string& path) const {
  write_file_atomically(path, csv());
}

}  // namespace arplan::learning
