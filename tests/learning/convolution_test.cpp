// The robot-pose step: mass is kept, a correlated Gaussian blurs along its axis, the separable
// and 2-D paths agree, and particle sets shift and duplicate the map.
#include <gtest/gtest.h>

#include <numeric>

#include "learning/pose_convolution.hpp"

namespace arplan::learning {
namespace {

double mass(const ProbabilityMap& m) {
  return std::accumulate(m.cells().begin(), m.cells().end(), 0.0);
}

ProbabilityMap delta_map(int nx = 81, int ny = 81) {
  ProbabilityMap m({-1.0, -1.0}, 0.025, nx, ny);
  m.at(nx / 2, ny / 2) = 1;
  return m;
}

ProbabilityMap disc_map() {
  ProbabilityMap m({-1.0, -1.0}, 0.025, 81, 81);
  for (int iy = 0; iy < 81; ++iy)
    for (int ix = 0; ix < 81; ++ix)
      if (m.centre(ix, iy).norm() < 0.3) m.at(ix, iy) = 0.8f;
  return m;
}

TEST(PoseConvolution, GaussiansAndParticlesPreserveMass) {
  const ProbabilityMap m = disc_map();
  const double before = mass(m);
  Eigen::Matrix2d diagonal;
  diagonal << 0.004, 0, 0, 0.001;
  Eigen::Matrix2d correlated;
  correlated << 0.004, 0.0015, 0.0015, 0.002;
  EXPECT_NEAR(mass(convolve_robot_pose(m, RobotPoseDistribution::gaussian(diagonal))), before,
              1e-3 * before);
  EXPECT_NEAR(mass(convolve_robot_pose(m, RobotPoseDistribution::gaussian(correlated))), before,
              1e-3 * before);
  const auto particles = RobotPoseDistribution::from_particles(
      {{{0.013, 0.0}, 1}, {{-0.1, 0.07}, 2}, {{0.2, 0.2}, 0.5}});
  EXPECT_NEAR(mass(convolve_robot_pose(m, particles)), before, 1e-3 * before);
  EXPECT_EQ(convolve_robot_pose(m, RobotPoseDistribution::exact()).cells(), m.cells());
}

TEST(PoseConvolution, ZeroCovarianceLeavesTheMapUnchanged) {
  const ProbabilityMap m = disc_map();
  EXPECT_EQ(
      convolve_robot_pose(m, RobotPoseDistribution::gaussian(Eigen::Matrix2d::Zero())).cells(),
      m.cells());
}

TEST(PoseConvolution, ACorrelatedGaussianBlursAlongItsAxis) {
  Eigen::Matrix2d c;
  c << 0.01, 0.008, 0.008, 0.01;  // major axis along (1, 1)
  const ProbabilityMap out = convolve_robot_pose(delta_map(), RobotPoseDistribution::gaussian(c));
  const int m = 40, k = 6;
  EXPECT_GT(out.at(m + k, m + k), 5 * out.at(m + k, m - k));
  EXPECT_NEAR(out.at(m + k, m + k), out.at(m - k, m - k), 1e-7);
  EXPECT_NEAR(out.at(m + k, m - k), out.at(m - k, m + k), 1e-7);
  c(0, 1) = c(1, 0) = -0.008;
  const ProbabilityMap flipped =
      convolve_robot_pose(delta_map(), RobotPoseDistribution::gaussian(c));
  EXPECT_NEAR(flipped.at(m + k, m - k), out.at(m + k, m + k), 1e-7);
}

TEST(PoseConvolution, TheSeparablePassesEqualTheTwoDimensionalKernel) {
  Eigen::Matrix2d c;
  c << 0.003, 0, 0, 0.0012;
  const ProbabilityMap m = disc_map();
  const ProbabilityMap separable = convolve_robot_pose(m, RobotPoseDistribution::gaussian(c));
  const ProbabilityMap direct = correlate(m, gaussian_kernel(c, m.resolution()));
  for (size_t i = 0; i < m.cells().size(); ++i)
    ASSERT_NEAR(separable.cells()[i], direct.cells()[i], 1e-5) << i;
}

TEST(PoseConvolution, ADegenerateCovarianceBlursAlongALine) {
  Eigen::Matrix2d c;
  c << 0.005, 0.005, 0.005, 0.005;  // all the spread along (1, 1), none across
  const ProbabilityMap out = convolve_robot_pose(delta_map(), RobotPoseDistribution::gaussian(c));
  EXPECT_NEAR(mass(out), 1.0, 1e-5);
  EXPECT_GT(out.at(44, 44), 0.01);
  EXPECT_EQ(out.at(44, 36), 0.0f);
}

TEST(PoseConvolution, ParticlesShiftAndDuplicateTheMap) {
  // Weights 3 and 1 at x = 0 and 0.4: the mean is 0.1, the offsets -0.1 (3/4) and 0.3 (1/4).
  // A base sent to c arrives at c + offset, so the delta at cell 40 is seen from 44 and 28.
  const auto two = RobotPoseDistribution::from_particles({{{0, 0}, 3}, {{0.4, 0}, 1}});
  const ProbabilityMap out = convolve_robot_pose(delta_map(), two);
  EXPECT_NEAR(out.at(44, 40), 0.75, 1e-6);
  EXPECT_NEAR(out.at(28, 40), 0.25, 1e-6);
  EXPECT_NEAR(mass(out), 1.0, 1e-6);
  // One particle: the belief is the particle, so nothing moves.
  const auto one = RobotPoseDistribution::from_particles({{{5, 5}, 1}});
  EXPECT_EQ(convolve_robot_pose(delta_map(), one).cells(), delta_map().cells());
}

TEST(PoseConvolution, BadDistributionsAreErrors) {
  Eigen::Matrix2d not_psd;
  not_psd << 0.01, 0.02, 0.02, 0.01;
  EXPECT_THROW(RobotPoseDistribution::gaussian(not_psd), ArplaceError);
  Eigen::Matrix2d asymmetric;
  asymmetric << 0.01, 0.001, 0, 0.01;
  EXPECT_THROW(RobotPoseDistribution::gaussian(asymmetric), ArplaceError);
  const ProbabilityMap m = delta_map();
  EXPECT_THROW(convolve_robot_pose(m, RobotPoseDistribution::from_particles({})), ArplaceError);
  EXPECT_THROW(convolve_robot_pose(m, RobotPoseDistribution::from_particles({{{0, 0}, -1}})),
               ArplaceError);
  EXPECT_THROW(convolve_robot_pose(m, RobotPoseDistribution::from_particles({{{0, 0}, 0}})),
               ArplaceError);
}

}  // namespace
}  // namespace arplan::learning
