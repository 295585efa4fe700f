// The learned classification boundaries of all training positions over one plot (the paper's
// Fig. 4), optionally with the experience behind them, and the 20 aligned points on each
// boundary (Fig. 5). Everything is in the GSM's frame, the table's front edge. The data are
// plain structs, so the picture needs nothing of the offline learning code.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "draw/plot.hpp"
#include "learning/geometry.hpp"

namespace arplan::learning {

// One simulated episode: the base position it grasped from, and whether the grasp succeeded.
struct ExperiencePoint {
  Eigen::Vector2d robot{0, 0};
  bool success = false;
};

// One training position: its cup, the SVM's success boundary as a closed contour (the last
// point joins the first), the boundary's points in correspondence with the other positions'
// (empty when not aligned yet), and its experience (empty when not to be drawn).
struct TrainingBoundary {
  Eigen::Vector2d cup{0, 0};
  std::vector<Eigen::Vector2d> contour;
  std::vector<Eigen::Vector2d> aligned;
  std::vector<ExperiencePoint> experience;
};

struct BoundaryPictureOptions {
  std::string title = "learned boundaries";
  // The training table in the same frame (pictures::in_edge_frame of the GSM's table).
  std::optional<TableGeometry> table;
  double cup_radius = 0.04;
  // Whose experience is drawn: nobody's, one position's, or everybody's.
  enum class Experience { None, One, All } experience = Experience::None;
  int experience_of = 0;  // the position, for Experience::One
  // The aligned points as markers, their first point boxed and corresponding points joined, as
  // in Fig. 5; then the contours are drawn thin.
  bool aligned_points = false;
  std::vector<int> only;  // the positions to draw (Fig. 5 shows 4 of 12); all when empty
  int data_width = 640;   // pixels across the data
};

// DrawError for no positions, a contour of fewer than 3 points, a position in `only` or
// `experience_of` out of range, or aligned points asked for where a position has none.
draw::Plot boundary_picture(const std::vector<TrainingBoundary>& positions,
                            const BoundaryPictureOptions& options = {});

}  // namespace arplan::learning
