// Where should the robot stand to grasp a cup, and can it grasp two from one place? The online
// ARPLACE from C++: a GSM (here the shipped ones), each cup's position belief and the robot's
// pose uncertainty in, probability maps out (learning/README.md).
#include <cstdio>

#include "learning/arplace.hpp"

int main() {
  using namespace arplan::learning;
  TableGeometry table = shipped_gsm(Arm::Left).training_table;  // the kitchen's table

  auto place = [&](Eigen::Vector2d cup, Arm arm) {
    ArplaceRequest rq;
    rq.object.mean = cup;
    rq.object.covariance = Eigen::Matrix2d::Identity() * 0.01 * 0.01;  // seen to 1 cm
    rq.table = table;
    rq.robot = RobotPoseDistribution::gaussian(Eigen::Matrix2d::Identity() * 0.03 * 0.03);
    return compute_arplace(shipped_gsm(arm), rq);
  };
  const Eigen::Vector2d cup_1(-0.2, 0.1), cup_2(0.2, 0.1);
  const Arplace one = best_arm(place(cup_1, Arm::Left), place(cup_1, Arm::Right));
  const MapCell best = one.map.argmax();
  std::printf("cup 1 alone: stand at (%.3f, %.3f) facing %.2f rad, %s arm, p = %.2f\n",
              best.position.x(), best.position.y(), one.map.heading, arm_name(one.arm),
              best.probability);

  const Arplace l1 = place(cup_1, Arm::Left), r1 = place(cup_1, Arm::Right);
  const Arplace l2 = place(cup_2, Arm::Left), r2 = place(cup_2, Arm::Right);
  const JointPlace joint = merge_objects({{&l1.map, &r1.map}, {&l2.map, &r2.map}});
  const MapCell both = joint.map.argmax();
  std::printf("both cups: stand at (%.3f, %.3f), cup 1 %s arm, cup 2 %s arm, p = %.2f\n",
              both.position.x(), both.position.y(), arm_name(joint.arms[0]),
              arm_name(joint.arms[1]), both.probability);
}
