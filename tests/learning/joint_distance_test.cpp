// The joint-distance experiment on hand-built GSMs whose success regions are circles: two cups
// can be grasped from one place exactly while their circles overlap.
#include "learning/joint_distance.hpp"

#include <gtest/gtest.h>

#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

TEST(JointDistance, JointPlacesVanishWhereTheSuccessRegionsStopOverlapping) {
  // Radius 0.3 m. The robot stands 0.1 m east of a cup it takes in its left hand and 0.1 m
  // west of one in its right, so with the western cup in the left hand the two circles'
  // centres are 0.2 m closer than the cups, and they overlap until the cups are 0.8 m apart.
  const Gsm left = testing::circle_gsm(0.3, {0.1, -0.6}, Arm::Left);
  const Gsm right = testing::circle_gsm(0.3, {-0.1, -0.6}, Arm::Right);
  JointDistanceRequest rq;
  rq.table = testing::kitchen_table();
  rq.distances = {0.20, 0.40, 0.70, 0.85};
  const auto rows = joint_distance_experiment(left, right, rq);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_GT(rows[0].best.probability, 0.95);
  EXPECT_GT(rows[1].best.probability, 0.95);
  // Shifted towards each other by 0.1 m each, the circles still overlap at 0.7 m...
  EXPECT_GT(rows[2].best.probability, 0.5);
  EXPECT_EQ(rows[3].best.probability, 0.0);  // ...and no longer at 0.85 m
  EXPECT_EQ(rows[0].arms, (std::vector<Arm>{Arm::Left, Arm::Right}));
  EXPECT_NEAR(rows[1].cup_1.x(), -0.2, 1e-12);
  EXPECT_NEAR(rows[1].cup_2.x(), 0.2, 1e-12);
  EXPECT_NEAR(rows[1].best.position.x(), 0.0, 0.05);
  EXPECT_NEAR(joint_distance_cut_off(rows, 0.85), 0.70, 1e-12);
}

TEST(JointDistance, DefaultDistancesArePaperSteps) {
  const Gsm left = testing::circle_gsm(0.3, {0.1, -0.6}, Arm::Left);
  const Gsm right = testing::circle_gsm(0.3, {-0.1, -0.6}, Arm::Right);
  JointDistanceRequest rq;
  rq.table = testing::kitchen_table();
  rq.samples = 10;
  const auto rows = joint_distance_experiment(left, right, rq);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_DOUBLE_EQ(rows.front().distance, 0.20);
  EXPECT_DOUBLE_EQ(rows.back().distance, 0.60);
  EXPECT_LT(joint_distance_cut_off({}, 0.85), 0);
}

}  // namespace
}  // namespace arplan::learning
