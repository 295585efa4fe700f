// The navigate process module: plan on the wavefront grid, then follow the path by turning in
// place and driving forward, as the B21r's differential drive does. It charges the time model
// and emits location changes, collisions and failures.
#pragma once

#include <string>
#include <vector>

#include "sim/nav_grid.hpp"
#include "sim/sim_world.hpp"

namespace arplan::sim {

struct NavigationResult {
  Reason reason = Reason::None;
  std::string blocked_by;  // the object at the goal or on the way, when there is one
  Pose2 reached;           // where the robot ended up
  std::vector<Vec2> path;  // the planned legs, start and goal included
  double duration = 0;     // simulated seconds charged
  bool ok() const { return reason == Reason::None; }
};

NavigationResult navigate(SimWorld& world, const Pose2& goal);

// Only the plan, with no motion and no clock: for rendering and for the benchmark.
NavPlan plan_path(SimWorld& world, const Pose2& goal);

}  // namespace arplan::sim
