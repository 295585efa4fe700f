#include "learning/point_distribution_model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace arplan::learning {

std::vector<Eigen::Vector2d> resample_closed(const std::vector<Eigen::Vector2d>& points, int n) {
  const size_t m = points.size();
  if (m < 3 || n < 1) throw std::invalid_argument("a boundary needs at least 3 points");
  std::vector<double> along(m + 1, 0);  // arc length at each vertex, closing back to the first
  for (size_t i = 0; i < m; ++i) along[i + 1] = along[i] + (points[(i + 1) % m] - points[i]).norm();
  const double total = along[m];
  if (!(total > 0)) throw std::invalid_argument("a boundary needs a length");
  std::vector<Eigen::Vector2d> out;
  out.reserve(n);
  size_t segment = 0;
  for (int k = 0; k < n; ++k) {
    const double s = total * k / n;
    while (segment + 1 < m && along[segment + 1] <= s) ++segment;
    const double span = along[segment + 1] - along[segment];
    const double t = span > 0 ? (s - along[segment]) / span : 0;
    out.push_back(points[segment] + t * (points[(segment + 1) % m] - points[segment]));
  }
  return out;
}

namespace {

Eigen::Vector2d centroid(const std::vector<Eigen::Vector2d>& p) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : p) c += q;
  return c / static_cast<double>(p.size());
}

int index(const Alignment& a, int i, int n) {
  return a.reversed ? ((a.shift - i) % n + n) % n : (a.shift + i) % n;
}

}  // namespace

Alignment best_alignment(const std::vector<Eigen::Vector2d>& reference,
                         const std::vector<Eigen::Vector2d>& shape) {
  const int n = static_cast<int>(shape.size());
  if (n == 0 || reference.size() != shape.size()) {
    throw std::invalid_argument("aligned shapes need equally many points");
  }
  const Eigen::Vector2d cr = centroid(reference), cs = centroid(shape);
  Alignment best;
  best.cost = std::numeric_limits<double>::infinity();
  for (int reversed = 0; reversed < 2; ++reversed) {
    for (int shift = 0; shift < n; ++shift) {
      Alignment a{shift, reversed == 1, 0};
      for (int i = 0; i < n; ++i)
        a.cost += ((shape[index(a, i, n)] - cs) - (reference[i] - cr)).norm();
      if (a.cost < best.cost) best = a;
    }
  }
  return best;
}

std::vector<Eigen::Vector2d> apply_alignment(const std::vector<Eigen::Vector2d>& shape,
                                             const Alignment& a) {
  const int n = static_cast<int>(shape.size());
  std::vector<Eigen::Vector2d> out(n);
  for (int i = 0; i < n; ++i) out[i] = shape[index(a, i, n)];
  return out;
}

Eigen::VectorXd shape_vector(const std::vector<Eigen::Vector2d>& points) {
  const int n = static_cast<int>(points.size());
  Eigen::VectorXd h(2 * n);
  for (int i = 0; i < n; ++i) {
    h[i] = points[i].x();
    h[n + i] = points[i].y();
  }
  return h;
}

std::vector<Eigen::Vector2d> shape_points(const Eigen::VectorXd& shape) {
  const int n = static_cast<int>(shape.size() / 2);
  std::vector<Eigen::Vector2d> out(n);
  for (int i = 0; i < n; ++i) out[i] = {shape[i], shape[n + i]};
  return out;
}

PointDistributionModel fit_pdm(const Eigen::MatrixXd& h, double energy, int min_modes) {
  if (h.rows() < 2) throw std::invalid_argument("a PDM needs at least two shapes");
  PointDistributionModel pdm;
  pdm.mean = h.colwise().mean().transpose();
  const Eigen::MatrixXd centred = h.rowwise() - pdm.mean.transpose();
  const Eigen::MatrixXd covariance =
      centred.transpose() * centred / static_cast<double>(h.rows() - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  // Eigen orders them ascending; rounding can leave tiny negatives where the rank ends.
  pdm.eigenvalues = solver.eigenvalues().reverse().cwiseMax(0.0);
  const Eigen::MatrixXd vectors = solver.eigenvectors().rowwise().reverse();
  const double total = pdm.eigenvalues.sum();
  int kept = 0;
  double held = 0;
  if (total > 0) {
    while (kept < pdm.eigenvalues.size() && held < energy * total) held += pdm.eigenvalues[kept++];
    // Modes beyond the shapes' rank would be noise, so the minimum stops there.
    while (kept < min_modes && kept < pdm.eigenvalues.size() &&
           pdm.eigenvalues[kept] > 1e-12 * total) {
      held += pdm.eigenvalues[kept++];
    }
  } else {
    kept = 1;  // identical shapes: one (empty) mode keeps the model's form
  }
  pdm.energy_kept = total > 0 ? held / total : 1;
  pdm.modes = vectors.leftCols(kept);
  pdm.weights = centred * pdm.modes;
  return pdm;
}

namespace {

Eigen::MatrixXd design(const Eigen::MatrixXd& t) {
  Eigen::MatrixXd x(t.rows(), 3);
  x.col(0).setOnes();
  x.rightCols(2) = t;
  return x;
}

}  // namespace

Eigen::MatrixXd fit_task_mapping(const Eigen::MatrixXd& t, const Eigen::MatrixXd& b) {
  if (t.rows() != b.rows() || t.cols() != 2 || t.rows() < 3) {
    throw std::invalid_argument(
        "the task mapping needs at least 3 positions with 2 parameters each");
  }
  return design(t).colPivHouseholderQr().solve(b);
}

std::vector<double> multiple_correlation(const Eigen::MatrixXd& t, const Eigen::MatrixXd& b) {
  const Eigen::MatrixXd w = fit_task_mapping(t, b);
  const Eigen::MatrixXd residual = b - design(t) * w;
  std::vector<double> r;
  for (int j = 0; j < b.cols(); ++j) {
    const double total = (b.col(j).array() - b.col(j).mean()).square().sum();
    const double left = residual.col(j).squaredNorm();
    r.push_back(total > 0 ? std::sqrt(std::max(0.0, 1 - left / total)) : 1.0);
  }
  return r;
}

}  // namespace arplan::learning
