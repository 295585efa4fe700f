// Scanline fill: per row, the x where each edge crosses the row's centre line, sorted; cells
// between alternate crossings are covered. Spans go into a difference array, summed per row.
#include "learning/coverage_grid.hpp"

#include <algorithm>
#include <cmath>

namespace arplan::learning {

CoverageGrid::CoverageGrid(const ProbabilityMap& shape)
    : shape_(shape.origin(), shape.resolution(), shape.nx(), shape.ny()),
      nx_(shape.nx()),
      ny_(shape.ny()),
      deltas_(static_cast<size_t>(shape.ny()) * (shape.nx() + 1), 0) {}

void CoverageGrid::add(const std::vector<Eigen::Vector2d>& polygon) {
  ++polygons_;
  const size_t n = polygon.size();
  if (n < 3 || nx_ == 0 || ny_ == 0) return;
  const double ox = shape_.origin().x(), oy = shape_.origin().y(), res = shape_.resolution();
  double y_lo = polygon[0].y(), y_hi = y_lo;
  for (const Eigen::Vector2d& p : polygon) {
    y_lo = std::min(y_lo, p.y());
    y_hi = std::max(y_hi, p.y());
  }
  const int row_begin = std::max(0, static_cast<int>(std::floor((y_lo - oy) / res)));
  const int row_end = std::min(ny_ - 1, static_cast<int>(std::ceil((y_hi - oy) / res)));
  for (int iy = row_begin; iy <= row_end; ++iy) {
    // The same expression as ProbabilityMap::centre, so a cell's test is exact.
    const double y = shape_.centre(0, iy).y();
    crossings_.clear();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = polygon[i];
      const Eigen::Vector2d& b = polygon[(i + 1) % n];
      if ((a.y() <= y) == (b.y() <= y)) continue;
      crossings_.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(crossings_.begin(), crossings_.end());
    int32_t* row = &deltas_[static_cast<size_t>(iy) * (nx_ + 1)];
    // The first cell whose centre lies at or right of x, corrected for rounding so that it
    // agrees with comparing the centre itself.
    auto first_at_or_right = [&](double x) {
      double f = std::ceil((x - ox) / res);
      f = std::clamp(f, 0.0, static_cast<double>(nx_));
      auto i = static_cast<int>(f);
      while (i > 0 && shape_.centre(i - 1, iy).x() >= x) --i;
      while (i < nx_ && shape_.centre(i, iy).x() < x) ++i;
      return i;
    };
    for (size_t k = 0; k + 1 < crossings_.size(); k += 2) {
      // Covered centres: crossings_[k] <= cx < crossings_[k + 1].
      const int begin = first_at_or_right(crossings_[k]);
      const int end = first_at_or_right(crossings_[k + 1]);
      if (begin >= end) continue;
      ++row[begin];
      --row[end];
    }
  }
}

ProbabilityMap CoverageGrid::counts(double scale) const {
  ProbabilityMap out(shape_.origin(), shape_.resolution(), nx_, ny_);
  out.heading = shape_.heading;
  for (int iy = 0; iy < ny_; ++iy) {
    const int32_t* row = &deltas_[static_cast<size_t>(iy) * (nx_ + 1)];
    int32_t running = 0;
    for (int ix = 0; ix < nx_; ++ix) {
      running += row[ix];
      out.at(ix, iy) = static_cast<float>(running * scale);
    }
  }
  return out;
}

}  // namespace arplan::learning
