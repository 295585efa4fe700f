// The learning scenario of the paper's Algorithm 1, line 6 and Fig. 1: the robot starts away
// from the table, navigates to a goal base pose with the wavefront planner, arrives near it
// (navigation_noise.hpp), believes the cup is at an estimated pose, and reaches for it with one
// arm from where it really stopped, planning from where it believes it stopped. The outcome
// says whether the grasp succeeded, why not, where the robot got to, and how long it took.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sim/outcome.hpp"
#include "sim/robot_spec.hpp"
#include "sim/sim_world.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

struct ScenarioInput {
  Pose2 goal;              // where the base is to stand; theta is ignored while `face_table` holds
  bool face_table = true;  // turn the base squarely to the nearest table edge, as in the paper
  // Where the robot starts driving from; the world's robot start when empty (the kitchen's is
  // in its south-west corner, away from the table, as in Fig. 1).
  std::optional<Pose2> start;
  Vec2 cup_true;
  Vec2 cup_estimate;
  Arm arm = Arm::Left;
  uint64_t seed = 0;
};

struct ScenarioOutcome {
  bool success = false;
  Reason reason = Reason::None;
  std::string collided_with;
  double duration = 0;  // simulated seconds: navigation, reach, grasp and lift
  Pose2 goal;           // the goal navigation was given (facing the table when asked)
  Pose2 reached;        // where the base really stopped (the truth)
  PoseBelief belief;    // where the robot believed it stopped, with its covariance
};

// Runs many episodes on one world without rebuilding it: the Simbody model and the collision
// scene are made once, and each episode resets the world's state. Not shareable between
// threads; make one per thread.
class ScenarioRunner {
 public:
  // `cup` names the cup the scenario moves and grasps; the world's first cup when empty. As in
  // the paper's data collection it is the only cup on the table: the others are taken away.
  // Throws std::invalid_argument when the world has no such cup or does not validate.
  // `noise` sizes navigation's arrival and localisation errors (NavigationNoise::none() for
  // none).
  explicit ScenarioRunner(const WorldSpec& world, const std::string& cup = "",
                          const NavigationNoise& noise = {});
  ~ScenarioRunner();
  ScenarioRunner(const ScenarioRunner&) = delete;
  ScenarioRunner& operator=(const ScenarioRunner&) = delete;

  ScenarioOutcome run(const ScenarioInput& in);
  SimWorld& world() { return *world_; }

 private:
  std::unique_ptr<SimWorld> world_;
  std::string cup_;
};

// One episode on a fresh world: convenient, but builds the world each time.
ScenarioOutcome execute_scenario(const WorldSpec& world, const ScenarioInput& in,
                                 const std::string& cup = "");

}  // namespace arplan::sim
