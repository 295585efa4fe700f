// PLA4MAN, the paper's Algorithm 2: from a GSM, a belief about the object's position and the
// robot's pose uncertainty, the ARPLACE map. Monte Carlo over the object position, a scanline
// fill of each sampled boundary, the average, then convolution with the robot-pose
// distribution. Eigen only: no simulator is needed, as on a real robot.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/geometry.hpp"
#include "learning/gsm.hpp"
#include "learning/probability_map.hpp"

namespace arplan::learning {

struct ArplaceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An object's position belief in the world frame, as perception reports it.
struct ObjectBelief {
  Eigen::Vector2d mean{0, 0};
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
};

// The error of the robot's position belief: none, a Gaussian (AMCL's covariance), or a
// weighted particle set (multimodal, as a particle filter gives). Particles are world positions;
// their weighted mean is the belief, and their spread about it is the kernel.
struct RobotPoseDistribution {
  enum class Kind { Exact, Gaussian, Particles } kind = Kind::Exact;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  struct Particle {
    Eigen::Vector2d position;
    double weight = 1;
  };
  std::vector<Particle> particles;

  static RobotPoseDistribution exact() { return {}; }
  static RobotPoseDistribution gaussian(const Eigen::Matrix2d& covariance);
  static RobotPoseDistribution from_particles(std::vector<Particle> particles);
};

struct ArplaceRequest {
  ObjectBelief object;
  TableGeometry table;  // the table the object stands on
  RobotPoseDistribution robot;
  int samples = 100;
  uint64_t seed = 1;
  double resolution = 0.025;
  double extent = 3.0;  // the map covers the object's position +- extent / 2 in x and y
  // Outside the GSM's training range the map is an extrapolation: refused unless allowed,
  // and then reported in `warnings`.
  bool allow_extrapolation = false;
};

struct Arplace {
  ProbabilityMap map;
  Arm arm = Arm::Left;
  std::vector<std::string> warnings;
};

// Throws ArplaceError naming the input at fault: a covariance that is not positive
// semi-definite, zero samples, a grid too large, a GSM for another table height, a position
// outside the training range (unless allowed).
Arplace compute_arplace(const Gsm& gsm, const ArplaceRequest& request);

// The arm whose map has the larger maximum (left on a tie), and that map.
Arplace best_arm(Arplace left, Arplace right);

// The elementwise product of maps on aligned grids of one resolution, over the cells they
// share; ArplaceError when they do not overlap or differ in resolution.
ProbabilityMap product(const std::vector<const ProbabilityMap*>& maps);

// The best joint place for N objects: each object gets a different arm (per_object[i][arm] is
// the map of object i grasped with that arm), and of all such assignments the one whose
// product map has the largest maximum wins. ArplaceError when there are more objects than arms.
struct JointPlace {
  ProbabilityMap map;
  std::vector<Arm> arms;  // per object
};
JointPlace merge_objects(const std::vector<std::vector<const ProbabilityMap*>>& per_object);

}  // namespace arplan::learning
