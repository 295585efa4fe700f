// One simulated world: the true state of the room, its objects and the robot, a simulated clock,
// a seeded random source and the log of world events. The process modules (navigation.hpp,
// perception.hpp, manipulation.hpp) act on it. Worlds share nothing, so each thread owns one.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sim/collision_scene.hpp"
#include "sim/navigation_noise.hpp"
#include "sim/perception_model.hpp"
#include "sim/robot_kinematics.hpp"
#include "sim/sim_events.hpp"
#include "sim/time_model.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

class NavGrid;

// The true state of one cup: where it stands, or which arm carries it.
struct CupState {
  std::string name;
  std::string on;  // the support it stands on; "" while carried
  Vec3 position;   // the centre of its base
  double radius, height;
  std::optional<Arm> held_by;
  int scene_id;
};

struct ArmState {
  JointVector q;
  std::string holding;  // a cup's name, or ""
};

// What the robot believes about its base pose, as its localisation reports it: a pose and the
// covariance of its (x, y) as (xx xy yy), with the variance of its heading.
struct PoseBelief {
  Pose2 pose;
  std::array<double, 3> covariance{0, 0, 0};
  double theta_variance = 0;
};

// What the process modules change: the base's pose, the arms and the cups, and the robot's
// belief about its base pose.
struct WorldState {
  Pose2 robot;
  std::array<ArmState, 2> arms;
  std::vector<CupState> cups;
  PoseBelief belief;
};

// The state the world was in when its clock was at `time` (see SimWorld::note_keyframes).
struct Keyframe {
  double time;
  WorldState state;
};

// Collision classes the base must stay clear of.
constexpr ClassMask kBaseObstacles = mask_of(ObjectClass::Wall) | mask_of(ObjectClass::Table) |
                                     mask_of(ObjectClass::Obstacle) | mask_of(ObjectClass::Cup);

class SimWorld {
 public:
  // Throws std::invalid_argument naming the first fault when `spec` does not validate.
  SimWorld(WorldSpec spec, uint64_t seed, RobotSpec robot = {}, TimeModel time = {},
           PerceptionModel perception = {}, NavigationNoise navigation = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // Back to the described state: clock at zero, no events, cups where the spec puts them, arms
  // at home, robot at its start pose, and the random source reseeded.
  void reset(uint64_t seed);

  const WorldSpec& spec() const { return spec_; }
  const RobotSpec& robot_spec() const { return kinematics_.spec(); }
  const TimeModel& time_model() const { return time_; }
  const PerceptionModel& perception_model() const { return perception_; }
  const NavigationNoise& navigation_noise() const { return navigation_; }

  double now() const { return clock_; }
  // The process modules advance the clock over a motion first and then set the state it ends
  // in, so noting the state at each advance traces the motion (interruption.hpp).
  void advance(double seconds) {
    if (keyframes_) keyframes_->push_back({clock_, state()});
    clock_ += seconds;
  }
  // While `into` is set, every advance appends the state the world is in to it.
  void note_keyframes(std::vector<Keyframe>* into) { keyframes_ = into; }
  const std::vector<SimEvent>& events() const { return events_; }
  void emit(SimEvent e);
  // Empties the event log, handing over what it held.
  std::vector<SimEvent> take_events() { return std::exchange(events_, {}); }

  WorldState state() const { return {robot_, arms_, cups_, belief_}; }
  // Puts the world in `s` at `time`, with the collision scene to match. The robot, the arms
  // and the cups are taken as given, unchecked: `s` is a state the world was in.
  void restore(const WorldState& s, double time);

  // The truth: where the base really is. The simulator judges collisions and grasps by it.
  Pose2 robot_pose() const { return robot_; }
  // The belief: where the robot thinks its base is. Plans and arm planning see this.
  const PoseBelief& robot_belief() const { return belief_; }
  void set_belief(const PoseBelief& b) { belief_ = b; }
  // Puts the base at `pose` without driving there, known exactly: the belief becomes `pose`
  // with no covariance. Refuses, leaving the robot where it was, when the base would collide
  // or leave the floor.
  Reason place_robot(const Pose2& pose);
  // The first thing the base touches at `pose`, or nothing.
  std::optional<int> base_collision(const Pose2& pose) const;
  bool on_floor(Vec2 p) const;

  ArmState& arm(Arm a) { return arms_[static_cast<int>(a)]; }
  const ArmState& arm(Arm a) const { return arms_[static_cast<int>(a)]; }

  CupState* cup(const std::string& name);
  const std::vector<CupState>& cups() const { return cups_; }
  // Moves a cup's true position on its support (a scenario's "cup true pose").
  Reason place_cup(const std::string& name, Vec2 p);
  // Keeps a carried cup's collision shape and position with the gripper.
  void carry(CupState& c, const Eigen::Vector3d& grasp_point);

  CollisionScene& scene() { return scene_; }
  const CollisionScene& scene() const { return scene_; }
  RobotKinematics& kinematics() { return kinematics_; }
  const RobotKinematics& kinematics() const { return kinematics_; }
  std::mt19937_64& rng() { return rng_; }
  // Navigation's arrival and localisation errors come from a stream of their own, seeded from
  // the same seed, so they leave the noise perception and grasping draw per seed as it was.
  std::mt19937_64& navigation_rng() { return navigation_rng_; }
  // The inflated occupancy grid of the static world, built on first use.
  const NavGrid& nav_grid();
  int base_scene_id() const { return base_id_; }

 private:
  WorldSpec spec_;
  TimeModel time_;
  PerceptionModel perception_;
  NavigationNoise navigation_;
  RobotKinematics kinematics_;
  CollisionScene scene_;
  std::unique_ptr<NavGrid> grid_;
  std::vector<CupState> cups_;
  std::array<ArmState, 2> arms_;
  Pose2 robot_;
  PoseBelief belief_;
  int base_id_ = -1;
  double clock_ = 0;
  std::vector<Keyframe>* keyframes_ = nullptr;
  std::vector<SimEvent> events_;
  std::mt19937_64 rng_;
  std::mt19937_64 navigation_rng_;
};

}  // namespace arplan::sim
