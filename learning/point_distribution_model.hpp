// The paper's point distribution model: boundaries as equally many corresponding points, their
// principal modes of deformation, and the linear map from task parameters to mode weights.
// A shape vector holds a boundary's x coordinates, then its y coordinates (learning/gsm.hpp).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace arplan::learning {

// `n` points equally spaced by arc length round the closed polygon `points`, from its first.
// Throws std::invalid_argument for fewer than 3 points or a polygon of no length.
std::vector<Eigen::Vector2d> resample_closed(const std::vector<Eigen::Vector2d>& points, int n);

// The correspondence of `shape` to `reference` (equally many points): point i of the aligned
// shape is shape[(shift + i) % n], or shape[(shift - i) mod n] when reversed. Chosen to minimise
// the summed distances with both shapes' centroids moved to the origin, so a shape's position
// does not bias which of its points corresponds to which.
struct Alignment {
  int shift = 0;
  bool reversed = false;
  double cost = 0;  // the summed centred distances
};
Alignment best_alignment(const std::vector<Eigen::Vector2d>& reference,
                         const std::vector<Eigen::Vector2d>& shape);
std::vector<Eigen::Vector2d> apply_alignment(const std::vector<Eigen::Vector2d>& shape,
                                             const Alignment& a);

Eigen::VectorXd shape_vector(const std::vector<Eigen::Vector2d>& points);
std::vector<Eigen::Vector2d> shape_points(const Eigen::VectorXd& shape);

struct PointDistributionModel {
  Eigen::VectorXd mean;         // the mean shape vector
  Eigen::VectorXd eigenvalues;  // of the shapes' covariance, largest first, all of them
  Eigen::MatrixXd modes;        // the kept eigenvectors as columns
  Eigen::MatrixXd weights;      // K x kept: each shape's weights b = modes^T (h - mean)
  double energy_kept = 0;       // the kept eigenvalues' share of their sum
};

// The PDM of the rows of `h` (K shapes), keeping the fewest modes whose eigenvalues hold at least
// `energy` of the total, and at least `min_modes` while the shapes still vary along them.
// Throws std::invalid_argument for fewer than two shapes.
PointDistributionModel fit_pdm(const Eigen::MatrixXd& h, double energy = 0.95, int min_modes = 1);

// W (3 x k) minimising |[1 T] W - B| by least squares; T is K x 2, B is K x k.
Eigen::MatrixXd fit_task_mapping(const Eigen::MatrixXd& t, const Eigen::MatrixXd& b);

// Per column of B, the multiple correlation coefficient R of its least-squares regression on
// [1 T]: sqrt(1 - residual / total sum of squares), 1 when the column is exactly linear in T.
std::vector<double> multiple_correlation(const Eigen::MatrixXd& t, const Eigen::MatrixXd& b);

}  // namespace arplan::learning
