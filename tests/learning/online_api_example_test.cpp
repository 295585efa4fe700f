// learning/README.md's C++ example, compiled and run: the online API from a GSM file to a
// joint place for two cups. The function body is the README's text.
#include <gtest/gtest.h>

#include <filesystem>

#include "synthetic_gsm.hpp"

// README example begins
#include "learning/arplace.hpp"

using namespace arplan::learning;

JointPlace plan_two_cups(const std::string& left_gsm, const std::string& right_gsm) {
  const Gsm left = read_gsm(left_gsm), right = read_gsm(right_gsm);
  TableGeometry table{"kitchen-table", {0, 0.4}, 0.0, 1.6, 0.8, 0.75};

  ArplaceRequest request;
  request.table = table;
  Eigen::Matrix2d robot_covariance;  // AMCL's, in m^2
  robot_covariance << 0.0025, 0.0005, 0.0005, 0.0016;
  request.robot = RobotPoseDistribution::gaussian(robot_covariance);

  std::vector<Arplace> maps;  // left and right for cup 1, then for cup 2
  for (Eigen::Vector2d cup : {Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.35, 0.25)}) {
    request.object.mean = cup;
    request.object.covariance = 0.0004 * Eigen::Matrix2d::Identity();  // 2 cm
    maps.push_back(compute_arplace(left, request));
    maps.push_back(compute_arplace(right, request));
  }
  JointPlace joint = merge_objects({{&maps[0].map, &maps[1].map}, {&maps[2].map, &maps[3].map}});
  const MapCell best = joint.map.argmax();  // stand at best.position, heading joint.map.heading
  std::printf("stand at (%.3f, %.3f): p = %.2f, cup 1 with the %s arm\n", best.position.x(),
              best.position.y(), best.probability, arm_name(joint.arms[0]));
  return joint;
}
// README example ends

TEST(OnlineApiExample, PlansTwoCupsFromGsmFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "arplan_online_api_example";
  std::filesystem::create_directories(dir);
  const std::string left = (dir / "left.gsm.json").string();
  const std::string right = (dir / "right.gsm.json").string();
  // Facing the table, the left arm reaches a cup from a base to the cup's right, so the left
  // arm takes the left cup and the right arm the right one.
  write_gsm(arplan::learning::testing::circle_gsm(0.3, {0.15, -0.6}, Arm::Left), left);
  write_gsm(arplan::learning::testing::circle_gsm(0.3, {-0.15, -0.6}, Arm::Right), right);
  const JointPlace joint = plan_two_cups(left, right);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(joint.arms, (std::vector<Arm>{Arm::Left, Arm::Right}));
  EXPECT_GT(joint.map.max(), 0.8);
  EXPECT_NEAR(joint.map.heading, M_PI / 2, 1e-12);
}
