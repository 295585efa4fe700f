// PLA4MAN, the paper's Algorithm 2: sample the object's position, take the GSM's boundary for
// each sample in the frame of the table edge nearest the object, fill and average the
// boundaries, then correlate with the robot's pose error.
#include "learning/arplace.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>

#include "learning/coverage_grid.hpp"
#include "learning/pose_convolution.hpp"

namespace arplan::learning {

namespace {

constexpr double kRangeTolerance = 0.02;        // metres beyond the training range still inside
constexpr double kTableHeightTolerance = 0.01;  // metres

std::string format_point(const Eigen::Vector2d& p) {
  char b[64];
  std::snprintf(b, sizeof b, "(%.3f, %.3f)", p.x(), p.y());
  return b;
}

// The cells that cover mean +- extent / 2, centred on multiples of the resolution.
ProbabilityMap grid_around(const Eigen::Vector2d& mean, double extent, double res) {
  if (!(res > 0) || !std::isfinite(res))
    throw ArplaceError("arplace: the resolution must be a positive number of metres");
  if (!(extent > 0) || !std::isfinite(extent))
    throw ArplaceError("arplace: the extent must be a positive number of metres");
  const double side = extent / res + 1;
  if (side * side > static_cast<double>(ProbabilityMap::kMaxCells))
    throw ArplaceError("arplace: a " + std::to_string(extent) + " m region at " +
                       std::to_string(res) + " m is too large a grid (limit " +
                       std::to_string(ProbabilityMap::kMaxCells) + " cells)");
  const Eigen::Vector2d lo = ((mean.array() - extent / 2) / res + 0.5).floor();
  const Eigen::Vector2d hi = ((mean.array() + extent / 2) / res - 0.5).ceil();
  return ProbabilityMap(lo * res, res, static_cast<int>(hi.x() - lo.x()) + 1,
                        static_cast<int>(hi.y() - lo.y()) + 1);
}

void check_gsm(const Gsm& gsm) {
  if (gsm.mean.size() != 2 * kBoundaryPoints || gsm.modes.rows() != 2 * kBoundaryPoints ||
      gsm.weights.rows() != 3 || gsm.weights.cols() != gsm.modes.cols())
    throw ArplaceError("arplace: the GSM's dimensions are inconsistent (mean " +
                       std::to_string(gsm.mean.size()) + ", modes " +
                       std::to_string(gsm.modes.rows()) + " x " + std::to_string(gsm.modes.cols()) +
                       ", weights " + std::to_string(gsm.weights.rows()) + " x " +
                       std::to_string(gsm.weights.cols()) + ")");
}

}  // namespace

RobotPoseDistribution RobotPoseDistribution::gaussian(const Eigen::Matrix2d& covariance) {
  check_covariance(covariance, "robot pose");
  RobotPoseDistribution d;
  d.kind = Kind::Gaussian;
  d.covariance = covariance;
  return d;
}

RobotPoseDistribution RobotPoseDistribution::from_particles(std::vector<Particle> particles) {
  RobotPoseDistribution d;
  d.kind = Kind::Particles;
  d.particles = std::move(particles);
  return d;
}

Arplace compute_arplace(const Gsm& gsm, const ArplaceRequest& request) {
  check_gsm(gsm);
  if (request.samples <= 0)
    throw ArplaceError("arplace: the number of samples must be positive, got " +
                       std::to_string(request.samples));
  const ObjectBelief& object = request.object;
  if (!object.mean.allFinite()) throw ArplaceError("arplace: the object's position is not finite");
  check_covariance(object.covariance, "object position");
  const TableGeometry& table = request.table;
  if (std::abs(gsm.table_height - table.height) > kTableHeightTolerance)
    throw ArplaceError("arplace: the GSM was learned for a table " +
                       std::to_string(gsm.table_height) + " m high, but table '" + table.name +
                       "' is " + std::to_string(table.height) + " m high");
  if (!on_table_top(table, object.mean))
    throw ArplaceError("arplace: the object at " + format_point(object.mean) +
                       " is not on table '" + table.name + "'");

  Arplace result;
  result.arm = gsm.arm;
  const TableEdgeFrame frame = nearest_edge_frame(table, object.mean);
  const Eigen::Vector2d t_mean = frame.to_local(object.mean);
  if (!gsm.in_training_range(t_mean, kRangeTolerance)) {
    const std::string what = "the object at " + format_point(t_mean) +
                             " in the table-edge frame is outside the GSM's training range " +
                             format_point(gsm.t_min) + " - " + format_point(gsm.t_max);
    if (!request.allow_extrapolation) throw ArplaceError("arplace: " + what);
    result.warnings.push_back(what + "; the map is an extrapolation");
  }

  ProbabilityMap grid = grid_around(object.mean, request.extent, request.resolution);
  grid.heading = frame.facing_heading();
  CoverageGrid coverage(grid);
  // Object positions are mean + L z with L L^T = covariance; the eigen-decomposition keeps L
  // real for a singular (zero or degenerate) covariance, where a Cholesky factor would not exist.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(object.covariance);
  const Eigen::Matrix2d factor =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
  std::mt19937_64 rng(request.seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector2d> polygon;
  for (int s = 0; s < request.samples; ++s) {
    const Eigen::Vector2d z(normal(rng), normal(rng));
    const Eigen::Vector2d position = object.mean + factor * z;
    polygon = gsm.boundary(frame.to_local(position));
    for (Eigen::Vector2d& p : polygon) p = frame.to_world(p);
    coverage.add(polygon);
  }
  ProbabilityMap mean_map = coverage.counts(1.0 / request.samples);
  result.map = convolve_robot_pose(mean_map, request.robot);
  result.map.heading = grid.heading;
  return result;
}

Arplace best_arm(Arplace left, Arplace right) {
  return right.map.max() > left.map.max() ? std::move(right) : std::move(left);
}

}  // namespace arplan::learning
