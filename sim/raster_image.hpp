// An RGB raster for the simulator's pictures, with the few drawing primitives the renderers
// need and a PNG writer (libpng) that writes to a temporary file and renames it, so a failed
// write never leaves a truncated picture behind.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace arplan::sim {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct PixelPoint {
  double x, y;
};

class RasterImage {
 public:
  RasterImage(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return w_; }
  int height() const { return h_; }
  Rgb at(int x, int y) const { return px_[static_cast<size_t>(y) * w_ + x]; }

  // `alpha` blends the colour over what is there (1 paints it opaque).
  void blend(int x, int y, Rgb c, double alpha = 1.0);
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c, double alpha = 1.0);
  void fill_polygon(const std::vector<PixelPoint>& convex, Rgb c, double alpha = 1.0);
  void fill_circle(double cx, double cy, double r, Rgb c, double alpha = 1.0);
  void line(double x0, double y0, double x1, double y1, Rgb c, double thickness = 1.0);
  void outline_polygon(const std::vector<PixelPoint>& closed, Rgb c, double thickness = 1.0);
  // Text in the built-in 5x7 font, `scale` pixels per font dot; returns the width drawn.
  int text(int x, int y, const std::string& s, Rgb c, int scale = 1);
  static int text_width(const std::string& s, int scale = 1);

  // False with a reason in `error` when the file cannot be written; the target is untouched.
  bool write_png(const std::string& path, std::string& error) const;

 private:
  int w_, h_;
  std::vector<Rgb> px_;
};

// Writes `content` to `path` through a temporary file in the same directory and a rename.
bool write_file_atomically(const std::string& path, const std::string& content, std::string& error);

}  // namespace arplan::sim
