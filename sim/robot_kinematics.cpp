// Builds the Simbody tree for the robot and answers kinematic queries with it. This is the only
// file that includes Simbody, whose headers are expensive to compile.
#include "sim/robot_kinematics.hpp"

#include <Simbody.h>

namespace arplan::sim {

namespace {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;

Frame3 to_frame(const Transform& X) {
  Frame3 f;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) f.R(i, j) = X.R()[i][j];
    f.p[i] = X.p()[i];
  }
  return f;
}

// Frames that turn a Pin's z axis into the parent link's y (pitch) or x (roll) axis.
const Rotation kPitch(-SimTK::Pi / 2, SimTK::XAxis);
const Rotation kRoll(SimTK::Pi / 2, SimTK::YAxis);

SimTK::Body::Rigid link_body(double mass, double length) {
  // Inertia only matters if someone integrates; kinematics ignores it, but Simbody wants
  // a physically valid body.
  return SimTK::Body::Rigid(
      SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::UnitInertia(0.01 + length * length / 3)));
}

}  // namespace

struct RobotKinematics::Model {
  RobotSpec spec;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  MobilizedBody::Planar base;
  std::array<std::array<MobilizedBody::Pin, kArmJoints>, 2> links;
  std::array<std::array<MobilizedBody::Slider, 2>, 2> fingers;
  std::array<ArmChain, 2> chains;
  SimTK::State state;

  explicit Model(const RobotSpec& s) : spec(s) {
    base = MobilizedBody::Planar(matter.Ground(), Transform(), link_body(60, 0), Transform());
    for (Arm arm : {Arm::Left, Arm::Right}) build_arm(arm);
    system.realizeTopology();
    state = system.getDefaultState();
  }

  void build_arm(Arm arm) {
    const int a = static_cast<int>(arm);
    const Vec3 sh = shoulder_position(spec, arm);
    struct Placement {
      Rotation axis;
      double offset;  // along the parent link's x axis
      double mass, length;
    };
    const std::array<Placement, kArmJoints> place{{{Rotation(), 0, 2.0, 0.05},
                                                   {kPitch, 0, 2.0, spec.upper_arm},
                                                   {kPitch, spec.upper_arm, 1.5, spec.forearm},
                                                   {kRoll, spec.forearm, 0.8, 0.05},
                                                   {kPitch, 0, 0.5, 0.05},
                                                   {kRoll, 0, 0.5, spec.hand}}};
    const auto limits = joint_limits(spec, arm);
    std::array<RevoluteJoint, kArmJoints> joints;
    MobilizedBody* parent = &base;
    for (int i = 0; i < kArmJoints; ++i) {
      const Placement& p = place[i];
      const SimTK::Vec3 at = i == 0 ? SimTK::Vec3(sh.x, sh.y, sh.z) : SimTK::Vec3(p.offset, 0, 0);
      const Transform X_PF(p.axis, at), X_BM(p.axis, SimTK::Vec3(0));
      links[a][i] = MobilizedBody::Pin(*parent, X_PF, link_body(p.mass, p.length), X_BM);
      parent = &links[a][i];
      const MobilizedBody::Pin& pin = links[a][i];
      joints[i] = {to_frame(pin.getDefaultInboardFrame()),
                   to_frame(pin.getDefaultOutboardFrame()).inverse(), limits[i]};
    }
    // Each finger slides along the hand's y axis, centred on the grasp point.
    for (int f = 0; f < 2; ++f) {
      const Transform X_PF(Rotation(SimTK::Pi / 2, SimTK::ZAxis), SimTK::Vec3(spec.hand, 0, 0));
      fingers[a][f] =
          MobilizedBody::Slider(*parent, X_PF, link_body(0.1, spec.finger_length), Transform());
    }
    Frame3 tool;
    tool.p = {spec.hand, 0, 0};
    chains[a] = ArmChain(joints, tool);
  }

  void set_pose(const Pose2& b, Arm arm, const JointVector& q) {
    base.setQ(state, SimTK::Vec3(b.theta, b.x, b.y));
    const int a = static_cast<int>(arm);
    for (int i = 0; i < kArmJoints; ++i) links[a][i].setOneQ(state, 0, q[i]);
  }
};

RobotKinematics::RobotKinematics(const RobotSpec& spec) : model_(std::make_unique<Model>(spec)) {}
RobotKinematics::~RobotKinematics() = default;

const RobotSpec& RobotKinematics::spec() const { return model_->spec; }

const ArmChain& RobotKinematics::chain(Arm arm) const {
  return model_->chains[static_cast<int>(arm)];
}

ChainFrames RobotKinematics::arm_frames(const Pose2& base, Arm arm, const JointVector& q) {
  Model& m = *model_;
  m.set_pose(base, arm, q);
  m.system.realize(m.state, SimTK::Stage::Position);
  ChainFrames out;
  const int a = static_cast<int>(arm);
  for (int i = 0; i < kArmJoints; ++i) out[i] = to_frame(m.links[a][i].getBodyTransform(m.state));
  const Transform& X_G6 = m.links[a][kArmJoints - 1].getBodyTransform(m.state);
  out[kArmJoints] = to_frame(X_G6);
  const SimTK::Vec3 tool = X_G6 * SimTK::Vec3(m.spec.hand, 0, 0);
  for (int i = 0; i < 3; ++i) out[kArmJoints].p[i] = tool[i];
  return out;
}

Frame3 RobotKinematics::base_frame(const Pose2& base) {
  Model& m = *model_;
  m.base.setQ(m.state, SimTK::Vec3(base.theta, base.x, base.y));
  m.system.realize(m.state, SimTK::Stage::Position);
  return to_frame(m.base.getBodyTransform(m.state));
}

std::array<Frame3, 2> RobotKinematics::finger_frames(const Pose2& base, Arm arm,
                                                     const JointVector& q, double opening) {
  Model& m = *model_;
  m.set_pose(base, arm, q);
  const int a = static_cast<int>(arm);
  m.fingers[a][0].setOneQ(m.state, 0, opening / 2);
  m.fingers[a][1].setOneQ(m.state, 0, -opening / 2);
  m.system.realize(m.state, SimTK::Stage::Position);
  return {to_frame(m.fingers[a][0].getBodyTransform(m.state)),
          to_frame(m.fingers[a][1].getBodyTransform(m.state))};
}

}  // namespace arplan::sim
