// The parameters of the simulated object detector: its field of view and how its noise grows
// with distance. The paper's localisation module reported a covariance with every estimate.
#pragma once

namespace arplan::sim {

struct PerceptionModel {
  double sensor_height = 1.2;      // m, camera on the robot's head
  double field_of_view = 1.05;     // rad, full horizontal angle (about 60 degrees)
  double max_range = 4.0;          // m
  double sigma_at_zero = 0.003;    // m, tangential standard deviation at the sensor
  double sigma_per_metre = 0.008;  // m of standard deviation added per metre of range
  double radial_factor = 1.5;      // depth is less certain than bearing
};

}  // namespace arplan::sim
