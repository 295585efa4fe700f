// The ground-truth success map: the learning scenario, navigation included, run several times
// from every cell of a 2.5 cm grid of base goals around a cup, in parallel; each cell gets the
// rate of its episodes that succeeded. Each episode has its own seed derived from the cell and
// the episode, so the map is the same however the cells are shared among threads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/navigation_noise.hpp"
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
  int episodes = 5;            // seeded episodes per cell, each navigating from the start
  NavigationNoise noise;       // navigation's and localisation's errors (navigation_noise.hpp)
  uint64_t seed = 1;
  int threads = 0;  // 0: every core
};

struct SuccessMap {
  Vec2 cup;
  Arm arm = Arm::Left;
  Vec2 origin;  // centre of cell (0, 0), the south-west corner
  double cell = 0.025;
  int nx = 0, ny = 0;
  int episodes = 1;  // per cell
  // Row-major from the south: how many of a cell's episodes succeeded, and the failure that
  // ended most of the others (Reason::None when none failed).
  std::vector<int> succeeded;
  std::vector<Reason> outcome;
  double seconds = 0;  // wall-clock time the sweep took
  int threads = 1;

  Vec2 centre(int ix, int iy) const { return {origin.x + ix * cell, origin.y + iy * cell}; }
  Reason at(int ix, int iy) const { return outcome[static_cast<size_t>(iy) * nx + ix]; }
  // The share of the cell's episodes that succeeded, 0 to 1.
  double rate(int ix, int iy) const {
    return static_cast<double>(succeeded[static_cast<size_t>(iy) * nx + ix]) / episodes;
  }
  int successes() const;  // episodes that succeeded, over all cells
};

// Called now and then from the calling thread with the number of cells done.
using SweepProgress = std::function<void(int done, int total)>;

// Throws std::invalid_argument for an unusable world or request.
SuccessMap sweep_success_map(const WorldSpec& world, const SweepRequest& request,
                             const SweepProgress& progress = {});

// "x,y,rate,successes,episodes,reason" lines, one per cell; reason is the cell's most
// frequent failure, empty when every episode succeeded.
std::string success_map_csv(const SuccessMap& map);

// The episode seed of one cell: a SplitMix64 mix, so neighbouring cells get unrelated noise.
uint64_t cell_seed(uint64_t seed, uint64_t cell);

}  // namespace arplan::sim
