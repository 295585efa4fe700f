// Drawing and PNG output. Polygons are filled by testing pixel centres against the edges, which
// is plenty for the few dozen shapes in a map and keeps the rasteriser short.
#include "sim/raster_image.hpp"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "sim/bitmap_font.hpp"

namespace arplan::sim {

RasterImage::RasterImage(int width, int height, Rgb background)
    : w_(std::max(1, width)),
      h_(std::max(1, height)),
      px_(static_cast<size_t>(w_) * h_, background) {}

void RasterImage::blend(int x, int y, Rgb c, double a) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  Rgb& p = px_[static_cast<size_t>(y) * w_ + x];
  auto mix = [a](uint8_t under, uint8_t over) {
    return static_cast<uint8_t>(std::lround(under + a * (over - under)));
  };
  p = {mix(p.r, c.r), mix(p.g, c.g), mix(p.b, c.b)};
}

void RasterImage::fill_rect(int x0, int y0, int x1, int y1, Rgb c, double a) {
  for (int y = std::max(0, y0); y < std::min(h_, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(w_, x1); ++x) blend(x, y, c, a);
  }
}

void RasterImage::fill_polygon(const std::vector<PixelPoint>& p, Rgb c, double a) {
  if (p.size() < 3) return;
  double x0 = p[0].x, x1 = p[0].x, y0 = p[0].y, y1 = p[0].y;
  for (const PixelPoint& q : p) {
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  }
  for (int y = std::max(0, static_cast<int>(y0)); y <= std::min(h_ - 1, static_cast<int>(y1));
       ++y) {
    for (int x = std::max(0, static_cast<int>(x0)); x <= std::min(w_ - 1, static_cast<int>(x1));
         ++x) {
      const double px = x + 0.5, py = y + 0.5;
      bool pos = false, neg = false;
      for (size_t i = 0; i < p.size(); ++i) {
        const PixelPoint& u = p[i];
        const PixelPoint& v = p[(i + 1) % p.size()];
        const double cross = (v.x - u.x) * (py - u.y) - (v.y - u.y) * (px - u.x);
        pos |= cross > 0;
        neg |= cross < 0;
      }
      if (!(pos && neg)) blend(x, y, c, a);
    }
  }
}

void RasterImage::fill_circle(double cx, double cy, double r, Rgb c, double a) {
  for (int y = static_cast<int>(cy - r) - 1; y <= static_cast<int>(cy + r) + 1; ++y) {
    for (int x = static_cast<int>(cx - r) - 1; x <= static_cast<int>(cx + r) + 1; ++x) {
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r) blend(x, y, c, a);
    }
  }
}

void RasterImage::line(double x0, double y0, double x1, double y1, Rgb c, double thickness) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2)));
  const double r = std::max(0.5, thickness / 2);
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
    if (thickness <= 1.0) {
      blend(static_cast<int>(x), static_cast<int>(y), c);
    } else {
      fill_circle(x, y, r, c);
    }
  }
}

void RasterImage::outline_polygon(const std::vector<PixelPoint>& p, Rgb c, double thickness) {
  for (size_t i = 0; i < p.size(); ++i) {
    const PixelPoint& u = p[i];
    const PixelPoint& v = p[(i + 1) % p.size()];
    line(u.x, u.y, v.x, v.y, c, thickness);
  }
}

int RasterImage::text_width(const std::string& s, int scale) {
  return static_cast<int>(s.size()) * kGlyphAdvance * scale;
}

int RasterImage::text(int x, int y, const std::string& s, Rgb c, int scale) {
  int at = x;
  for (char ch : s) {
    const auto& g = glyph(ch);
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int col = 0; col < kGlyphWidth; ++col) {
        if (g[row] & (0x10 >> col)) {
          fill_rect(at + col * scale, y + row * scale, at + (col + 1) * scale,
                    y + (row + 1) * scale, c);
        }
      }
    }
    at += kGlyphAdvance * scale;
  }
  return at - x;
}

namespace {

std::string temporary_beside(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

// libpng reports failures by longjmp, so this frame holds nothing with a destructor and changes
// no local after setjmp.
bool encode_png(FILE* f, int w, int h, const Rgb* px) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < h; ++y) {
    png_write_row(png, reinterpret_cast<png_const_bytep>(px + static_cast<size_t>(y) * w));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool RasterImage::write_png(const std::string& path, std::string& error) const {
  const std::string tmp = temporary_beside(path);
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    error = "cannot write " + path;
    return false;
  }
  const bool encoded = encode_png(f, w_, h_, px_.data());
  const bool closed = std::fclose(f) == 0;
  if (!encoded || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}

bool write_file_atomically(const std::string& path, const std::string& content,
                           std::string& error) {
  const std::string tmp = temporary_beside(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      error = "cannot write " + path;
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace arplan::sim
