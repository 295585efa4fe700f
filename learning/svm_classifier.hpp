// A two-class RBF support vector machine over 2-D base positions, through libsvm. The paper's
// kernel width sigma = 0.03 is Shogun's tau in m^2, so libsvm's gamma is 1/0.03 (DESIGN.md).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

struct svm_model;
struct svm_node;

namespace arplan::learning {

struct SvmParameters {
  double c = 20;
  double gamma = 1 / 0.03;
};

class SvmClassifier {
 public:
  // Trains on `points` labelled by `success`. Throws std::invalid_argument when the data are
  // empty, of unequal length or of one class only.
  SvmClassifier(const std::vector<Eigen::Vector2d>& points, const std::vector<bool>& success,
                SvmParameters parameters = {});
  ~SvmClassifier();
  SvmClassifier(const SvmClassifier&) = delete;
  SvmClassifier& operator=(const SvmClassifier&) = delete;

  // Positive where the classifier predicts success; its zero set is the boundary.
  double decision(const Eigen::Vector2d& p) const;
  bool predict(const Eigen::Vector2d& p) const { return decision(p) > 0; }
  int support_vectors() const;

  // The fraction of `points` it labels otherwise than `success`.
  double error(const std::vector<Eigen::Vector2d>& points, const std::vector<bool>& success) const;

 private:
  // libsvm's support vectors point into these nodes, so they live as long as the model.
  std::vector<svm_node> nodes_;
  svm_model* model_ = nullptr;
  double sign_ = 1;  // +1 when libsvm's first label is success
};

}  // namespace arplan::learning
