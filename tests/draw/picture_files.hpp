// Reading pictures back in tests (the drawing library's, the simulator's, the learning layer's):
// a temporary directory per test, PNG pixels through Cairo's own reader, and colour comparisons
// that allow for antialiasing.
#pragma once

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "draw/plot.hpp"

namespace arplan::draw::testing {

namespace fs = std::filesystem;

struct PictureDir {
  fs::path path;
  explicit PictureDir(const std::string& name) : path(fs::temp_directory_path() / name) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~PictureDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
};

struct Rgb {
  int r = 0, g = 0, b = 0;
};

class Png {
 public:
  explicit Png(const std::string& path) : s_(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(s_); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;
  bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  Rgb at(draw::Point p) const {
    cairo_surface_flush(s_);
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    const unsigned char* row =
        cairo_image_surface_get_data(s_) + y * cairo_image_surface_get_stride(s_);
    const uint32_t v = reinterpret_cast<const uint32_t*>(row)[x];
    return {static_cast<int>(v >> 16 & 255), static_cast<int>(v >> 8 & 255),
            static_cast<int>(v & 255)};
  }
  // Whether some pixel within `radius` of `p` has colour `c`, to `slack` levels in each channel
  // (more for thin or dashed lines, whose pixels are blended with what is under them).
  bool near(draw::Point p, draw::Colour c, int radius, int slack = 12) const {
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const draw::Point q{p.x + dx, p.y + dy};
        if (q.x < 0 || q.y < 0 || q.x >= width() || q.y >= height()) continue;
        const Rgb got = at(q);
        if (std::abs(got.r - c.r * 255) <= slack && std::abs(got.g - c.g * 255) <= slack &&
            std::abs(got.b - c.b * 255) <= slack) {
          return true;
        }
      }
    }
    return false;
  }

 private:
  cairo_surface_t* s_;
};

inline void expect_colour(Rgb got, draw::Colour want, const std::string& where, int slack = 3) {
  EXPECT_NEAR(got.r, want.r * 255, slack) << where;
  EXPECT_NEAR(got.g, want.g * 255, slack) << where;
  EXPECT_NEAR(got.b, want.b * 255, slack) << where;
}

// `c` with alpha `a` laid over `under`, as Cairo blends it.
inline draw::Colour over(draw::Colour c, double a, draw::Colour under = draw::colours::white) {
  return {c.r * a + under.r * (1 - a), c.g * a + under.g * (1 - a), c.b * a + under.b * (1 - a)};
}

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace arplan::draw::testing
