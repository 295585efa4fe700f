// Collecting the experience set in the simulator (the paper's Algorithm 1, lines 1-7): for each
// training cup position, the navigate-reach-grasp scenario from base goals drawn at random in a
// region in front of the table edge, the robot facing the edge.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learning/experience.hpp"
#include "learning/geometry.hpp"
#include "sim/world_spec.hpp"

namespace arplan::learning {

// What the experience is about: the world's training positions, their table, and the frame of
// the table edge they are nearest to (one frame for all of them).
struct TrainingSetup {
  std::string world;
  std::string position_set;
  TableGeometry table;
  TableEdgeFrame frame;
  std::vector<Eigen::Vector2d> cups;  // world frame
};

// The world's cup-position set `name` (its first when empty). LearnError when the world has no
// such set, its support is not a table, or its positions lie nearest to different table edges.
TrainingSetup training_setup(const sim::WorldSpec& world, const std::string& name = "");

// Where the base goals are drawn, in the edge frame relative to the cup: x within
// +- half_width of the cup's, y (negative: in front of the edge) from -far to -near.
struct GoalRegion {
  double half_width = 0.5;
  double near = 0.15, far = 0.8;
};

struct EpisodeRequest {
  Arm arm = Arm::Left;
  int episodes_per_position = 350;
  uint64_t seed = 1;
  int threads = 0;  // 0: every core
  GoalRegion region;
};

// Called now and then from the calling thread with the number of episodes done.
using EpisodeProgress = std::function<void(int done, int total)>;

// Every episode's goal and seed follow from `seed` and the episode's index alone, so the set is
// the same however many threads run it. Throws LearnError for an unusable request or world.
ExperienceSet collect_experience(const sim::WorldSpec& world, const TrainingSetup& setup,
                                 const EpisodeRequest& request,
                                 const EpisodeProgress& progress = {});

}  // namespace arplan::learning
