// The perceive process module: detections of cups in the sensor's field of view as pose
// estimates with a covariance. The estimate is the true position plus seeded Gaussian noise
// whose spread grows with range, so belief comes only from here and never equals the truth.
// The cup is seen relative to the true base and put into the world through the believed base
// pose, so its estimate carries the robot's localisation error as a real robot's does (the
// covariance is the detector's alone).
#pragma once

#include <string>
#include <vector>

#include "sim/sim_world.hpp"

namespace arplan::sim {

struct Detection {
  std::string object;
  Vec3 position;              // estimated centre of the cup's base
  double covariance[3] = {};  // xx, xy, yy of the estimate, m²
  double range = 0;           // m from the sensor
};

struct PerceptionResult {
  Reason reason = Reason::None;  // NotVisible when nothing matched, UnknownObject for a bad name
  std::vector<Detection> detections;
  bool ok() const { return reason == Reason::None; }
};

// `query` names one cup, or is "cup" for every cup in view.
PerceptionResult perceive(SimWorld& world, const std::string& query);

// The covariance the sensor reports for an object at `range` seen along `bearing` (world rad).
void perception_covariance(const PerceptionModel& m, double range, double bearing, double out[3]);

}  // namespace arplan::sim
