// Building a world's collision scene from its description, and keeping the truth (robot pose,
// cup positions, arm postures) consistent with that scene as the process modules change it.
#include "sim/sim_world.hpp"

#include <stdexcept>

#include "sim/nav_grid.hpp"

namespace arplan::sim {

namespace {

Box upright_box(const Pose2& pose, double sx, double sy, double sz) {
  Box b;
  b.pose = planar_frame(pose);
  b.pose.p.z() = sz / 2;
  b.size = {sx, sy, sz};
  return b;
}

}  // namespace

const char* reason_name(Reason r) {
  switch (r) {
    case Reason::None:
      return "none";
    case Reason::IkFailure:
      return "ik-failure";
    case Reason::Collision:
      return "collision";
    case Reason::MissedObject:
      return "missed-object";
    case Reason::Blocked:
      return "blocked";
    case Reason::NoPath:
      return "no-path";
    case Reason::OutOfBounds:
      return "out-of-bounds";
    case Reason::InvalidInput:
      return "invalid-input";
    case Reason::UnknownObject:
      return "unknown-object";
    case Reason::ArmBusy:
      return "arm-busy";
    case Reason::NotHolding:
      return "not-holding";
    case Reason::NoSupport:
      return "no-support";
    case Reason::NotVisible:
      return "not-visible";
  }
  return "unknown";
}

const char* event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::LocationChanged:
      return "location-changed";
    case EventKind::NavigationFailed:
      return "navigation-failed";
    case EventKind::Collision:
      return "collision";
    case EventKind::ObjectPerceived:
      return "object-perceived";
    case EventKind::GraspSucceeded:
      return "grasp-succeeded";
    case EventKind::GraspFailed:
      return "grasp-failed";
    case EventKind::ObjectLifted:
      return "object-lifted";
    case EventKind::ObjectPutDown:
      return "object-put-down";
    case EventKind::ActionInterrupted:
      return "action-interrupted";
  }
  return "unknown";
}

SimWorld::SimWorld(WorldSpec spec, uint64_t seed, RobotSpec robot, TimeModel time,
                   PerceptionModel perception, NavigationNoise navigation)
    : spec_(std::move(spec)),
      time_(time),
      perception_(perception),
      navigation_(navigation),
      kinematics_(robot) {
  if (auto faults = validate(spec_); !faults.empty()) {
    const WorldFault& f = faults.front();
    throw std::invalid_argument(f.message);
  }
  const Room& r = spec_.room;
  const double t = r.wall_thickness, h = r.wall_height;
  const double w = r.max.x - r.min.x, d = r.max.y - r.min.y;
  const double cx = 0.5 * (r.min.x + r.max.x), cy = 0.5 * (r.min.y + r.max.y);
  scene_.add_box("wall-south", ObjectClass::Wall,
                 upright_box({cx, r.min.y - t / 2, 0}, w + 2 * t, t, h));
  scene_.add_box("wall-north", ObjectClass::Wall,
                 upright_box({cx, r.max.y + t / 2, 0}, w + 2 * t, t, h));
  scene_.add_box("wall-west", ObjectClass::Wall, upright_box({r.min.x - t / 2, cy, 0}, t, d, h));
  scene_.add_box("wall-east", ObjectClass::Wall, upright_box({r.max.x + t / 2, cy, 0}, t, d, h));
  for (const Table& tb : spec_.tables) {
    scene_.add_box(tb.name, ObjectClass::Table,
                   upright_box(tb.pose, tb.length, tb.width, tb.height));
  }
  for (const Obstacle& o : spec_.obstacles) {
    scene_.add_box(o.name, ObjectClass::Obstacle,
                   upright_box(o.pose, o.size.x, o.size.y, o.size.z));
  }
  for (const Cup& c : spec_.cups) {
    const double z = *spec_.support_height(c.on);
    CupState s{c.name, c.on, {c.position.x, c.position.y, z}, c.radius, c.height, std::nullopt, -1};
    s.scene_id = scene_.add_cylinder(c.name, ObjectClass::Cup,
                                     {{c.position.x, c.position.y, z}, c.radius, c.height});
    cups_.push_back(s);
  }
  const RobotSpec& rs = kinematics_.spec();
  base_id_ = scene_.add_cylinder("robot-base", ObjectClass::RobotBase,
                                 {{0, 0, 0}, rs.base_radius, rs.base_height});
  reset(seed);
}

SimWorld::~SimWorld() = default;

void SimWorld::reset(uint64_t seed) {
  clock_ = 0;
  events_.clear();
  rng_.seed(seed);
  navigation_rng_.seed(seed ^ 0x6E61766967617465ull);  // "navigate"
  for (size_t i = 0; i < cups_.size(); ++i) {
    const Cup& c = spec_.cups[i];
    CupState& s = cups_[i];
    s.on = c.on;
    s.held_by.reset();
    s.position = {c.position.x, c.position.y, *spec_.support_height(c.on)};
    scene_.set_enabled(s.scene_id, true);
    scene_.move_cylinder(s.scene_id, {s.position.x, s.position.y, s.position.z});
  }
  for (Arm a : {Arm::Left, Arm::Right}) arm(a) = {home_posture(robot_spec(), a), ""};
  robot_ = spec_.robot_start;
  belief_ = {robot_};  // the start is given, as AMCL's initial pose
  scene_.move_cylinder(base_id_, {robot_.x, robot_.y, 0});
}

void SimWorld::restore(const WorldState& s, double time) {
  clock_ = time;
  robot_ = s.robot;
  belief_ = s.belief;
  scene_.move_cylinder(base_id_, {robot_.x, robot_.y, 0});
  arms_ = s.arms;
  cups_ = s.cups;
  for (const CupState& c : cups_) {
    scene_.move_cylinder(c.scene_id, {c.position.x, c.position.y, c.position.z});
    scene_.set_enabled(c.scene_id, !c.held_by);
  }
}

void SimWorld::emit(SimEvent e) {
  e.time = clock_;
  events_.push_back(std::move(e));
}

bool SimWorld::on_floor(Vec2 p) const {
  const Room& r = spec_.room;
  return p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y;
}

std::optional<int> SimWorld::base_collision(const Pose2& pose) const {
  const RobotSpec& rs = kinematics_.spec();
  return scene_.first_hit(Cylinder{{pose.x, pose.y, 0}, rs.base_radius, rs.base_height},
                          kBaseObstacles);
}

Reason SimWorld::place_robot(const Pose2& pose) {
  if (!finite(pose)) return Reason::InvalidInput;
  if (!on_floor({pose.x, pose.y})) return Reason::OutOfBounds;
  if (base_collision(pose)) return Reason::Blocked;
  robot_ = {pose.x, pose.y, wrap_angle(pose.theta)};
  belief_ = {robot_};
  scene_.move_cylinder(base_id_, {robot_.x, robot_.y, 0});
  return Reason::None;
}

CupState* SimWorld::cup(const std::string& name) {
  for (CupState& c : cups_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

Reason SimWorld::place_cup(const std::string& name, Vec2 p) {
  CupState* c = cup(name);
  if (!c) return Reason::UnknownObject;
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return Reason::InvalidInput;
  if (c->held_by) return Reason::ArmBusy;
  if (!spec_.on_support(c->on, p, c->radius)) return Reason::NoSupport;
  c->position = {p.x, p.y, *spec_.support_height(c->on)};
  scene_.move_cylinder(c->scene_id, {p.x, p.y, c->position.z});
  return Reason::None;
}

void SimWorld::carry(CupState& c, const Eigen::Vector3d& grasp_point) {
  c.position = {grasp_point.x(), grasp_point.y(), grasp_point.z() - c.height / 2};
}

const NavGrid& SimWorld::nav_grid() {
  if (!grid_) grid_ = std::make_unique<NavGrid>(NavGrid::build(*this));
  return *grid_;
}

}  // namespace arplan::sim
