// Path following checks the exact base footprint every few centimetres, so a planner bug or an
// object that moved after the grid was built shows up as a collision event, not a silent pass.
// Each turn and each drive advances the clock before it sets the pose it ends in, so a
// cut-short navigation can be replayed part-way (interruption.hpp).
#include "sim/navigation.hpp"

#include <cmath>

#include "sim/nav_grid.hpp"

namespace arplan::sim {

namespace {

constexpr double kFollowStep = 0.05;  // m between footprint checks while driving

NavigationResult fail(SimWorld& w, NavigationResult r, Reason why, const std::string& by = "") {
  r.reason = why;
  r.blocked_by = by;
  r.reached = w.robot_pose();
  SimEvent e;
  e.kind = EventKind::NavigationFailed;
  e.subject = "robot";
  e.other = by;
  e.reason = why;
  e.pose = w.robot_pose();
  w.emit(e);
  return r;
}

void moved(SimWorld& w) {
  SimEvent e;
  e.kind = EventKind::LocationChanged;
  e.subject = "robot";
  e.pose = w.robot_pose();
  w.emit(e);
}

}  // namespace

NavPlan plan_path(SimWorld& w, const Pose2& goal) {
  NavPlan p;
  if (!finite(goal)) {
    p.reason = Reason::InvalidInput;
    return p;
  }
  const Pose2 start = w.robot_pose();
  return w.nav_grid().plan({start.x, start.y}, {goal.x, goal.y},
                           !w.base_collision(start).has_value(),
                           !w.base_collision(goal).has_value());
}

NavigationResult navigate(SimWorld& w, const Pose2& goal) {
  const TimeModel& tm = w.time_model();
  const double t0 = w.now();
  NavigationResult r;
  if (!finite(goal)) return fail(w, r, Reason::InvalidInput);
  if (!w.on_floor({goal.x, goal.y})) return fail(w, r, Reason::OutOfBounds);
  if (auto hit = w.base_collision(goal)) return fail(w, r, Reason::Blocked, w.scene().name(*hit));

  w.advance(tm.navigation_overhead);
  const NavPlan plan = plan_path(w, goal);
  r.path = plan.waypoints;
  if (plan.reason != Reason::None) {
    r.duration = w.now() - t0;
    return fail(w, r, plan.reason);
  }

  Pose2 at = w.robot_pose();
  for (size_t k = 1; k < plan.waypoints.size(); ++k) {
    const Vec2 to = plan.waypoints[k];
    const double len = distance({at.x, at.y}, to);
    if (len < 1e-6) continue;
    const double heading = std::atan2(to.y - at.y, to.x - at.x);
    w.advance(std::abs(wrap_angle(heading - at.theta)) / tm.turn_speed);
    at.theta = heading;
    w.place_robot(at);  // turned in place: the pose a cut-short turn starts its drive from
    const int steps = static_cast<int>(std::ceil(len / kFollowStep));
    for (int s = 1; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      const Pose2 next{at.x + f * (to.x - at.x), at.y + f * (to.y - at.y), heading};
      if (auto hit = w.base_collision(next)) {
        const Pose2 stop{at.x + (f - 1.0 / steps) * (to.x - at.x),
                         at.y + (f - 1.0 / steps) * (to.y - at.y), heading};
        w.advance((f - 1.0 / steps) * len / tm.forward_speed);
        w.place_robot(stop);
        SimEvent e;
        e.kind = EventKind::Collision;
        e.subject = "robot-base";
        e.other = w.scene().name(*hit);
        e.pose = stop;
        w.emit(e);
        r.duration = w.now() - t0;
        return fail(w, r, Reason::Collision, e.other);
      }
    }
    w.advance(len / tm.forward_speed);
    at = {to.x, to.y, heading};
    w.place_robot(at);
    moved(w);
  }
  w.advance(std::abs(wrap_angle(goal.theta - at.theta)) / tm.turn_speed);
  w.place_robot({goal.x, goal.y, goal.theta});
  moved(w);
  r.reached = w.robot_pose();
  r.duration = w.now() - t0;
  return r;
}

}  // namespace arplan::sim
