// The ground-truth success map: the learning scenario run from every cell of a 2.5 cm grid of
// base positions around a cup, in parallel. Each cell's episode has its own seed derived from
// the cell, so the map is the same however the cells are shared among threads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/outcome.hpp"
#include "sim/robot_spec.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

struct SweepRequest {
  Vec2 cup;                    // the cup's true (and, by default, believed) position
  Vec2 estimate_offset{0, 0};  // belief minus truth
  Arm arm = Arm::Left;
  std::string cup_name;  // which cup of the world to move; the first when empty
  double cell = 0.025;
  double half_extent = 0.875;  // the grid covers the cup ± this in x and y (70 x 70 cells)
  uint64_t seed = 1;
  int threads = 0;  // 0: every core
};

struct SuccessMap {
  Vec2 cup;
  Arm arm = Arm::Left;
  Vec2 origin;  // centre of cell (0, 0), the south-west corner
  double cell = 0.025;
  int nx = 0, ny = 0;
  std::vector<Reason> outcome;  // row-major from the south; Reason::None means success
  double seconds = 0;           // wall-clock time the sweep took
  int threads = 1;

  Vec2 centre(int ix, int iy) const { return {origin.x + ix * cell, origin.y + iy * cell}; }
  Reason at(int ix, int iy) const { return outcome[static_cast<size_t>(iy) * nx + ix]; }
  int successes() const;
};

// Called now and then from the calling thread with the number of cells done.
using SweepProgress = std::function<void(int done, int total)>;

// Throws std::invalid_argument for an unusable world or request.
SuccessMap sweep_success_map(const WorldSpec& world, const SweepRequest& request,
                             const SweepProgress& progress = {});

// "x,y,success,reason" lines, one per cell.
std::string success_map_csv(const SuccessMap& map);

// The episode seed of one cell: a SplitMix64 mix, so neighbouring cells get unrelated noise.
uint64_t cell_seed(uint64_t seed, uint64_t cell);

}  // namespace arplan::sim
