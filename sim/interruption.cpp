// A cut-short action changes only what it moved, so actions of other modules that ran in the
// same stretch of plan time (the arms while the base drives) keep their effects.
#include "sim/interruption.hpp"

#include <algorithm>
#include <cmath>

namespace arplan::sim {

namespace {

bool same(const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

bool same(const ArmState& a, const ArmState& b) { return a.q == b.q && a.holding == b.holding; }

bool same(const CupState& a, const CupState& b) {
  return a.on == b.on && a.held_by == b.held_by && a.position.x == b.position.x &&
         a.position.y == b.position.y && a.position.z == b.position.z;
}

// The base turns the short way round, as navigation charges it.
Pose2 between(const Pose2& a, const Pose2& b, double f) {
  if (f >= 1) return b;
  const double theta = a.theta + f * wrap_angle(b.theta - a.theta);
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
          std::abs(theta) > kPi ? wrap_angle(theta) : theta};
}

JointVector between(const JointVector& a, const JointVector& b, double f) {
  if (f >= 1) return b;
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = a[i] + f * (b[i] - a[i]);
  return q;
}

Eigen::Vector3d gripper(const SimWorld& w, const WorldState& s, Arm arm) {
  return (planar_frame(s.robot) * w.kinematics().chain(arm).tool(s.arms[static_cast<int>(arm)].q))
      .p;
}

}  // namespace

WorldState state_at(const SimWorld& w, const std::vector<Keyframe>& frames, double t,
                    bool through) {
  if (frames.empty()) return w.state();
  auto reached = [&](const Keyframe& k) { return through ? k.time <= t : k.time < t; };
  size_t k = 0;
  while (k + 1 < frames.size() && reached(frames[k + 1])) ++k;
  if (k + 1 >= frames.size()) return frames.back().state;
  const Keyframe &a = frames[k], &b = frames[k + 1];
  const double span = b.time - a.time;
  const double f = span > 0 ? std::clamp((t - a.time) / span, 0.0, 1.0) : 1.0;
  WorldState s = a.state;
  s.robot = between(a.state.robot, b.state.robot, f);
  // Part-way through a motion the robot knows where it is; errors come with arrival.
  if (f >= 1) {
    s.belief = b.state.belief;
  } else if (!same(s.robot, a.state.robot)) {
    s.belief = {s.robot};
  }
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const int i = static_cast<int>(arm);
    s.arms[i].q = between(a.state.arms[i].q, b.state.arms[i].q, f);
    if (s.arms[i].q == a.state.arms[i].q) continue;
    for (CupState& c : s.cups) {
      if (c.held_by != arm) continue;
      const Eigen::Vector3d g = gripper(w, s, arm);  // a carried cup moves with its gripper
      c.position = {g.x(), g.y(), g.z() - c.height / 2};
    }
  }
  return s;
}

ActionRecording::ActionRecording(SimWorld& w) : world_(w) { world_.note_keyframes(&frames_); }

ActionRecording::~ActionRecording() {
  if (noting_) world_.note_keyframes(nullptr);
}

void ActionRecording::finish() {
  frames_.push_back({world_.now(), world_.state()});
  world_.note_keyframes(nullptr);
  noting_ = false;
}

void ActionRecording::cut_short(double t, const std::vector<SimEvent>& replayed,
                                const Actor& actor) {
  SimWorld& w = world_;
  WorldState now = w.state();
  if (!frames_.empty()) {
    const bool through = !replayed.empty() && replayed.back().time >= t;
    const WorldState then = state_at(w, frames_, t, through);
    const WorldState& first = frames_.front().state;
    auto changed = [&](auto part) {
      return std::any_of(frames_.begin(), frames_.end(),
                         [&](const Keyframe& k) { return !same(part(k.state), part(first)); });
    };
    if (changed([](const WorldState& s) -> const Pose2& { return s.robot; })) {
      now.robot = then.robot;
      now.belief = then.belief;
    }
    for (size_t i = 0; i < now.arms.size(); ++i) {
      if (changed([i](const WorldState& s) -> const ArmState& { return s.arms[i]; }))
        now.arms[i] = then.arms[i];
    }
    for (size_t i = 0; i < now.cups.size(); ++i) {
      if (changed([i](const WorldState& s) -> const CupState& { return s.cups[i]; }))
        now.cups[i] = then.cups[i];
    }
  }
  w.restore(now, t);

  Pose2 reported = frames_.empty() ? w.robot_pose() : frames_.front().state.robot;
  for (const SimEvent& e : replayed) {
    if (e.kind == EventKind::LocationChanged) reported = e.pose;
  }
  if (!same(reported, w.robot_pose())) {
    SimEvent e;
    e.kind = EventKind::LocationChanged;
    e.subject = "robot";
    e.pose = w.robot_pose();
    w.emit(e);
  }
  SimEvent e;
  e.kind = EventKind::ActionInterrupted;
  e.subject = actor.arm ? std::string(arm_name(*actor.arm)) + "-arm" : "robot";
  e.other = actor.object;
  e.pose = w.robot_pose();
  if (actor.arm) {
    const Eigen::Vector3d g = gripper(w, w.state(), *actor.arm);
    e.position = {g.x(), g.y(), g.z()};
  }
  w.emit(e);
}

}  // namespace arplan::sim
