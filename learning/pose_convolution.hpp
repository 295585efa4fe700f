// The robot-pose step of ARPLACE: a base commanded to a cell arrives displaced by the robot's
// localisation error, so the map is correlated with that error's distribution. A diagonal
// Gaussian runs as two 1-D passes; one with off-diagonal terms is not separable on the grid's
// axes and runs as a 2-D kernel (a line kernel when it is degenerate); a particle set gives a
// kernel of its particles' offsets about their weighted mean.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "learning/arplace.hpp"
#include "learning/probability_map.hpp"

namespace arplan::learning {

// One weight of a kernel at an offset in cells.
struct KernelTap {
  int dx = 0, dy = 0;
  float weight = 0;
};

// out(c) = sum over taps of weight * map(c + offset); cells off the grid count as zero.
ProbabilityMap correlate(const ProbabilityMap& map, const std::vector<KernelTap>& taps);

// The kernel of a zero-mean Gaussian with `covariance` (m^2) on cells of `resolution` metres,
// normalised to sum 1; one tap at (0, 0) when the covariance is zero.
std::vector<KernelTap> gaussian_kernel(const Eigen::Matrix2d& covariance, double resolution);
// The kernel of weighted particles' offsets about their weighted mean, bilinearly splatted.
std::vector<KernelTap> particle_kernel(
    const std::vector<RobotPoseDistribution::Particle>& particles, double resolution);

ProbabilityMap convolve_robot_pose(const ProbabilityMap& map, const RobotPoseDistribution& robot);

// Throws ArplaceError naming `what` unless `covariance` is finite, symmetric and positive
// semi-definite (to rounding).
void check_covariance(const Eigen::Matrix2d& covariance, const std::string& what);

}  // namespace arplan::learning
