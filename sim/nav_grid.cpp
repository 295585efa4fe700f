// Grid construction and the wavefront. The cost near obstacles keeps paths off the walls the
// way Player's planner does, without forbidding the close approach a grasp needs.
#include "sim/nav_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "sim/sim_world.hpp"

namespace arplan::sim {

namespace {

constexpr ClassMask kStatic =
    mask_of(ObjectClass::Wall) | mask_of(ObjectClass::Table) | mask_of(ObjectClass::Obstacle);
constexpr double kComfortDistance = 0.25;  // m beyond the footprint where the cost is raised
constexpr double kNearPenalty = 4.0;
constexpr float kStepLength[8] = {1, 1, 1, 1, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};

}  // namespace

NavGrid NavGrid::build(const SimWorld& world) {
  const RobotSpec& r = world.robot_spec();
  return build(world.scene(), world.spec().room, r.base_radius, r.base_height);
}

NavGrid NavGrid::build(const CollisionScene& scene, const Room& room, double radius,
                       double base_height, double resolution) {
  NavGrid g;
  g.res_ = resolution;
  g.nx_ = std::max(1, static_cast<int>(std::ceil((room.max.x - room.min.x) / resolution)));
  g.ny_ = std::max(1, static_cast<int>(std::ceil((room.max.y - room.min.y) / resolution)));
  g.origin_ = {room.min.x + resolution / 2, room.min.y + resolution / 2};
  const int n = g.nx_ * g.ny_;
  g.lethal_.assign(n, 0);
  const double r = radius + resolution * std::sqrt(0.5);
  for (int iy = 0; iy < g.ny_; ++iy) {
    for (int ix = 0; ix < g.nx_; ++ix) {
      const Vec2 c = g.centre(g.index(ix, iy));
      g.lethal_[g.index(ix, iy)] =
          scene.first_hit(Cylinder{{c.x, c.y, 0}, r, base_height}, kStatic).has_value();
    }
  }
  // Distance to the nearest lethal cell, by a two-pass chamfer transform (3-4 weights).
  std::vector<float> d(n, std::numeric_limits<float>::infinity());
  for (int i = 0; i < n; ++i) {
    if (g.lethal_[i]) d[i] = 0;
  }
  const float a = 1.0f, b = std::sqrt(2.0f);
  auto relax = [&](int ix, int iy, int jx, int jy, float w) {
    if (jx < 0 || jy < 0 || jx >= g.nx_ || jy >= g.ny_) return;
    d[g.index(ix, iy)] = std::min(d[g.index(ix, iy)], d[g.index(jx, jy)] + w);
  };
  for (int iy = 0; iy < g.ny_; ++iy) {
    for (int ix = 0; ix < g.nx_; ++ix) {
      relax(ix, iy, ix - 1, iy, a);
      relax(ix, iy, ix, iy - 1, a);
      relax(ix, iy, ix - 1, iy - 1, b);
      relax(ix, iy, ix + 1, iy - 1, b);
    }
  }
  for (int iy = g.ny_ - 1; iy >= 0; --iy) {
    for (int ix = g.nx_ - 1; ix >= 0; --ix) {
      relax(ix, iy, ix + 1, iy, a);
      relax(ix, iy, ix, iy + 1, a);
      relax(ix, iy, ix + 1, iy + 1, b);
      relax(ix, iy, ix - 1, iy + 1, b);
    }
  }
  g.step_cost_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double metres = d[i] * resolution;
    const double near = std::max(0.0, (kComfortDistance - metres) / kComfortDistance);
    g.step_cost_[i] = static_cast<float>(1.0 + kNearPenalty * near);
  }
  return g;
}

bool NavGrid::contains(Vec2 p) const {
  const double x = (p.x - origin_.x) / res_ + 0.5, y = (p.y - origin_.y) / res_ + 0.5;
  return x >= 0 && y >= 0 && x < nx_ && y < ny_;
}

int NavGrid::cell_of(Vec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !contains(p)) return -1;
  const int ix = static_cast<int>((p.x - origin_.x) / res_ + 0.5);
  const int iy = static_cast<int>((p.y - origin_.y) / res_ + 0.5);
  return index(std::clamp(ix, 0, nx_ - 1), std::clamp(iy, 0, ny_ - 1));
}

Vec2 NavGrid::centre(int i) const {
  return {origin_.x + (i % nx_) * res_, origin_.y + (i / nx_) * res_};
}

bool NavGrid::clear_line(Vec2 a, Vec2 b, int start_cell, int goal_cell) const {
  const double len = distance(a, b);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * res_))));
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const int c = cell_of({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    if (c < 0) return false;
    if (lethal_[c] && c != start_cell && c != goal_cell) return false;
  }
  return true;
}

// The wave: cost-to-`source` for every cell reachable from it. Step costs are symmetric, so the
// same wave serves every goal planned from one start; it is kept until the start moves.
const std::vector<float>& NavGrid::wave_from(int source) const {
  if (wave_source_ == source) return wave_;
  const int n = nx_ * ny_;
  wave_.assign(n, std::numeric_limits<float>::infinity());
  wave_source_ = source;
  auto passable = [&](int i) { return !lethal_[i] || i == source; };
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  wave_[source] = 0;
  open.push({0.0f, source});
  static constexpr int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > wave_[i]) continue;
    const int ix = i % nx_, iy = i / nx_;
    for (int k = 0; k < 8; ++k) {
      const int jx = ix + dx[k], jy = iy + dy[k];
      if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
      const int j = index(jx, jy);
      if (!passable(j)) continue;
      // A diagonal step may not cut the corner of a lethal cell.
      if (k >= 4 && (!passable(index(jx, iy)) || !passable(index(ix, jy)))) continue;
      const float nc = c + kStepLength[k] * 0.5f * (step_cost_[i] + step_cost_[j]);
      if (nc < wave_[j]) {
        wave_[j] = nc;
        open.push({nc, j});
      }
    }
  }
  return wave_;
}

NavPlan NavGrid::plan(Vec2 start, Vec2 goal, bool start_free, bool goal_free) const {
  NavPlan out;
  const int s = cell_of(start), g = cell_of(goal);
  if (s < 0 || g < 0) {
    out.reason = Reason::OutOfBounds;
    return out;
  }
  if ((lethal_[s] && !start_free) || (lethal_[g] && !goal_free)) {
    out.reason = Reason::Blocked;
    return out;
  }
  const std::vector<float>& cost = wave_from(s);
  static constexpr int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  // A goal the conservative grid marks lethal, but whose exact pose is clear, is entered from
  // its best neighbour; the wave did not spread into it.
  float goal_cost = cost[g];
  if (!std::isfinite(goal_cost)) {
    const int gx = g % nx_, gy = g / nx_;
    for (int k = 0; k < 8; ++k) {
      const int jx = gx + dx[k], jy = gy + dy[k];
      if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
      const int j = index(jx, jy);
      if (k >= 4 && (lethal_[index(jx, gy)] || lethal_[index(gx, jy)])) continue;
      goal_cost =
          std::min(goal_cost, cost[j] + kStepLength[k] * 0.5f * (step_cost_[g] + step_cost_[j]));
    }
  }
  if (!std::isfinite(goal_cost)) {
    out.reason = Reason::NoPath;
    return out;
  }

  // Descend the wave from the goal to the start, then keep only the corners a straight leg
  // cannot skip.
  std::vector<int> cells{g};
  float at_cost = goal_cost;
  for (int i = g; i != s;) {
    const int ix = i % nx_, iy = i / nx_;
    int best = i;
    float best_cost = at_cost;
    for (int k = 0; k < 8; ++k) {
      const int jx = ix + dx[k], jy = iy + dy[k];
      if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
      const int j = index(jx, jy);
      if (cost[j] < best_cost) {
        best = j;
        best_cost = cost[j];
      }
    }
    if (best == i) break;
    i = best;
    at_cost = best_cost;
    cells.push_back(i);
  }
  std::reverse(cells.begin(), cells.end());
  std::vector<Vec2> points;
  points.push_back(start);
  for (size_t k = 1; k + 1 < cells.size(); ++k) points.push_back(centre(cells[k]));
  points.push_back(goal);
  out.waypoints.push_back(start);
  size_t at = 0;
  while (at + 1 < points.size()) {
    size_t next = at + 1;
    while (next + 1 < points.size() && clear_line(points[at], points[next + 1], s, g)) ++next;
    out.waypoints.push_back(points[next]);
    out.length += distance(points[at], points[next]);
    at = next;
  }
  return out;
}

}  // namespace arplan::sim
