// From an experience set to a GSM (the paper's Algorithm 1, lines 8-13): an SVM per training
// position, its decision boundary as a contour, 20 corresponding points per boundary, the PDM,
// and the map from the cup position to the mode weights. Keeps what pictures of it need.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "learning/experience.hpp"
#include "learning/gsm.hpp"
#include "learning/marching_squares.hpp"
#include "learning/point_distribution_model.hpp"
#include "learning/svm_classifier.hpp"

namespace arplan::learning {

struct GsmLearningOptions {
  std::string world, position_set, robot = "b21r";
  TableGeometry table;  // the training table: its height and edge make the GSM's frame
  SvmParameters svm;
  double grid_cell = 0.01;    // the decision value is sampled this finely for the contour
  double grid_margin = 0.05;  // beyond the episodes' base positions
  double test_fraction = 0.33;
  uint64_t split_seed = 1;  // which episodes are held out for the test error
  double energy = 0.95;     // the PDM keeps the fewest modes holding this share...
  // ...but no fewer than the task has parameters (the cup's x and y), or W could not express
  // both: in the kitchen, sliding along the edge alone holds 96 % of the energy, and a single
  // mode would make a deeper cup's boundary the same as a shallow one's.
  int min_modes = 2;
};

// One training position, in the table-edge frame.
struct PositionModel {
  int position = 0;
  Eigen::Vector2d cup{0, 0};
  std::vector<Eigen::Vector2d> robots;  // the episodes' base positions
  std::vector<bool> success;
  double test_error = 0, training_error = 0;
  int support_vectors = 0;
  int contours = 0;                      // closed success contours the SVM's boundary has
  Contour boundary;                      // the one kept
  std::vector<Eigen::Vector2d> points;   // kBoundaryPoints along it by arc length
  std::vector<Eigen::Vector2d> aligned;  // the same, in correspondence with the others
};

struct GsmLearning {
  Gsm gsm;
  PointDistributionModel pdm;
  std::vector<PositionModel> positions;
};

// Throws LearnError naming the position at fault: too few episodes, one class only, or no
// success region on the grid.
GsmLearning learn_gsm(const ExperienceSet& experience, const GsmLearningOptions& options);

}  // namespace arplan::learning
