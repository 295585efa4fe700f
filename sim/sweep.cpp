// The cells run as episodes on all cores (parallel_episodes.hpp); each writes only its own cell.
#include "sim/sweep.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "sim/parallel_episodes.hpp"
#include "sim/scenario.hpp"

namespace arplan::sim {

int SuccessMap::successes() const {
  int n = 0;
  for (int s : succeeded) n += s;
  return n;
}

namespace {

constexpr size_t kReasons = static_cast<size_t>(Reason::NotVisible) + 1;

// The failure counted most often; the first in Reason's order on a tie; None when none was.
Reason most_frequent(const std::array<int, kReasons>& failures) {
  const auto it = std::max_element(failures.begin(), failures.end());
  return *it == 0 ? Reason::None : static_cast<Reason>(it - failures.begin());
}

}  // namespace

uint64_t cell_seed(uint64_t seed, uint64_t cell) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (cell + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

SuccessMap sweep_success_map(const WorldSpec& world, const SweepRequest& rq,
                             const SweepProgress& progress) {
  if (!(rq.cell > 0.001) || !(rq.half_extent > 0) || !std::isfinite(rq.half_extent) ||
      rq.half_extent / rq.cell > 2000) {
    throw std::invalid_argument("the sweep grid needs a cell of at least 1 mm and a finite extent");
  }
  if (rq.episodes < 1 || rq.episodes > 1000) {
    throw std::invalid_argument("the sweep needs 1 to 1000 episodes per cell");
  }
  if (!std::isfinite(rq.cup.x) || !std::isfinite(rq.cup.y)) {
    throw std::invalid_argument("the cup position must be finite");
  }
  SuccessMap map;
  map.cup = rq.cup;
  map.arm = rq.arm;
  map.cell = rq.cell;
  map.episodes = rq.episodes;
  map.nx = map.ny = static_cast<int>(std::lround(2 * rq.half_extent / rq.cell));
  map.origin = {rq.cup.x - rq.half_extent + rq.cell / 2, rq.cup.y - rq.half_extent + rq.cell / 2};
  const int total = map.nx * map.ny;
  map.outcome.assign(total, Reason::None);
  map.succeeded.assign(total, 0);

  map.threads = episode_threads(rq.threads, total);
  // Built here, not in the workers, so a bad world or cup name throws in the caller's thread.
  std::vector<std::unique_ptr<ScenarioRunner>> runners;
  for (int t = 0; t < map.threads; ++t) {
    runners.push_back(std::make_unique<ScenarioRunner>(world, rq.cup_name, rq.noise));
  }
  const auto start = std::chrono::steady_clock::now();
  auto cell = [&](ScenarioRunner& runner, int i) {
    ScenarioInput in;
    const Vec2 c = map.centre(i % map.nx, i / map.nx);
    in.goal = {c.x, c.y, 0};
    in.cup_true = rq.cup;
    in.cup_estimate = {rq.cup.x + rq.estimate_offset.x, rq.cup.y + rq.estimate_offset.y};
    in.arm = rq.arm;
    std::array<int, kReasons> failures{};
    for (int e = 0; e < rq.episodes; ++e) {
      in.seed = cell_seed(rq.seed, static_cast<uint64_t>(i) * rq.episodes + e);
      const Reason r = runner.run(in).reason;
      if (r == Reason::None) {
        ++map.succeeded[i];
      } else {
        ++failures[static_cast<size_t>(r)];
      }
    }
    map.outcome[i] = most_frequent(failures);
  };
  run_episodes(runners, total, cell, progress);
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

std::string success_map_csv(const SuccessMap& map) {
  std::string out = "x,y,rate,successes,episodes,reason\n";
  char line[128];
  for (int iy = 0; iy < map.ny; ++iy) {
    for (int ix = 0; ix < map.nx; ++ix) {
      const Vec2 c = map.centre(ix, iy);
      const Reason r = map.at(ix, iy);
      std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%d,%d,%s\n", c.x, c.y, map.rate(ix, iy),
                    map.succeeded[static_cast<size_t>(iy) * map.nx + ix], map.episodes,
                    r == Reason::None ? "" : reason_name(r));
      out += line;
    }
  }
  return out;
}

}  // namespace arplan::sim
