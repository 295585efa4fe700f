// Path following checks the exact base footprint every few centimetres, so a planner bug or an
// object that moved after the grid was built shows up as a collision event, not a silent pass.
// Each turn and each drive advances the clock before it sets the pose it ends in, so a
// cut-short navigation can be replayed part-way (interruption.hpp).
#include "sim/navigation.hpp"

#include <cmath>
#include <random>

#include "sim/nav_grid.hpp"

namespace arplan::sim {

namespace {

constexpr double kFollowStep = 0.05;   // m between footprint checks while driving
constexpr double kSettleStep = 0.005;  // m between footprint checks while settling
constexpr double kShortLeg = 0.5;      // m: legs shorter than this may be driven backwards

// Where the base really comes to rest near `goal` after driving `driven` metres and turning
// `turned` radians: the goal plus a drawn error, stopped short of anything the error would push
// the base into.
Pose2 settle(SimWorld& w, const Pose2& goal, double driven, double turned) {
  const ArrivalSpread sd = arrival_spread(w.navigation_noise(), driven, turned);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double ex = sd.xy * unit(w.navigation_rng());
  const double ey = sd.xy * unit(w.navigation_rng());
  const double et = sd.theta * unit(w.navigation_rng());
  const int steps = static_cast<int>(std::ceil(std::hypot(ex, ey) / kSettleStep));
  double f = 1;
  for (int s = 1; s <= steps; ++s) {
    if (w.base_collision({goal.x + ex * s / steps, goal.y + ey * s / steps, 0})) {
      f = static_cast<double>(s - 1) / steps;
      break;
    }
  }
  return {goal.x + f * ex, goal.y + f * ey, wrap_angle(goal.theta + et)};
}

// The robot's belief after arriving at `truth`: the truth plus a drawn localisation error, with
// the covariance that error is drawn from.
PoseBelief localise(SimWorld& w, const Pose2& truth) {
  const NavigationNoise& n = w.navigation_noise();
  std::normal_distribution<double> unit(0.0, 1.0);
  const double along = n.localisation_along * unit(w.navigation_rng());
  const double across = n.localisation_across * unit(w.navigation_rng());
  const double dtheta = n.localisation_theta * unit(w.navigation_rng());
  const double c = std::cos(truth.theta), s = std::sin(truth.theta);
  const double va = n.localisation_along * n.localisation_along;
  const double vc = n.localisation_across * n.localisation_across;
  PoseBelief b;
  b.pose = {truth.x + c * along - s * across, truth.y + s * along + c * across,
            wrap_angle(truth.theta + dtheta)};
  b.covariance = {c * c * va + s * s * vc, c * s * (va - vc), s * s * va + c * c * vc};
  b.theta_variance = n.localisation_theta * n.localisation_theta;
  return b;
}

NavigationResult fail(SimWorld& w, NavigationResult r, Reason why, const std::string& by = "") {
  r.reason = why;
  r.blocked_by = by;
  r.reached = w.robot_pose();
  r.belief = w.robot_belief();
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

ArrivalSpread arrival_spread(const NavigationNoise& n, double driven, double turned) {
  return {std::sqrt(n.settle_xy * n.settle_xy + std::pow(n.xy_per_metre * driven, 2) +
                    std::pow(n.xy_per_radian * turned, 2)),
          std::sqrt(n.settle_theta * n.settle_theta + std::pow(n.theta_per_metre * driven, 2) +
                    std::pow(n.theta_per_radian * turned, 2))};
}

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
  double driven = 0, turned = 0;
  for (size_t k = 1; k < plan.waypoints.size(); ++k) {
    const Vec2 to = plan.waypoints[k];
    const double len = distance({at.x, at.y}, to);
    if (len < 1e-6) continue;
    double heading = std::atan2(to.y - at.y, to.x - at.x);
    // A short leg is backed along when that turns less, as a differential drive shuffles.
    if (len < kShortLeg &&
        std::abs(wrap_angle(heading + kPi - at.theta)) < std::abs(wrap_angle(heading - at.theta)))
      heading = wrap_angle(heading + kPi);
    const double turn = std::abs(wrap_angle(heading - at.theta));
    w.advance(turn / tm.turn_speed);
    turned += turn;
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
    driven += len;
    at = {to.x, to.y, heading};
    w.place_robot(at);
    moved(w);
  }
  const double last_turn = std::abs(wrap_angle(goal.theta - at.theta));
  w.advance(last_turn / tm.turn_speed);
  turned += last_turn;
  w.place_robot(settle(w, goal, driven, turned));
  w.set_belief(localise(w, w.robot_pose()));
  moved(w);
  r.reached = w.robot_pose();
  r.belief = w.robot_belief();
  r.duration = w.now() - t0;
  r.driven = driven;
  r.turned = turned;
  return r;
}

}  // namespace arplan::sim
