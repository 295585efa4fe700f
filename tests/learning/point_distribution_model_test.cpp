#include "learning/point_distribution_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

using namespace arplan::learning;
using Eigen::Vector2d;

namespace {

std::vector<Vector2d> ellipse(double a, double b, Vector2d centre, int n, double phase = 0) {
  std::vector<Vector2d> p;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * std::numbers::pi * i / n;
    p.push_back(centre + Vector2d(a * std::cos(t), b * std::sin(t)));
  }
  return p;
}

}  // namespace

TEST(PointDistributionModel, ResamplesASquareEquallyByArcLength) {
  const std::vector<Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vector2d> p = resample_closed(square, 8);
  ASSERT_EQ(p.size(), 8u);
  EXPECT_TRUE(p[1].isApprox(Vector2d(0.5, 0)));
  EXPECT_TRUE(p[2].isApprox(Vector2d(1, 0)));
  EXPECT_TRUE(p[5].isApprox(Vector2d(0.5, 1)));
  EXPECT_TRUE(p[7].isApprox(Vector2d(0, 0.5)));
}

TEST(PointDistributionModel, AlignmentRecoversAKnownShiftAndReversal) {
  const std::vector<Vector2d> reference = ellipse(0.4, 0.2, {0, 0}, 20, 0.3);
  std::vector<Vector2d> shape(20);
  // shape[j] = reference[(7 - j) mod 20] + a translation: reversed, shifted by 7.
  for (int j = 0; j < 20; ++j) shape[j] = reference[((7 - j) % 20 + 20) % 20] + Vector2d(2, -1);
  const Alignment a = best_alignment(reference, shape);
  EXPECT_TRUE(a.reversed);
  EXPECT_EQ(a.shift, 7);
  EXPECT_NEAR(a.cost, 0, 1e-9);
  const std::vector<Vector2d> aligned = apply_alignment(shape, a);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(aligned[i].isApprox(reference[i] + Vector2d(2, -1)));

  std::vector<Vector2d> forward(20);
  for (int j = 0; j < 20; ++j) forward[j] = reference[(j + 13) % 20];
  const Alignment f = best_alignment(reference, forward);
  EXPECT_FALSE(f.reversed);
  EXPECT_EQ(f.shift, 7);  // forward[(7 + i) % 20] = reference[i]
}

TEST(PointDistributionModel, RecoversKnownModesAndEnergies) {
  // Shapes = mean + 3 s1 u1 + 1 s2 u2 with orthonormal u1, u2 and s uncorrelated, zero mean.
  const int k = 40;
  Eigen::VectorXd mean = Eigen::VectorXd::LinSpaced(k, -1, 1);
  Eigen::VectorXd u1 = Eigen::VectorXd::Zero(k), u2 = Eigen::VectorXd::Zero(k);
  u1.head(20).setConstant(1 / std::sqrt(20.0));
  u2.tail(20).setConstant(1 / std::sqrt(20.0));
  const double s1[4] = {1, -1, 1, -1}, s2[4] = {1, 1, -1, -1};
  Eigen::MatrixXd h(4, k);
  for (int i = 0; i < 4; ++i) h.row(i) = (mean + 3 * s1[i] * u1 + s2[i] * u2).transpose();
  const PointDistributionModel pdm = fit_pdm(h, 0.95);
  EXPECT_TRUE(pdm.mean.isApprox(mean));
  // Sample covariance with K - 1 = 3: eigenvalues 9 * 4 / 3 = 12 and 4 / 3.
  EXPECT_NEAR(pdm.eigenvalues[0], 12, 1e-9);
  EXPECT_NEAR(pdm.eigenvalues[1], 4.0 / 3, 1e-9);
  EXPECT_NEAR(pdm.eigenvalues.tail(k - 2).cwiseAbs().maxCoeff(), 0, 1e-9);
  // The first mode holds 12 / (12 + 4/3) = 90 %: 95 % needs both, 85 % only the first.
  ASSERT_EQ(pdm.modes.cols(), 2);
  EXPECT_NEAR(pdm.energy_kept, 1, 1e-12);
  EXPECT_NEAR(std::abs(pdm.modes.col(0).dot(u1)), 1, 1e-9);
  EXPECT_NEAR(std::abs(pdm.modes.col(1).dot(u2)), 1, 1e-9);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(std::abs(pdm.weights(i, 0)), 3, 1e-9);
    EXPECT_NEAR(std::abs(pdm.weights(i, 1)), 1, 1e-9);
  }
  const PointDistributionModel one = fit_pdm(h, 0.85);
  ASSERT_EQ(one.modes.cols(), 1);
  EXPECT_NEAR(one.energy_kept, 0.9, 1e-9);
  // A minimum of two modes keeps the second even where the energy rule would stop, but never
  // a third: the shapes do not vary beyond two directions.
  const PointDistributionModel two = fit_pdm(h, 0.85, 2);
  ASSERT_EQ(two.modes.cols(), 2);
  EXPECT_NEAR(two.energy_kept, 1, 1e-12);
  EXPECT_EQ(fit_pdm(h, 0.85, 3).modes.cols(), 2);
}

TEST(PointDistributionModel, TaskMappingRecoversALinearRelationExactly) {
  Eigen::MatrixXd t(5, 2), b(5, 2);
  t << -0.4, 0.1, -0.1, 0.2, 0.2, 0.3, 0.5, 0.1, 0.0, 0.25;
  Eigen::MatrixXd w_true(3, 2);
  w_true << 0.3, -1, 2, 0.5, -0.7, 4;
  for (int i = 0; i < 5; ++i) b.row(i) = Eigen::RowVector3d(1, t(i, 0), t(i, 1)) * w_true;
  const Eigen::MatrixXd w = fit_task_mapping(t, b);
  EXPECT_TRUE(w.isApprox(w_true, 1e-12));
  for (double r : multiple_correlation(t, b)) EXPECT_NEAR(r, 1, 1e-12);
}

TEST(PointDistributionModel, CorrelationOfANoiseModeIsBelowOne) {
  Eigen::MatrixXd t(6, 2), b(6, 1);
  t << 0, 0, 1, 0, 0, 1, 1, 1, 2, 0, 0, 2;
  b << 1, -1, -1, 1, 1, -1;  // not linear in T
  const double r = multiple_correlation(t, b)[0];
  EXPECT_GT(r, 0);
  EXPECT_LT(r, 0.9);
}

TEST(PointDistributionModel, BadInputIsAnError) {
  EXPECT_THROW(resample_closed({{0, 0}, {1, 0}}, 20), std::invalid_argument);
  EXPECT_THROW(fit_pdm(Eigen::MatrixXd::Zero(1, 40)), std::invalid_argument);
  EXPECT_THROW(best_alignment(ellipse(1, 1, {0, 0}, 20), ellipse(1, 1, {0, 0}, 19)),
               std::invalid_argument);
}
