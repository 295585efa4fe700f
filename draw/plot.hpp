// Pictures and plots over Cairo: one Plot is one page with a data rectangle, its axes, and the
// marks drawn into it in data coordinates (metres for maps, anything for charts). It writes PNG
// or SVG, chosen by the file's extension, with text in a real font. The library depends on
// Cairo alone, so every layer from the simulator up draws with the same code.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace arplan::draw {

struct DrawError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Point {
  double x = 0, y = 0;
};

struct Range {
  double lo = 0, hi = 1;
};

struct Colour {
  double r = 0, g = 0, b = 0, a = 1;
};

namespace colours {
inline constexpr Colour black{0, 0, 0}, white{1, 1, 1}, grey{0.55, 0.55, 0.55},
    light_grey{0.85, 0.85, 0.85}, red{0.84, 0.15, 0.16}, green{0.17, 0.63, 0.17},
    blue{0.12, 0.47, 0.71}, orange{1.0, 0.5, 0.05}, purple{0.58, 0.40, 0.74},
    brown{0.55, 0.34, 0.29}, table_wood{0.80, 0.66, 0.47};
}  // namespace colours

// The colour of a probability or rate in [0, 1]: the paper's scale, red (0) through yellow to
// green (1). Values outside are clamped.
Colour probability_colour(double v);

// The n-th of a fixed cycle of distinguishable colours, for series and boundaries.
Colour series_colour(int n);

struct Stroke {
  Colour colour = colours::black;
  double width = 1.0;  // in pixels (points in SVG)
  bool dashed = false;
};

// Fill and outline of a closed shape; either may be absent.
struct Shape {
  bool filled = false;
  Colour fill = colours::grey;
  bool outlined = true;
  Stroke outline{};
};

enum class Marker { Dot, Cross, Plus, Square, Star };

// Where a text's anchor point lies on its baseline.
enum class Align { Left, Centre, Right };

// Cells of a regular grid: value(ix, iy) is the cell whose centre is origin + (ix, iy) * cell.
// Row-major from the lowest y, as the simulator's and the learning layer's maps store them.
struct GridView {
  Point origin;
  double cell = 1;
  int nx = 0, ny = 0;
  const float* values = nullptr;
};

struct LegendEntry {
  std::string label;
  Colour colour;
  bool line = true;  // a short line, else a filled swatch
};

class Plot {
 public:
  // A page of width x height pixels showing the data rectangle x by y. With `equal_aspect`
  // one metre is as long across as up, as a map needs; the data rectangle grows to fill. An
  // empty or non-finite range, or a page of no or absurd size, is a DrawError.
  Plot(int width, int height, Range x, Range y, bool equal_aspect = false);
  ~Plot();
  Plot(const Plot&) = delete;
  Plot& operator=(const Plot&) = delete;
  Plot(Plot&& other) noexcept;
  Plot& operator=(Plot&& other) noexcept;

  int width() const;
  int height() const;
  // With equal aspect, sets the page's height so that the data range fills the data rectangle
  // with no room to spare across (tall enough for the legend too); call it once the title,
  // labels, colour bar and legend are set.
  void fit_height();

  void title(const std::string& text);
  void x_label(const std::string& text);
  void y_label(const std::string& text);
  // Ticks and grid lines on both axes, at round numbers.
  void axes();

  // Each cell in the colour of its value; cells below `hide_below` are left blank.
  void heatmap(const GridView& grid, double hide_below = -1);
  // Each cell in its own colour, laid out as a GridView (row-major from the lowest y); a colour
  // with alpha 0 leaves its cell blank. For maps of categories rather than probabilities.
  void cells(Point origin, double cell, int nx, int ny, const std::vector<Colour>& colours);
  // The probability scale beside the data rectangle, 0 to 1, labelled.
  void colour_bar(const std::string& label);

  void polygon(const std::vector<Point>& corners, const Shape& shape);
  // A rectangle of `length` along its own x axis and `width` across, turned by `yaw` radians.
  void rectangle(Point centre, double yaw, double length, double width, const Shape& shape);
  void circle(Point centre, double radius, const Shape& shape);  // radius in data units
  void polyline(const std::vector<Point>& points, const Stroke& stroke);
  void markers(const std::vector<Point>& points, Marker marker, Colour colour, double size = 6);
  // An arrow from `from` to `to`, e.g. a robot's heading.
  void arrow(Point from, Point to, const Stroke& stroke);
  void horizontal_line(double y, const Stroke& stroke, const std::string& label = "");
  // Text anchored on its baseline (at its left end unless `align` says otherwise), in data
  // coordinates; `size` in pixels.
  void text(Point at, const std::string& text, double size = 11, Colour colour = colours::black,
            Align align = Align::Left);
  // Beside the data rectangle, right of the colour bar if there is one.
  void legend(const std::vector<LegendEntry>& entries);
  // A line of small text under the legend, e.g. how the picture was made.
  void note(const std::string& text);

  // Where a data point lands on the page, in pixels from the top-left corner, for the page as
  // laid out so far (a title, labels, a colour bar or a legend added later move it).
  Point to_pixel(Point data) const;

  // Writes the page to `path`: PNG for ".png", SVG for ".svg", anything else a DrawError. The
  // file appears whole or not at all (written beside it, then renamed).
  void save(const std::string& path) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace arplan::draw
