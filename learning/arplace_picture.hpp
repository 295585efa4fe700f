// Pictures of ARPLACE maps, like the paper's Fig. 2 and Fig. 8: the map's probabilities on the
// red-to-green scale with its colour bar, the tables and cups drawn to scale, each cup's position
// uncertainty as its 2-sigma ellipse, and the best place marked with the robot's footprint and
// heading. Several maps (left arm, right arm, joint) go side by side sharing one colour bar.
// Save the result with `save(path)`: PNG or SVG by the extension.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "draw/plot.hpp"
#include "learning/geometry.hpp"
#include "learning/picture_marks.hpp"
#include "learning/probability_map.hpp"

namespace arplan::learning {

struct CupMark {
  Eigen::Vector2d position{0, 0};  // world frame
  double radius = 0.04;
  // The belief's covariance; drawn as its 2-sigma ellipse unless it is zero.
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  std::string label;  // e.g. "cup 1", written beside the cup when not empty
};

// What stands around the map, in the map's (world) frame.
struct MapScene {
  std::vector<TableGeometry> tables;
  std::vector<CupMark> cups;
};

struct MapPictureOptions {
  std::string title = "ARPLACE";
  bool mark_best = true;  // the robot's footprint and heading at the map's best cell
  double robot_radius = pictures::kRobotRadius;
  int data_width = 560;            // pixels across the map itself; its height follows
  double hide_below = 0.01;        // cells below this stay blank
  std::vector<std::string> notes;  // extra lines under the legend
  // Show only the part of the map round what matters, as the paper's Fig. 8 does: the cells at
  // or above `hide_below`, the cups and the robot at the best place, `fit_margin` metres
  // beyond them (within the map). Otherwise the whole map.
  bool fit = false;
  double fit_margin = 0.25;
};

// One map. DrawError for an empty map, a bad covariance or a page out of range.
draw::Plot arplace_picture(const ProbabilityMap& map, const MapScene& scene,
                           const MapPictureOptions& options = {});

struct MapPanel {
  const ProbabilityMap* map = nullptr;
  MapScene scene;
  std::string title;  // e.g. "left arm", "right arm", "both cups"
};

// The maps side by side, each with its own title and axes, all showing the same view (the union
// of the maps' extents) at one scale, the colour bar and the legend right of the last.
// `options.title` is unused; the rest applies to every panel. DrawError for no panels or a missing
// map.
draw::PlotRow arplace_panels(const std::vector<MapPanel>& panels,
                             const MapPictureOptions& options = {});

// ProbabilityMap's PNG export: the map as arplace_picture draws it, over `scene` (none by
// default), written whole or not at all. DrawError for a path not ending in ".png", one that
// cannot be written, or a map arplace_picture refuses.
void write_map_png(const ProbabilityMap& map, const std::string& path, const MapScene& scene = {},
                   const MapPictureOptions& options = {});

}  // namespace arplan::learning
