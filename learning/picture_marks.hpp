// What every learning picture draws the same way: tables and cups to scale, a cup's position
// uncertainty as its 2-sigma ellipse, the robot's footprint with its heading, and one colour
// per training position. Kept apart so that a table looks alike on a map and on a boundary plot.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "draw/plot.hpp"
#include "learning/geometry.hpp"

namespace arplan::learning::pictures {

inline constexpr draw::Colour kInk{0.12, 0.12, 0.12}, kCupFill{1, 1, 1}, kEllipse{0.10, 0.20, 0.75},
    kRobot{0.12, 0.12, 0.12};
inline constexpr double kRobotRadius = 0.26;  // the B21r's base, metres

inline draw::Point point(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
std::vector<draw::Point> points(const std::vector<Eigen::Vector2d>& v);
// The points of a closed outline, the first repeated at the end, for a polyline.
std::vector<draw::Point> closed(const std::vector<Eigen::Vector2d>& v);
// printf into a string, for labels and notes (up to three numbers).
std::string format(const char* f, double a, double b = 0, double c = 0);

// The table's top, translucent by `alpha` so that a map under it stays visible.
void table(draw::Plot& plot, const TableGeometry& t, double alpha = 1.0);
void cup(draw::Plot& plot, const Eigen::Vector2d& at, double radius);
// The ellipse holding 2 standard deviations of a position Gaussian, dashed. DrawError for a
// covariance that is not symmetric positive semi-definite or not finite.
void two_sigma_ellipse(draw::Plot& plot, const Eigen::Vector2d& mean,
                       const Eigen::Matrix2d& covariance);
// The base's footprint outlined (so the cells under it stay visible) and its heading.
void robot(draw::Plot& plot, const Eigen::Vector2d& at, double heading,
           double radius = kRobotRadius);

// The colour of training position `i` of `n`: the series colours while they last, else a hue
// wheel, so that 12 positions get 12 colours.
draw::Colour position_colour(int i, int n);

// The range [lo, hi] of all `v`, widened by `margin` on each side; {-1, 1} when `v` is empty.
struct Extent {
  draw::Range x{-1, 1}, y{-1, 1};
};
Extent extent_of(const std::vector<Eigen::Vector2d>& v, double margin);

// An equal-aspect page showing x by y with the data `data_width` pixels across and the page
// exactly as tall as it needs; `draw` adds everything (the margins depend on the title, legend
// and notes, so a first page measures them). DrawError for a width out of 16 to 8000 pixels.
draw::Plot equal_aspect_page(draw::Range x, draw::Range y, double data_width,
                             const std::function<void(draw::Plot&)>& draw);

// The table as it lies in its own front edge's frame (learning/geometry.hpp), where the GSM's
// boundaries live: the edge along x through the origin, the top on y > 0.
TableGeometry in_edge_frame(const TableGeometry& t);

}  // namespace arplan::learning::pictures
