// The robot as a Simbody multibody tree: a Planar base (q = θ, x, y) and for each arm a chain of
// six Pin mobilizers ending in a hand with two Slider fingers. Simbody stays behind this
// header; callers get frames as plain Eigen transforms.
#pragma once

#include <memory>

#include "sim/arm_chain.hpp"
#include "sim/robot_spec.hpp"

namespace arplan::sim {

class RobotKinematics {
 public:
  explicit RobotKinematics(const RobotSpec& spec = {});
  ~RobotKinematics();
  RobotKinematics(const RobotKinematics&) = delete;
  RobotKinematics& operator=(const RobotKinematics&) = delete;

  const RobotSpec& spec() const;

  // The chain of `arm` with joint frames read from the Simbody model, in the base frame.
  const ArmChain& chain(Arm arm) const;

  // Forward kinematics through Simbody itself: sets Q, realizes Position and reads the body
  // transforms. Frames are in the world. The reference the fast chain is tested against.
  ChainFrames arm_frames(const Pose2& base, Arm arm, const JointVector& q);
  Frame3 base_frame(const Pose2& base);
  // The two finger bodies of `arm`'s gripper with the jaws `opening` metres apart.
  std::array<Frame3, 2> finger_frames(const Pose2& base, Arm arm, const JointVector& q,
                                      double opening);

 private:
  struct Model;
  std::unique_ptr<Model> model_;
};

}  // namespace arplan::sim
