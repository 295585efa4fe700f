// The navigate process module: plan on the wavefront grid, then follow the path by turning in
// place and driving forward, as the B21r's differential drive does. It charges the time model
// and emits location changes (with the true pose), collisions and failures. It arrives near
// its goal, not on it, and leaves the robot a belief about its pose that differs from the truth
// (navigation_noise.hpp gives the sizes of both errors).
#pragma once

#include <string>
#include <vector>

#include "sim/nav_grid.hpp"
#include "sim/sim_world.hpp"

namespace arplan::sim {

struct NavigationResult {
  Reason reason = Reason::None;
  std::string blocked_by;  // the object at the goal or on the way, when there is one
  Pose2 reached;           // where the robot really ended up (the truth)
  PoseBelief belief;       // where it thinks it ended up, with the covariance it reports
  std::vector<Vec2> path;  // the planned legs, start and goal included
  double duration = 0;     // simulated seconds charged
  double driven = 0;       // metres driven and radians turned: what the arrival error grows with
  double turned = 0;
  bool ok() const { return reason == Reason::None; }
};

NavigationResult navigate(SimWorld& world, const Pose2& goal);

// The standard deviations, per axis in x and y and in heading, of where a navigation that drove
// `driven` metres and turned `turned` radians really stops around its goal.
struct ArrivalSpread {
  double xy = 0, theta = 0;
};
ArrivalSpread arrival_spread(const NavigationNoise& noise, double driven, double turned);

// Only the plan, with no motion and no clock: for rendering and for the benchmark.
NavPlan plan_path(SimWorld& world, const Pose2& goal);

}  // namespace arplan::sim
