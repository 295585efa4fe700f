// How far navigation really lands from its goal, and how far the robot's belief about its pose
// is from the truth: every size in one place. Each navigation that arrives draws both errors
// from the world's seeded random source.
//
// Arrival (odometry and settling): the true base lands at the goal plus a Gaussian error whose
// standard deviation grows with the motion that led there,
//   sigma_xy    = sqrt(settle_xy^2    + (xy_per_metre * d)^2    + (xy_per_radian * phi)^2)
//   sigma_theta = sqrt(settle_theta^2 + (theta_per_metre * d)^2 + (theta_per_radian * phi)^2)
// per axis, d being the metres driven and phi the radians turned on the way. The base stops short
// of an obstacle that the error would push it into.
//
// Localisation (AMCL-like): the belief is the true pose plus a Gaussian error with standard
// deviations along and across the robot's heading and in heading; its covariance, rotated into
// the world, is what the robot reports with the belief.
#pragma once

namespace arplan::sim {

struct NavigationNoise {
  double settle_xy = 0.01;             // m, where the controller stops around the goal
  double settle_theta = 0.01;          // rad
  double xy_per_metre = 0.01;          // m of drift per metre driven
  double xy_per_radian = 0.005;        // m of drift per radian turned
  double theta_per_metre = 0.01;       // rad of heading drift per metre driven
  double theta_per_radian = 0.01;      // rad of heading drift per radian turned
  double localisation_along = 0.015;   // m, belief error along the heading
  double localisation_across = 0.010;  // m, belief error across the heading
  double localisation_theta = 0.010;   // rad, belief error in heading

  // No error at all: navigation lands on its goal and the belief is the truth.
  static NavigationNoise none() { return {0, 0, 0, 0, 0, 0, 0, 0, 0}; }
};

}  // namespace arplan::sim
