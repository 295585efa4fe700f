// The experience set of the paper's Algorithm 1: one row per simulated episode, saying from
// which base position a grasp of the cup at which training position succeeded. Written and read
// as CSV so that a model can be re-learned without simulating again.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/geometry.hpp"

namespace arplan::learning {

// A malformed experience file; the message names file:line.
struct ExperienceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Learning cannot go on: an unusable world, request or experience set; the message says why.
struct LearnError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Episode {
  int position = 0;                                    // index into the training cup positions
  Eigen::Vector2d cup_world{0, 0}, robot_world{0, 0};  // the robot's position is the goal
  Eigen::Vector2d cup_edge{0, 0}, robot_edge{0, 0};    // the same in the table-edge frame
  bool success = false;
};

struct ExperienceSet {
  std::string world;  // the world's name
  Arm arm = Arm::Left;
  uint64_t seed = 0;
  std::vector<Episode> episodes;  // grouped by position, in episode order

  int positions() const;  // one more than the largest position index; 0 when empty
};

// The CSV's column line. Before it, '#' lines hold `world NAME`, `arm left|right` and
// `seed N`; after it, one episode per line:
//   position,cup_x,cup_y,robot_x,robot_y,cup_edge_x,cup_edge_y,robot_edge_x,robot_edge_y,success
// positions in metres (world frame, then the table-edge frame), success 0 or 1.
inline constexpr const char* kExperienceColumns =
    "position,cup_x,cup_y,robot_x,robot_y,cup_edge_x,cup_edge_y,robot_edge_x,robot_edge_y,"
    "success";

std::string experience_csv(const ExperienceSet& set);
// `source` names the text in errors, which say "source:line: what was expected".
ExperienceSet parse_experience_csv(const std::string& text, const std::string& source);

ExperienceSet read_experience(const std::string& path);
// Written beside `path` and renamed, so the file is whole or untouched.
void write_experience(const ExperienceSet& set, const std::string& path);

}  // namespace arplan::learning
