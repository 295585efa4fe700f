// The paper's Fig. 10: PLA4MAN against FIXED under growing uncertainty about the cup's pose.
// Each episode draws an observed cup position around the true one; PLA4MAN drives to the best
// pose of the ARPLACE computed from that observation and its covariance, FIXED to the observed
// position plus its one best offset. From where it stopped, each takes the closer look that
// entity-picked-up takes (the perception model's noise at that range) and grasps the true cup
// in the simulator. Both use the same seed, so the methods differ only in where they stand:
// whether the true cup is in reach from there.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "learning/arplace.hpp"
#include "sim/perception_model.hpp"
#include "sim/world_spec.hpp"

namespace arplan::learning {

struct Pla4manRequest {
  std::vector<Eigen::Vector2d> cups;  // true positions (world); episodes cycle through them
  std::vector<double> sigmas;         // cup-pose standard deviations, m; zero included
  int episodes = 200;                 // per method and level
  Arm arm = Arm::Left;
  Eigen::Vector2d fixed_offset{0, 0};  // FIXED's base offset from the cup, table-edge frame
  RobotPoseDistribution robot;         // the robot's pose belief error, for the ARPLACE
  sim::PerceptionModel perception;     // the closer look's noise
  int samples = 100;
  uint64_t seed = 1;
  int threads = 0;  // 0: every core
};

struct Pla4manLevel {
  double sigma = 0;
  int episodes = 0;  // per method
  int pla4man_successes = 0, fixed_successes = 0;
  double chi_square = 0, p_value = 1;
  double pla4man_rate() const { return episodes ? double(pla4man_successes) / episodes : 0; }
  double fixed_rate() const { return episodes ? double(fixed_successes) / episodes : 0; }
};

using Pla4manProgress = std::function<void(int done, int total)>;

// Throws std::invalid_argument for an unusable request (no cups, a cup off every table, a
// negative sigma, no episodes) and ArplaceError from the model.
std::vector<Pla4manLevel> pla4man_vs_fixed(const sim::WorldSpec& world, const Gsm& gsm,
                                           const Pla4manRequest& request,
                                           const Pla4manProgress& progress = {});

}  // namespace arplan::learning
