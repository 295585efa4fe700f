// The GSM as a function of the task parameters: the boundary for a cup position, and whether
// that position is one the model was learned for.
#include "learning/gsm.hpp"

namespace arplan::learning {

std::vector<Eigen::Vector2d> Gsm::boundary(const Eigen::Vector2d& t) const {
  const Eigen::Vector3d task(1, t.x(), t.y());
  const Eigen::VectorXd b = weights.transpose() * task;
  const Eigen::VectorXd h = mean + modes * b;
  std::vector<Eigen::Vector2d> points(kBoundaryPoints);
  for (int i = 0; i < kBoundaryPoints; ++i) points[i] = {h[i], h[kBoundaryPoints + i]};
  return points;
}

bool Gsm::in_training_range(const Eigen::Vector2d& t, double tolerance) const {
  return (t.array() >= t_min.array() - tolerance).all() &&
         (t.array() <= t_max.array() + tolerance).all();
}

}  // namespace arplan::learning
