// The paper's Section VII joint-grasp experiment without the planner: two cups on one table edge,
// 20 to 60 cm apart, and the best joint place for grasping both (one in each hand). Above some
// distance no place is good enough, and the transformational planner leaves the plan alone.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "learning/arplace.hpp"

namespace arplan::learning {

struct JointDistanceRequest {
  TableGeometry table;                        // the GSMs' training table by default
  Eigen::Vector2d midpoint_local{0.0, 0.10};  // between the cups, in the table-edge frame
  std::vector<double> distances;              // empty: 0.20 to 0.60 m in 5 cm steps
  double cup_sigma = 0.01;                    // m, each cup's position belief, isotropic
  RobotPoseDistribution robot;                // the robot's pose belief error
  int samples = 100;
  uint64_t seed = 1;
  double threshold = 0.85;
};

struct JointDistanceRow {
  double distance = 0;
  Eigen::Vector2d cup_1, cup_2;  // world
  MapCell best;                  // the joint map's best cell
  double heading = 0;
  std::vector<Arm> arms;  // per cup
};

std::vector<JointDistanceRow> joint_distance_experiment(const Gsm& left, const Gsm& right,
                                                        const JointDistanceRequest& request);

// The largest distance whose best joint probability exceeds `threshold`, or a negative number
// when none does.
double joint_distance_cut_off(const std::vector<JointDistanceRow>& rows, double threshold);

}  // namespace arplan::learning
