// How a page is divided: the margins that the title, labels, colour bar and legend need, the
// data rectangle in pixels with the data range it shows, and round tick positions. Kept apart
// from the drawing so that Plot::to_pixel and the renderer agree by construction.
#pragma once

#include <string>
#include <vector>

#include "draw/plot.hpp"

namespace arplan::draw {

struct PageParts {
  int width = 0, height = 0;
  Range x, y;
  bool equal_aspect = false;
  bool title = false, x_label = false, y_label = false, axes = false, colour_bar = false;
  double side_panel = 0;  // pixels the legend and notes need right of the data (0: none)
};

struct Frame {
  double left = 0, top = 0, right = 0, bottom = 0;  // the data rectangle in page pixels
  Range x, y;                                       // the data shown in it
  double colour_bar_left = 0, side_panel_left = 0;

  double sx() const { return (right - left) / (x.hi - x.lo); }
  double sy() const { return (bottom - top) / (y.hi - y.lo); }
  Point px(Point p) const { return {left + (p.x - x.lo) * sx(), bottom - (p.y - y.lo) * sy()}; }
};

Frame layout_page(const PageParts& parts);

struct Ticks {
  std::vector<double> at;
  int decimals = 0;
};

// Multiples of 1, 2 or 5 times a power of ten inside `r`, about one per `spacing` pixels.
Ticks round_ticks(Range r, double pixels, double spacing = 70);
std::string tick_label(double v, int decimals);

}  // namespace arplan::draw
