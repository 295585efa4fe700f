// Hand-built GSMs whose ARPLACEs are known analytically: the success region is a circle of
// radius `radius` whose centre sits at the cup position plus `offset` (edge frame), so the
// boundary moves one-to-one with the cup. Mode 0 shifts the circle in x, mode 1 in y.
#pragma once

#include <cmath>

#include "learning/gsm.hpp"

namespace arplan::learning::testing {

inline TableGeometry kitchen_table() {
  TableGeometry t;
  t.name = "kitchen-table";
  t.centre = {0, 0.4};  // the front edge on y = 0, as in the kitchen
  return t;
}

inline Gsm circle_gsm(double radius = 0.3, Eigen::Vector2d offset = {0, -0.6},
                      Arm arm = Arm::Left) {
  Gsm g;
  g.arm = arm;
  g.training_table = kitchen_table();
  g.mean.resize(2 * kBoundaryPoints);
  for (int i = 0; i < kBoundaryPoints; ++i) {
    const double a = 2 * M_PI * i / kBoundaryPoints;
    g.mean[i] = offset.x() + radius * std::cos(a);
    g.mean[kBoundaryPoints + i] = offset.y() + radius * std::sin(a);
  }
  const double unit = 1 / std::sqrt(double(kBoundaryPoints));
  g.modes = Eigen::MatrixXd::Zero(2 * kBoundaryPoints, 2);
  g.modes.col(0).head(kBoundaryPoints).setConstant(unit);
  g.modes.col(1).tail(kBoundaryPoints).setConstant(unit);
  g.weights = Eigen::MatrixXd::Zero(3, 2);
  g.weights(1, 0) = 1 / unit;  // b0 = tx / unit: the circle moves with tx
  g.weights(2, 1) = 1 / unit;  // b1 = ty / unit
  g.t_min = {-0.6, 0.05};
  g.t_max = {0.6, 0.6};
  g.stats.world = "synthetic";
  g.stats.position_set = "circle";
  g.stats.positions = 12;
  g.stats.episodes_per_position = 350;
  g.stats.seed = 7;
  g.stats.eigenvalues = {0.04, 0.03, 0.0};
  g.stats.mode_correlation = {0.99, 0.97};
  g.stats.notes = {"hand-built"};
  return g;
}

}  // namespace arplan::learning::testing
