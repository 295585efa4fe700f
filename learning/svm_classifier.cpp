#include "learning/svm_classifier.hpp"

#include <libsvm/svm.h>

#include <algorithm>
#include <stdexcept>

namespace arplan::learning {

namespace {

void quiet(const char*) {}

}  // namespace

SvmClassifier::SvmClassifier(const std::vector<Eigen::Vector2d>& points,
                             const std::vector<bool>& success, SvmParameters parameters) {
  if (points.empty() || points.size() != success.size()) {
    throw std::invalid_argument("the SVM needs as many labels as points, and at least one");
  }
  const size_t successes = std::count(success.begin(), success.end(), true);
  if (successes == 0 || successes == success.size()) {
    throw std::invalid_argument("the SVM needs both successes and failures to separate");
  }
  svm_set_print_string_function(&quiet);
  const size_t n = points.size();
  nodes_.resize(3 * n);
  std::vector<svm_node*> rows(n);
  std::vector<double> labels(n);
  for (size_t i = 0; i < n; ++i) {
    nodes_[3 * i] = {1, points[i].x()};
    nodes_[3 * i + 1] = {2, points[i].y()};
    nodes_[3 * i + 2] = {-1, 0};
    rows[i] = &nodes_[3 * i];
    labels[i] = success[i] ? 1 : -1;
  }
  svm_problem problem{static_cast<int>(n), labels.data(), rows.data()};
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.gamma = parameters.gamma;
  param.C = parameters.c;
  param.cache_size = 16;
  param.eps = 1e-3;
  param.shrinking = 1;
  if (const char* bad = svm_check_parameter(&problem, &param)) {
    throw std::invalid_argument(std::string("libsvm: ") + bad);
  }
  model_ = svm_train(&problem, &param);
  // The model keeps pointers to the support vectors' rows, not to `rows` itself.
  int first[2];
  svm_get_labels(model_, first);
  sign_ = first[0] == 1 ? 1 : -1;
}

SvmClassifier::~SvmClassifier() { svm_free_and_destroy_model(&model_); }

double SvmClassifier::decision(const Eigen::Vector2d& p) const {
  const svm_node x[3] = {{1, p.x()}, {2, p.y()}, {-1, 0}};
  double value = 0;
  svm_predict_values(model_, x, &value);
  return sign_ * value;
}

int SvmClassifier::support_vectors() const { return svm_get_nr_sv(model_); }

double SvmClassifier::error(const std::vector<Eigen::Vector2d>& points,
                            const std::vector<bool>& success) const {
  if (points.empty()) return 0;
  size_t wrong = 0;
  for (size_t i = 0; i < points.size(); ++i) wrong += predict(points[i]) != success[i];
  return static_cast<double>(wrong) / points.size();
}

}  // namespace arplan::learning
