// Arm motions are straight lines in joint space, sampled finely enough (0.08 rad) that no link
// tunnels through a table top between two collision checks. Each motion advances the clock
// before it sets the posture it ends in, so a cut-short action can be replayed part-way
// (interruption.hpp). A failed grasp retracts along the path it came, which was just checked,
// so the retreat is charged but not re-checked.
#include "sim/manipulation.hpp"

#include <algorithm>
#include <cmath>

namespace arplan::sim {

namespace {

constexpr double kJointStep = 0.08;       // rad between collision checks along an arm motion
constexpr double kPalmClearance = 0.045;  // the palm stops this far behind the grasp point

constexpr ClassMask kArmObstacles = mask_of(ObjectClass::Wall) | mask_of(ObjectClass::Table) |
                                    mask_of(ObjectClass::Obstacle) | mask_of(ObjectClass::Cup) |
                                    mask_of(ObjectClass::RobotBase);

// Closest distance between segments [p1, q1] and [p2, q2] (Ericson, Real-Time Collision
// Detection, 5.1.9), for arm-against-arm tests, which are not objects in the scene.
double segment_distance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                        const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a < 1e-12 && e < 1e-12) return r.norm();
  if (a < 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e < 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-12 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// An arm as capsules in the world, for arm-against-arm tests: upper arm, forearm, palm, each
// finger along its length, and the cup it carries standing upright between the fingers.
std::vector<Capsule> arm_envelope(SimWorld& w, Arm arm, const JointVector& q) {
  const RobotSpec& s = w.robot_spec();
  ChainFrames f;
  w.kinematics().chain(arm).forward(q, f);
  const Frame3 B = planar_frame(w.robot_pose());
  const Eigen::Vector3d shoulder = B * f[1].p, elbow = B * f[2].p, wrist = B * f[3].p;
  const Frame3 tool = B * f[kArmJoints];
  const Eigen::Vector3d along = tool.R.col(0), across = tool.R.col(1);
  const Eigen::Vector3d palm =
      tool.p - (s.finger_length / 2 + kPalmClearance + s.wrist_radius) * along;
  std::vector<Capsule> c{{shoulder, elbow, s.upper_arm_radius},
                         {elbow, wrist, s.forearm_radius},
                         {wrist, palm, s.wrist_radius}};
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector3d mid =
        tool.p + side * (s.finger_opening / 2 + s.finger_width / 2) * across;
    c.push_back({mid - s.finger_length / 2 * along, mid + s.finger_length / 2 * along,
                 s.finger_height / 2});
  }
  if (const std::string& held = w.arm(arm).holding; !held.empty()) {
    const CupState& cup = *w.cup(held);
    const Eigen::Vector3d base(cup.position.x, cup.position.y, cup.position.z);
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    c.push_back({base + cup.radius * up, base + std::max(cup.radius, cup.height - cup.radius) * up,
                 cup.radius});
  }
  return c;
}

// What `arm` touches in posture q, by name. The target cup may touch the hand and fingers (that
// is the grasp) but not the upper arm or forearm.
std::optional<std::string> arm_collision(SimWorld& w, Arm arm, const JointVector& q, int target) {
  const RobotSpec& s = w.robot_spec();
  ChainFrames f;
  w.kinematics().chain(arm).forward(q, f);
  const Frame3 B = planar_frame(w.robot_pose());
  const Eigen::Vector3d shoulder = B * f[1].p, elbow = B * f[2].p, wrist = B * f[3].p;
  const Frame3 tool = B * f[kArmJoints];
  const CollisionScene& scene = w.scene();
  std::optional<int> hit =
      scene.first_hit(Capsule{shoulder, elbow, s.upper_arm_radius}, kArmObstacles);
  if (!hit) hit = scene.first_hit(Capsule{elbow, wrist, s.forearm_radius}, kArmObstacles);
  const Eigen::Vector3d palm =
      tool.p - (s.finger_length / 2 + kPalmClearance + s.wrist_radius) * tool.R.col(0);
  if (!hit) hit = scene.first_hit(Capsule{wrist, palm, s.wrist_radius}, kArmObstacles, target);
  for (double side : {-1.0, 1.0}) {
    if (hit) break;
    Box finger;
    finger.pose = tool;
    finger.pose.p += side * (s.finger_opening / 2 + s.finger_width / 2) * tool.R.col(1);
    finger.size = {s.finger_length, s.finger_width, s.finger_height};
    hit = scene.first_hit(finger, kArmObstacles, target);
  }
  if (hit) return scene.name(*hit);
  const Arm other = arm == Arm::Left ? Arm::Right : Arm::Left;
  const auto mine = arm_envelope(w, arm, q), theirs = arm_envelope(w, other, w.arm(other).q);
  for (const Capsule& a : mine) {
    for (const Capsule& b : theirs) {
      if (segment_distance(a.a, a.b, b.a, b.b) < a.radius + b.radius) {
        return std::string(arm_name(other)) + "-arm";
      }
    }
  }
  return std::nullopt;
}

double joint_travel(const JointVector& a, const JointVector& b) {
  double m = 0;
  for (int i = 0; i < kArmJoints; ++i) m = std::max(m, std::abs(b[i] - a[i]));
  return m;
}

void carry_along(SimWorld& w, Arm arm) {
  const std::string& held = w.arm(arm).holding;
  if (held.empty()) return;
  const Frame3 tool = planar_frame(w.robot_pose()) * w.kinematics().chain(arm).tool(w.arm(arm).q);
  w.carry(*w.cup(held), tool.p);
}

// Drives `arm` to `to`, stopping short of the first collision. Charges the time either way.
std::optional<std::string> move_arm(SimWorld& w, Arm arm, const JointVector& to, int target) {
  const TimeModel& tm = w.time_model();
  const JointVector from = w.arm(arm).q;
  const double travel = joint_travel(from, to);
  const int steps = std::max(1, static_cast<int>(std::ceil(travel / kJointStep)));
  JointVector q = from;
  for (int s = 1; s <= steps; ++s) {
    JointVector next;
    const double f = static_cast<double>(s) / steps;
    for (int i = 0; i < kArmJoints; ++i) next[i] = from[i] + f * (to[i] - from[i]);
    if (auto hit = arm_collision(w, arm, next, target)) {
      w.advance(joint_travel(from, q) / tm.arm_joint_speed);
      w.arm(arm).q = q;
      carry_along(w, arm);
      SimEvent e;
      e.kind = EventKind::Collision;
      e.subject = std::string(arm_name(arm)) + "-arm";
      e.other = *hit;
      e.pose = w.robot_pose();
      w.emit(e);
      return hit;
    }
    q = next;
  }
  w.advance(travel / tm.arm_joint_speed);
  w.arm(arm).q = to;
  carry_along(w, arm);
  w.advance(tm.arm_settle);
  return std::nullopt;
}

void retract_home(SimWorld& w, Arm arm) {
  const JointVector home = home_posture(w.robot_spec(), arm);
  w.advance(joint_travel(w.arm(arm).q, home) / w.time_model().arm_joint_speed);
  w.arm(arm).q = home;
  carry_along(w, arm);
}

ManipulationResult finish(SimWorld& w, double t0, ManipulationResult r) {
  r.duration = w.now() - t0;
  return r;
}

ManipulationResult grasp_failed(SimWorld& w, double t0, Arm arm, const std::string& object,
                                Reason why, const std::string& hit = "") {
  SimEvent e;
  e.kind = EventKind::GraspFailed;
  e.subject = object;
  e.other = arm_name(arm);
  e.reason = why;
  e.pose = w.robot_pose();
  if (const CupState* cup = w.cup(object)) e.position = cup->position;
  w.emit(e);
  ManipulationResult r;
  r.reason = why;
  r.collided_with = hit;
  return finish(w, t0, r);
}

JointVector seed_towards(const SimWorld& w, Arm arm, const ArmChain& chain, const Frame3& target) {
  JointVector seed = home_posture(w.robot_spec(), arm);
  const Vec3 sh = shoulder_position(w.robot_spec(), arm);
  const double yaw = std::atan2(target.p.y() - sh.y, target.p.x() - sh.x);
  seed[0] = std::clamp(yaw, chain.joints()[0].limits.lo, chain.joints()[0].limits.hi);
  return seed;
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Frame3 grasp_frame(const RobotSpec& spec, Arm arm, const Eigen::Vector3d& grasp_point) {
  const Vec3 sh = shoulder_position(spec, arm);
  Eigen::Vector3d a(grasp_point.x() - sh.x, grasp_point.y() - sh.y, 0);
  a = a.norm() > 1e-9 ? a.normalized() : Eigen::Vector3d::UnitX();
  Frame3 f;
  f.R.col(0) = a;
  f.R.col(1) = Eigen::Vector3d::UnitZ().cross(a);
  f.R.col(2) = Eigen::Vector3d::UnitZ();
  f.p = grasp_point;
  return f;
}

ManipulationResult reach_and_grasp(SimWorld& w, Arm arm, const std::string& object,
                                   const Vec3& estimate) {
  const double t0 = w.now();
  ManipulationResult bad;
  CupState* cup = w.cup(object);
  if (!cup) {
    bad.reason = Reason::UnknownObject;
    return bad;
  }
  if (!finite(estimate)) {
    bad.reason = Reason::InvalidInput;
    return bad;
  }
  if (!w.arm(arm).holding.empty() || cup->held_by) {
    bad.reason = Reason::ArmBusy;
    return bad;
  }
  const RobotSpec& s = w.robot_spec();
  const ArmChain& chain = w.kinematics().chain(arm);
  // Planned in the base frame the robot believes in; the arm then acts from the true base.
  const Frame3 believed_base = planar_frame(w.robot_belief().pose);
  const Eigen::Vector3d believed(estimate.x, estimate.y, estimate.z + cup->height / 2);
  const Frame3 target = grasp_frame(s, arm, believed_base.inverse() * believed);
  Frame3 pre = target;
  pre.p -= s.pregrasp_distance * target.R.col(0);

  const IkResult ik_pre = chain.solve(pre, seed_towards(w, arm, chain, pre));
  if (!ik_pre.ok) return grasp_failed(w, t0, arm, object, Reason::IkFailure);
  const IkResult ik_grasp = chain.solve(target, ik_pre.q);
  if (!ik_grasp.ok) return grasp_failed(w, t0, arm, object, Reason::IkFailure);

  for (const JointVector& q : {ik_pre.q, ik_grasp.q}) {
    if (auto hit = move_arm(w, arm, q, cup->scene_id)) {
      retract_home(w, arm);
      return grasp_failed(w, t0, arm, object, Reason::Collision, *hit);
    }
  }
  w.advance(w.time_model().gripper_close);

  // Where the gripper really is differs from the plan by a little execution noise.
  Frame3 tool = planar_frame(w.robot_pose()) * chain.tool(w.arm(arm).q);
  std::normal_distribution<double> noise(0.0, s.execution_sigma);
  tool.p.x() += noise(w.rng());
  tool.p.y() += noise(w.rng());
  const Eigen::Vector3d truth(cup->position.x, cup->position.y, cup->position.z + cup->height / 2);
  const Eigen::Vector3d l = tool.R.transpose() * (truth - tool.p);
  const bool captured =
      std::abs(l.y()) <= s.finger_opening / 2 - cup->radius && std::abs(l.x()) <= s.capture_depth;
  if (!captured) {
    w.advance(w.time_model().gripper_open);
    retract_home(w, arm);
    return grasp_failed(w, t0, arm, object, Reason::MissedObject);
  }
  const Vec3 stood = cup->position;  // the grasp event records where the cup really was
  cup->held_by = arm;
  cup->on.clear();
  w.scene().set_enabled(cup->scene_id, false);
  w.arm(arm).holding = object;
  carry_along(w, arm);
  SimEvent e;
  e.kind = EventKind::GraspSucceeded;
  e.subject = object;
  e.other = arm_name(arm);
  e.pose = w.robot_pose();
  e.position = stood;
  w.emit(e);
  return finish(w, t0, {});
}

ManipulationResult lift(SimWorld& w, Arm arm) {
  const double t0 = w.now();
  ManipulationResult r;
  const std::string held = w.arm(arm).holding;
  if (held.empty()) {
    r.reason = Reason::NotHolding;
    return r;
  }
  const ArmChain& chain = w.kinematics().chain(arm);
  Frame3 target = chain.tool(w.arm(arm).q);
  target.p.z() += w.robot_spec().lift_height;
  const IkResult ik = chain.solve(target, w.arm(arm).q);
  if (!ik.ok) {
    r.reason = Reason::IkFailure;
    return finish(w, t0, r);
  }
  for (const JointVector& q : {ik.q, carry_posture(w.robot_spec(), arm)}) {
    if (auto hit = move_arm(w, arm, q, -1)) {
      r.reason = Reason::Collision;
      r.collided_with = *hit;
      return finish(w, t0, r);
    }
  }
  SimEvent e;
  e.kind = EventKind::ObjectLifted;
  e.subject = held;
  e.other = arm_name(arm);
  e.position = w.cup(held)->position;
  w.emit(e);
  return finish(w, t0, r);
}

ManipulationResult put_down(SimWorld& w, Arm arm, Vec2 place) {
  const double t0 = w.now();
  ManipulationResult r;
  const std::string held = w.arm(arm).holding;
  if (held.empty()) {
    r.reason = Reason::NotHolding;
    return r;
  }
  if (!std::isfinite(place.x) || !std::isfinite(place.y)) {
    r.reason = Reason::InvalidInput;
    return r;
  }
  CupState& cup = *w.cup(held);
  const Table* support = nullptr;
  for (const Table& t : w.spec().tables) {
    if (w.spec().on_support(t.name, place, cup.radius)) support = &t;
  }
  if (!support) {
    r.reason = Reason::NoSupport;
    return r;
  }
  const RobotSpec& s = w.robot_spec();
  const ArmChain& chain = w.kinematics().chain(arm);
  const Frame3 believed_base = planar_frame(w.robot_belief().pose);
  // Released a few millimetres above the top, so the cup's base clears it on the way down.
  const Eigen::Vector3d point(place.x, place.y, support->height + cup.height / 2 + 0.005);
  const Frame3 target = grasp_frame(s, arm, believed_base.inverse() * point);
  Frame3 above = target;
  above.p.z() += s.lift_height;
  const IkResult ik_above = chain.solve(above, w.arm(arm).q);
  const IkResult ik_place = ik_above.ok ? chain.solve(target, ik_above.q) : ik_above;
  if (!ik_place.ok) {
    r.reason = Reason::IkFailure;
    return finish(w, t0, r);
  }
  for (const JointVector& q : {ik_above.q, ik_place.q}) {
    if (auto hit = move_arm(w, arm, q, -1)) {
      r.reason = Reason::Collision;
      r.collided_with = *hit;
      return finish(w, t0, r);
    }
  }
  w.advance(w.time_model().gripper_open);
  cup.held_by.reset();
  cup.on = support->name;
  // The arm put the cup where the plan meant, but seen from the true base: it lands off
  // `place` by the robot's localisation error.
  const Eigen::Vector3d released = planar_frame(w.robot_pose()) * (believed_base.inverse() * point);
  cup.position = {released.x(), released.y(), support->height};
  w.scene().move_cylinder(cup.scene_id, {released.x(), released.y(), support->height});
  w.scene().set_enabled(cup.scene_id, true);
  w.arm(arm).holding.clear();
  SimEvent e;
  e.kind = EventKind::ObjectPutDown;
  e.subject = held;
  e.other = arm_name(arm);
  e.position = cup.position;
  w.emit(e);
  retract_home(w, arm);
  return finish(w, t0, r);
}

}  // namespace arplan::sim
