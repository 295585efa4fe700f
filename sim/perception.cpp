// Noise is drawn along and across the line of sight (depth is the less certain direction for
// a camera) and then rotated into the world frame, so the reported covariance matches it.
#include "sim/perception.hpp"

#include <cmath>

namespace arplan::sim {

void perception_covariance(const PerceptionModel& m, double range, double bearing, double out[3]) {
  const double st = m.sigma_at_zero + m.sigma_per_metre * range;
  const double sr = m.radial_factor * st;
  const double c = std::cos(bearing), s = std::sin(bearing);
  out[0] = c * c * sr * sr + s * s * st * st;
  out[1] = c * s * (sr * sr - st * st);
  out[2] = s * s * sr * sr + c * c * st * st;
}

PerceptionResult perceive(SimWorld& w, const std::string& query) {
  PerceptionResult r;
  if (query != "cup" && !w.cup(query)) {
    r.reason = Reason::UnknownObject;
    return r;
  }
  w.advance(w.time_model().perceive);
  const PerceptionModel& m = w.perception_model();
  const Pose2 robot = w.robot_pose();
  const Pose2 belief = w.robot_belief().pose;
  std::normal_distribution<double> unit(0.0, 1.0);
  for (const CupState& c : w.cups()) {
    if (c.held_by || (query != "cup" && c.name != query)) continue;
    const double dx = c.position.x - robot.x, dy = c.position.y - robot.y;
    const double range = std::hypot(dx, dy);
    const double bearing = std::atan2(dy, dx);
    if (range > m.max_range || std::abs(wrap_angle(bearing - robot.theta)) > m.field_of_view / 2) {
      continue;
    }
    const double st = m.sigma_at_zero + m.sigma_per_metre * range;
    const double er = m.radial_factor * st * unit(w.rng()), et = st * unit(w.rng());
    const double cb = std::cos(bearing), sb = std::sin(bearing);
    Detection d;
    d.object = c.name;
    // Seen relative to the true base, reported in the world through the believed one.
    const Vec2 seen = to_world(belief, to_local(robot, {c.position.x + er * cb - et * sb,
                                                        c.position.y + er * sb + et * cb}));
    d.position = {seen.x, seen.y, c.position.z};
    d.range = range;
    perception_covariance(m, range, bearing, d.covariance);
    SimEvent e;
    e.kind = EventKind::ObjectPerceived;
    e.subject = c.name;
    e.position = d.position;
    for (int i = 0; i < 3; ++i) e.covariance[i] = d.covariance[i];
    w.emit(e);
    r.detections.push_back(d);
  }
  if (r.detections.empty()) r.reason = Reason::NotVisible;
  return r;
}

}  // namespace arplan::sim
