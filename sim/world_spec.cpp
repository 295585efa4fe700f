// Lookup and validation of a world description. Validation is purely geometric on the 2-D
// footprints, so it needs neither the collision library nor the multibody model.
#include "sim/world_spec.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "sim/robot_spec.hpp"

namespace arplan::sim {

namespace {

struct Rect {
  Pose2 pose;
  double hx, hy;
};

bool inside(const Rect& r, Vec2 p, double margin) {
  const Vec2 l = to_local(r.pose, p);
  return std::abs(l.x) <= r.hx - margin && std::abs(l.y) <= r.hy - margin;
}

// Whether the rectangle's four corners lie on the room's floor.
bool within_room(const Room& room, const Rect& r) {
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const Vec2 c = to_world(r.pose, {sx * r.hx, sy * r.hy});
      if (c.x < room.min.x || c.x > room.max.x || c.y < room.min.y || c.y > room.max.y) {
        return false;
      }
    }
  }
  return true;
}

// Whether a disc of `radius` at `p` overlaps the rectangle.
bool overlaps(const Rect& r, Vec2 p, double radius) {
  const Vec2 l = to_local(r.pose, p);
  return std::hypot(std::max(0.0, std::abs(l.x) - r.hx), std::max(0.0, std::abs(l.y) - r.hy)) <
         radius;
}

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

const Table* WorldSpec::find_table(const std::string& n) const {
  for (const Table& t : tables) {
    if (t.name == n) return &t;
  }
  return nullptr;
}

const Cup* WorldSpec::find_cup(const std::string& n) const {
  for (const Cup& c : cups) {
    if (c.name == n) return &c;
  }
  return nullptr;
}

const Obstacle* WorldSpec::find_obstacle(const std::string& n) const {
  for (const Obstacle& o : obstacles) {
    if (o.name == n) return &o;
  }
  return nullptr;
}

std::optional<double> WorldSpec::support_height(const std::string& n) const {
  if (const Table* t = find_table(n)) return t->height;
  if (const Obstacle* o = find_obstacle(n); o && o->kind == ObstacleKind::Box) return o->size.z;
  return std::nullopt;
}

bool WorldSpec::on_support(const std::string& n, Vec2 p, double margin) const {
  if (const Table* t = find_table(n))
    return inside({t->pose, t->length / 2, t->width / 2}, p, margin);
  if (const Obstacle* o = find_obstacle(n); o && o->kind == ObstacleKind::Box) {
    return inside({o->pose, o->size.x / 2, o->size.y / 2}, p, margin);
  }
  return false;
}

std::vector<WorldFault> validate(const WorldSpec& w) {
  std::vector<WorldFault> faults;
  auto fault = [&](const std::string& object, std::string message) {
    faults.push_back({object, std::move(message)});
  };

  const Room& room = w.room;
  if (!finite(room.min) || !finite(room.max) || room.max.x - room.min.x < 1.0 ||
      room.max.y - room.min.y < 1.0) {
    fault("", "the room must be a finite floor at least 1 m across");
    return faults;
  }
  if (room.max.x - room.min.x > kMaxRoomSide || room.max.y - room.min.y > kMaxRoomSide) {
    fault("", "the room must be at most " + std::to_string(static_cast<int>(kMaxRoomSide)) +
                  " m on a side (the navigation grid maps its floor in 5 cm cells)");
    return faults;
  }
  if (!positive(room.wall_thickness) || !positive(room.wall_height)) {
    fault("", "walls need a positive thickness and height");
  }

  std::set<std::string> names;
  auto claim = [&](const std::string& n) {
    if (n.empty()) {
      fault(n, "every object needs a name");
    } else if (!names.insert(n).second) {
      fault(n, "the name '" + n + "' is used twice");
    }
  };

  for (const Table& t : w.tables) {
    claim(t.name);
    if (!finite(t.pose)) {
      fault(t.name, "table '" + t.name + "' has a non-finite pose");
    } else if (!positive(t.length) || !positive(t.width) || !positive(t.height)) {
      fault(t.name, "table '" + t.name + "' needs a positive length, width and height");
    } else if (!within_room(room, {t.pose, t.length / 2, t.width / 2})) {
      fault(t.name, "table '" + t.name + "' does not fit inside the room");
    }
  }
  for (const Obstacle& o : w.obstacles) {
    claim(o.name);
    if (!finite(o.pose)) {
      fault(o.name, "obstacle '" + o.name + "' has a non-finite pose");
    } else if (!positive(o.size.x) || !positive(o.size.y) || !positive(o.size.z)) {
      fault(o.name, "obstacle '" + o.name + "' needs a positive size");
    } else if (!within_room(room, {o.pose, o.size.x / 2, o.size.y / 2})) {
      fault(o.name, "obstacle '" + o.name + "' does not fit inside the room");
    }
  }
  for (const Cup& c : w.cups) {
    claim(c.name);
    if (!finite(c.position)) {
      fault(c.name, "cup '" + c.name + "' has a non-finite position");
    } else if (!positive(c.radius) || !positive(c.height)) {
      fault(c.name, "cup '" + c.name + "' needs a positive radius and height");
    } else if (!w.support_height(c.on)) {
      fault(c.name, "cup '" + c.name + "' stands on '" + c.on +
                        "', which is not a table or box in this world");
    } else if (!w.on_support(c.on, c.position, c.radius)) {
      fault(c.name, "cup '" + c.name + "' is off its support '" + c.on + "' at (" +
                        std::to_string(c.position.x) + ", " + std::to_string(c.position.y) + ")");
    }
  }
  for (size_t i = 0; i < w.cups.size(); ++i) {
    for (size_t j = i + 1; j < w.cups.size(); ++j) {
      const Cup &a = w.cups[i], &b = w.cups[j];
      if (a.on == b.on && distance(a.position, b.position) < a.radius + b.radius) {
        fault(b.name, "cup '" + b.name + "' overlaps cup '" + a.name + "'");
      }
    }
  }
  for (const CupPositionSet& s : w.cup_position_sets) {
    if (!w.support_height(s.on)) {
      fault(s.name, "cup positions '" + s.name + "' are on '" + s.on +
                        "', which is not a table or box in this world");
      continue;
    }
    for (const Vec2& p : s.positions) {
      if (!finite(p) || !w.on_support(s.on, p, 0.0)) {
        fault(s.name, "cup positions '" + s.name + "' include a point off '" + s.on + "'");
        break;
      }
    }
  }
  const Pose2& r = w.robot_start;
  if (!finite(r) || r.x < room.min.x || r.x > room.max.x || r.y < room.min.y || r.y > room.max.y) {
    fault("robot", "the robot's start pose is not on the room's floor");
  } else {
    // The base is a solid disc that cannot start inside a wall, a table or an obstacle.
    const double radius = RobotSpec{}.base_radius;
    const Vec2 p{r.x, r.y};
    std::string blocker;
    if (p.x - radius < room.min.x || p.x + radius > room.max.x || p.y - radius < room.min.y ||
        p.y + radius > room.max.y) {
      blocker = "a wall";
    }
    for (const Table& t : w.tables)
      if (blocker.empty() && overlaps({t.pose, t.length / 2, t.width / 2}, p, radius))
        blocker = "table '" + t.name + "'";
    for (const Obstacle& o : w.obstacles)
      if (blocker.empty() && overlaps({o.pose, o.size.x / 2, o.size.y / 2}, p, radius))
        blocker = "obstacle '" + o.name + "'";
    if (!blocker.empty())
      fault("robot", "the robot's base at its start pose (" + std::to_string(r.x) + ", " +
                         std::to_string(r.y) + ") would stand inside " + blocker);
  }
  return faults;
}

double heading_facing_table(const Table& t, Vec2 p) {
  const Vec2 l = to_local(t.pose, p);
  const double over_x = std::abs(l.x) - t.length / 2;
  const double over_y = std::abs(l.y) - t.width / 2;
  double local_heading;
  if (over_x > over_y) {
    local_heading = l.x > 0 ? kPi : 0.0;
  } else {
    local_heading = l.y > 0 ? -kPi / 2 : kPi / 2;
  }
  return wrap_angle(t.pose.theta + local_heading);
}

const Table* nearest_table(const WorldSpec& w, Vec2 p) {
  const Table* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Table& t : w.tables) {
    const Vec2 l = to_local(t.pose, p);
    const double dx = std::max(0.0, std::abs(l.x) - t.length / 2);
    const double dy = std::max(0.0, std::abs(l.y) - t.width / 2);
    const double d = std::hypot(dx, dy);
    if (d < best_d) {
      best_d = d;
      best = &t;
    }
  }
  return best;
}

}  // namespace arplan::sim
