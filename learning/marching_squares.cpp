// Each cell contributes segments between the crossing points on its edges, oriented so that
// the positive corners lie on the left; a crossing point is then the end of exactly one segment
// and the start of exactly one other, so following starts round each loop closes it.
#include "learning/marching_squares.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace arplan::learning {

ScalarGrid ScalarGrid::sample(const std::function<double(const Eigen::Vector2d&)>& field,
                              Eigen::Vector2d origin, double cell, int nx, int ny) {
  ScalarGrid g{origin, cell, nx, ny, {}};
  g.values.resize(static_cast<size_t>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix)
      g.values[static_cast<size_t>(iy) * nx + ix] = field(g.point(ix, iy));
  }
  return g;
}

double Contour::signed_area() const {
  double twice = 0;
  for (size_t i = 0, n = points.size(); i < n; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return twice / 2;
}

bool Contour::contains(const Eigen::Vector2d& p) const {
  bool inside = false;
  for (size_t i = 0, n = points.size(), j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double Contour::length() const {
  double total = 0;
  for (size_t i = 0, n = points.size(); i < n; ++i)
    total += (points[(i + 1) % n] - points[i]).norm();
  return total;
}

namespace {

// The grid padded by one negative sample on every side; cells run from -1 to n - 1.
struct Padded {
  const ScalarGrid& g;
  double at(int ix, int iy) const {
    if (ix < 0 || iy < 0 || ix >= g.nx || iy >= g.ny) return -1;
    return g.at(ix, iy);
  }
};

struct Segment {
  int64_t from, to;  // edge keys
  Eigen::Vector2d start;
};

}  // namespace

std::vector<Contour> zero_contours(const ScalarGrid& grid) {
  const Padded f{grid};
  const int64_t stride = grid.nx + 3;
  // Edge keys: the horizontal edge from corner (ix, iy) to (ix + 1, iy), or the vertical one up.
  auto key = [&](int ix, int iy, bool vertical) {
    return ((static_cast<int64_t>(iy) + 1) * stride + ix + 1) * 2 + (vertical ? 1 : 0);
  };
  auto crossing = [&](int ax, int ay, int bx, int by) -> Eigen::Vector2d {
    const double va = f.at(ax, ay), vb = f.at(bx, by);
    const double t = va / (va - vb);
    const Eigen::Vector2d a = grid.point(ax, ay), b = grid.point(bx, by);
    return a + t * (b - a);
  };
  std::vector<Segment> segments;
  for (int iy = -1; iy < grid.ny; ++iy) {
    for (int ix = -1; ix < grid.nx; ++ix) {
      // Corners counter-clockwise from the lower left; edge k runs from corner k to k + 1.
      const int cx[4] = {ix, ix + 1, ix + 1, ix};
      const int cy[4] = {iy, iy, iy + 1, iy + 1};
      bool in[4];
      double v[4];
      for (int k = 0; k < 4; ++k) {
        v[k] = f.at(cx[k], cy[k]);
        in[k] = v[k] > 0;
      }
      const int64_t edge_key[4] = {key(ix, iy, false), key(ix + 1, iy, true),
                                   key(ix, iy + 1, false), key(ix, iy, true)};
      auto cut = [&](int k) { return in[k] != in[(k + 1) % 4]; };
      auto add = [&](int a, int b) {
        // Going round the cell counter-clockwise, the segment starts on the edge that leaves the
        // positive side (its first corner positive); the positive side is then on its left.
        const int from = in[a] ? a : b;
        const int to = from == a ? b : a;
        segments.push_back({edge_key[from], edge_key[to],
                            crossing(cx[from], cy[from], cx[(from + 1) % 4], cy[(from + 1) % 4])});
      };
      std::vector<int> cuts;
      for (int k = 0; k < 4; ++k) {
        if (cut(k)) cuts.push_back(k);
      }
      if (cuts.size() == 2) {
        add(cuts[0], cuts[1]);
      } else if (cuts.size() == 4) {
        const bool centre_in = (v[0] + v[1] + v[2] + v[3]) / 4 > 0;
        // Cut off the corners on the side the centre is not: corner k sits between edges k-1, k.
        for (int k = 0; k < 4; ++k) {
          if (in[k] != centre_in) add((k + 3) % 4, k);
        }
      }
    }
  }
  std::unordered_map<int64_t, size_t> starting;
  for (size_t i = 0; i < segments.size(); ++i) starting.emplace(segments[i].from, i);
  std::vector<bool> used(segments.size(), false);
  std::vector<Contour> contours;
  for (size_t first = 0; first < segments.size(); ++first) {
    if (used[first]) continue;
    Contour c;
    for (size_t i = first; !used[i];) {
      used[i] = true;
      c.points.push_back(segments[i].start);
      const auto next = starting.find(segments[i].to);
      if (next == starting.end()) break;
      i = next->second;
    }
    contours.push_back(std::move(c));
  }
  return contours;
}

}  // namespace arplan::learning
