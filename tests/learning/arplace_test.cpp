// Algorithm 2 on hand-built GSMs whose maps are known: a circle of success 0.3 m round a point
// 0.6 m in front of the cup, which moves with the cup.
#include "learning/arplace.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

using testing::circle_gsm;
using testing::kitchen_table;

ArplaceRequest request_at(Eigen::Vector2d cup,
                          Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero()) {
  ArplaceRequest r;
  r.object.mean = cup;
  r.object.covariance = covariance;
  r.table = kitchen_table();
  return r;
}

std::string error_of(const Gsm& gsm, const ArplaceRequest& r) {
  try {
    compute_arplace(gsm, r);
  } catch (const ArplaceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ComputeArplace, ZeroCovarianceGivesTheBoundaryFilledOnce) {
  const Arplace a = compute_arplace(circle_gsm(), request_at({0.2, 0.2}));
  EXPECT_FLOAT_EQ(a.map.max(), 1.0f);
  EXPECT_EQ(a.arm, Arm::Left);
  EXPECT_TRUE(a.warnings.empty());
  EXPECT_NEAR(a.map.heading, M_PI / 2, 1e-12);
  const Eigen::Vector2d centre(0.2, -0.4);  // cup + (0, -0.6)
  const double r = 0.3, slack = 0.03;       // the 20-gon lies within 1.3 cm inside the circle
  for (int iy = 0; iy < a.map.ny(); ++iy)
    for (int ix = 0; ix < a.map.nx(); ++ix) {
      const double d = (a.map.centre(ix, iy) - centre).norm();
      if (d < r - slack) {
        ASSERT_EQ(a.map.at(ix, iy), 1.0f);
      }
      if (d > r) {
        ASSERT_EQ(a.map.at(ix, iy), 0.0f);
      }
    }
}

TEST(ComputeArplace, TheGridIsAlignedToMultiplesOfTheResolution) {
  const Arplace a = compute_arplace(circle_gsm(), request_at({0.213, 0.2071}));
  const Eigen::Vector2d cells = a.map.origin() / a.map.resolution();
  EXPECT_NEAR(cells.x(), std::round(cells.x()), 1e-9);
  EXPECT_NEAR(cells.y(), std::round(cells.y()), 1e-9);
  EXPECT_EQ(a.map.nx(), 121);
  EXPECT_EQ(a.map.ny(), 121);
  const double half = a.map.resolution() / 2;  // the cells cover the region
  EXPECT_LE(a.map.origin().x() - half, 0.213 - 1.5);
  EXPECT_GE(a.map.centre(120, 0).x() + half, 0.213 + 1.5);
  EXPECT_LE(a.map.origin().y() - half, 0.2071 - 1.5);
  EXPECT_GE(a.map.centre(0, 120).y() + half, 0.2071 + 1.5);
}

TEST(ComputeArplace, TheMaximumDropsAsTheObjectCovarianceGrows) {
  double previous = 1.01;
  for (double sigma : {0.0, 0.15, 0.3, 0.5}) {
    ArplaceRequest r = request_at({0.1, 0.3}, sigma * sigma * Eigen::Matrix2d::Identity());
    r.samples = 400;
    const double m = compute_arplace(circle_gsm(), r).map.max();
    EXPECT_LT(m, previous) << "sigma " << sigma;
    previous = m;
  }
  EXPECT_LT(previous, 0.5);
}

TEST(ComputeArplace, AFullObjectCovarianceSpreadsTheMapAlongItsAxis) {
  Eigen::Matrix2d c;
  c << 0.02, 0.0199, 0.0199, 0.02;  // nearly all the spread along (1, 1)
  ArplaceRequest r = request_at({0.1, 0.3}, c);
  r.samples = 300;
  const Arplace a = compute_arplace(circle_gsm(), r);
  const Eigen::Vector2d centre(0.1, -0.3);
  const Eigen::Vector2d diagonal = Eigen::Vector2d(1, 1).normalized();
  const Eigen::Vector2d across(-diagonal.y(), diagonal.x());
  EXPECT_GT(a.map.probability(centre + 0.42 * diagonal), 0.05);
  EXPECT_GT(a.map.probability(centre - 0.42 * diagonal), 0.05);
  EXPECT_EQ(a.map.probability(centre + 0.42 * across), 0.0);
  EXPECT_EQ(a.map.probability(centre - 0.42 * across), 0.0);
}

TEST(ComputeArplace, IsDeterministicBySeed) {
  ArplaceRequest r = request_at({0.1, 0.3}, 0.01 * Eigen::Matrix2d::Identity());
  const auto a = compute_arplace(circle_gsm(), r).map.cells();
  EXPECT_EQ(compute_arplace(circle_gsm(), r).map.cells(), a);
  r.seed = 2;
  EXPECT_NE(compute_arplace(circle_gsm(), r).map.cells(), a);
}

TEST(ComputeArplace, ARotatedTableGivesTheRotatedMap) {
  const Arplace flat = compute_arplace(circle_gsm(), request_at({0.2, 0.2}));
  TableGeometry t = kitchen_table();
  const double yaw = 2.3;
  const Eigen::Rotation2Dd rot(yaw);
  t.centre = {4, -1};
  t.yaw = yaw;
  // The same cup in the table's own frame: the kitchen table's frame is offset by its centre.
  const auto to_rotated = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(t.centre + rot * (p - kitchen_table().centre));
  };
  ArplaceRequest r = request_at(to_rotated({0.2, 0.2}));
  r.table = t;
  const Arplace turned = compute_arplace(circle_gsm(), r);
  EXPECT_NEAR(std::remainder(turned.map.heading - (M_PI / 2 + yaw), 2 * M_PI), 0, 1e-9);
  const Eigen::Vector2d centre(0.2, -0.4);
  int compared = 0;
  for (int iy = 0; iy < flat.map.ny(); iy += 3)
    for (int ix = 0; ix < flat.map.nx(); ix += 3) {
      const Eigen::Vector2d p = flat.map.centre(ix, iy);
      const double d = (p - centre).norm();
      if (std::abs(d - 0.3) < 0.06) continue;  // cells on the boundary differ by the grid
      ASSERT_EQ(turned.map.probability(to_rotated(p)), flat.map.at(ix, iy)) << p.transpose();
      ++compared;
    }
  EXPECT_GT(compared, 1000);
}

TEST(ComputeArplace, TheRobotPoseConvolutionSmoothsTheMap) {
  ArplaceRequest r = request_at({0.2, 0.2});
  Eigen::Matrix2d c;
  c << 0.01, 0.004, 0.004, 0.006;
  r.robot = RobotPoseDistribution::gaussian(c);
  const Arplace a = compute_arplace(circle_gsm(), r);
  EXPECT_LT(a.map.max(), 1.0);
  EXPECT_GT(a.map.max(), 0.6);
  EXPECT_GT(a.map.probability({0.2, -0.4 + 0.32}), 0.05);  // just outside the circle
  EXPECT_NEAR(a.map.heading, M_PI / 2, 1e-12);
}

TEST(ComputeArplace, OutsideTheTrainingRangeIsAnErrorUnlessAllowed) {
  ArplaceRequest r = request_at({0.68, 0.1});  // nearest the front edge; t_max.x is 0.6
  EXPECT_NE(error_of(circle_gsm(), r).find("outside the GSM's training range"), std::string::npos);
  r.allow_extrapolation = true;
  const Arplace a = compute_arplace(circle_gsm(), r);
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].find("extrapolation"), std::string::npos);
  // Within the tolerance of 2 cm: no warning.
  EXPECT_TRUE(compute_arplace(circle_gsm(), request_at({0.61, 0.1})).warnings.empty());
}

TEST(ComputeArplace, BadRequestsAreErrorsNamingTheInput) {
  Eigen::Matrix2d not_psd;
  not_psd << 0.01, 0.03, 0.03, 0.01;
  EXPECT_NE(error_of(circle_gsm(), request_at({0.1, 0.3}, not_psd))
                .find("object position: the covariance is not positive semi-definite"),
            std::string::npos);
  ArplaceRequest zero = request_at({0.1, 0.3});
  zero.samples = 0;
  EXPECT_NE(error_of(circle_gsm(), zero).find("samples must be positive"), std::string::npos);
  ArplaceRequest huge = request_at({0.1, 0.3});
  huge.extent = 1000;
  EXPECT_NE(error_of(circle_gsm(), huge).find("too large a grid"), std::string::npos);
  ArplaceRequest higher = request_at({0.1, 0.3});
  higher.table.height = 0.9;
  EXPECT_NE(error_of(circle_gsm(), higher).find("learned for a table 0.75"), std::string::npos);
  higher.table.height = 0.758;  // within a centimetre
  EXPECT_NO_THROW(compute_arplace(circle_gsm(), higher));
  EXPECT_NE(error_of(circle_gsm(), request_at({0.1, 1.3})).find("not on table 'kitchen-table'"),
            std::string::npos);
  Gsm broken = circle_gsm();
  broken.weights.resize(2, 2);
  EXPECT_NE(error_of(broken, request_at({0.1, 0.3})).find("dimensions"), std::string::npos);
}

TEST(BestArm, TakesTheLargerMaximumAndLeftOnATie) {
  Arplace left = compute_arplace(circle_gsm(0.3, {0, -0.6}, Arm::Left), request_at({0.1, 0.3}));
  Arplace right = compute_arplace(circle_gsm(0.3, {0, -0.6}, Arm::Right), request_at({0.1, 0.3}));
  EXPECT_EQ(best_arm(left, right).arm, Arm::Left);
  right.map.at(0, 0) = 1.5f;
  EXPECT_EQ(best_arm(left, right).arm, Arm::Right);
}

}  // namespace
}  // namespace arplan::learning
