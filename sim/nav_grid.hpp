// The navigation map and its wavefront planner, after Player's wavefront driver: an occupancy
// grid of the base footprint (tested cell by cell with FCL), a cost that rises near obstacles,
// a Dijkstra wave from the start (kept for the next goal from the same start), and a descent
// from the goal simplified to straight legs.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/collision_scene.hpp"
#include "sim/geometry.hpp"
#include "sim/outcome.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

class SimWorld;

struct NavPlan {
  Reason reason = Reason::None;  // None, Blocked (start or goal), OutOfBounds, NoPath
  std::vector<Vec2> waypoints;   // from the start to the goal, both included
  double length = 0;
};

class NavGrid {
 public:
  // A grid over `room` whose lethal cells are those where a disc of `radius` (plus half a cell
  // diagonal, so a point anywhere in a free cell is free) touches a wall, table or obstacle.
  static NavGrid build(const CollisionScene& scene, const Room& room, double radius,
                       double base_height, double resolution = 0.05);
  static NavGrid build(const SimWorld& world);

  // A path for the base centre. `start_free`/`goal_free` say the exact poses were checked and
  // are clear, so their cells may be used even when the conservative grid marks them lethal.
  NavPlan plan(Vec2 start, Vec2 goal, bool start_free, bool goal_free) const;

  int width() const { return nx_; }
  int height() const { return ny_; }
  double resolution() const { return res_; }
  Vec2 origin() const { return origin_; }  // centre of cell (0, 0)
  bool lethal(int ix, int iy) const { return lethal_[index(ix, iy)]; }
  bool contains(Vec2 p) const;

 private:
  int index(int ix, int iy) const { return iy * nx_ + ix; }
  int cell_of(Vec2 p) const;  // -1 when outside
  Vec2 centre(int i) const;
  bool clear_line(Vec2 a, Vec2 b, int start_cell, int goal_cell) const;
  const std::vector<float>& wave_from(int source) const;

  int nx_ = 0, ny_ = 0;
  double res_ = 0.05;
  Vec2 origin_;
  std::vector<uint8_t> lethal_;
  std::vector<float> step_cost_;  // multiplier of a step's length; higher near obstacles
  // The last wave computed, from cell `wave_source_`: episodes from one start share it.
  mutable int wave_source_ = -1;
  mutable std::vector<float> wave_;
};

}  // namespace arplan::sim
