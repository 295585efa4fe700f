// A Plot records its marks and draws them only when saved, so that the layout (which depends on
// whether there is a title, a colour bar or a legend) is settled before anything is placed, and
// PNG and SVG come from the same drawing code.
#include "draw/plot.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>

#include "draw/page_layout.hpp"

namespace arplan::draw {

namespace {

constexpr const char* kFont = "DejaVu Sans";
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxPage = 16384;

using Mark = std::function<void(cairo_t*, const Frame&)>;

void set_colour(cairo_t* cr, Colour c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void set_stroke(cairo_t* cr, const Stroke& s) {
  set_colour(cr, s.colour);
  cairo_set_line_width(cr, s.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  if (s.dashed) {
    const double dash[] = {6 * std::max(1.0, s.width / 2), 4 * std::max(1.0, s.width / 2)};
    cairo_set_dash(cr, dash, 2, 0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

// Fills and outlines the current path as `shape` says, and clears it.
void finish_shape(cairo_t* cr, const Shape& shape) {
  if (shape.filled) {
    set_colour(cr, shape.fill);
    shape.outlined ? cairo_fill_preserve(cr) : cairo_fill(cr);
  }
  if (shape.outlined) {
    set_stroke(cr, shape.outline);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void set_font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

void show_text(cairo_t* cr, double x, double y, const std::string& s, Align align) {
  const double w = text_width(cr, s);
  cairo_move_to(cr, x - (align == Align::Centre ? w / 2 : align == Align::Right ? w : 0), y);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);
}

void check_point(Point p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    throw DrawError(std::string(what) + ": a point is not finite");
  }
}

void check_positive(double v, const char* what) {
  if (!(v > 0) || !std::isfinite(v)) {
    throw DrawError(std::string(what) + " must be positive and finite");
  }
}

void trace_polygon(cairo_t* cr, const Frame& f, const std::vector<Point>& corners) {
  for (const Point& c : corners) {
    const Point p = f.px(c);
    cairo_line_to(cr, p.x, p.y);
  }
  cairo_close_path(cr);
}

void draw_marker(cairo_t* cr, Point p, Marker m, Colour c, double size) {
  const double h = size / 2;
  set_colour(cr, c);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, std::max(1.5, size / 5));
  switch (m) {
    case Marker::Dot:
      cairo_arc(cr, p.x, p.y, h, 0, 2 * kPi);
      cairo_fill(cr);
      break;
    case Marker::Square:
      cairo_rectangle(cr, p.x - h, p.y - h, size, size);
      cairo_fill(cr);
      break;
    case Marker::Cross:
      cairo_move_to(cr, p.x - h, p.y - h);
      cairo_line_to(cr, p.x + h, p.y + h);
      cairo_move_to(cr, p.x - h, p.y + h);
      cairo_line_to(cr, p.x + h, p.y - h);
      cairo_stroke(cr);
      break;
    case Marker::Plus:
      cairo_move_to(cr, p.x - h, p.y);
      cairo_line_to(cr, p.x + h, p.y);
      cairo_move_to(cr, p.x, p.y - h);
      cairo_line_to(cr, p.x, p.y + h);
      cairo_stroke(cr);
      break;
    case Marker::Star:
      for (int i = 0; i < 10; ++i) {
        const double r = i % 2 == 0 ? h * 1.25 : h * 0.5;
        const double a = -kPi / 2 + i * kPi / 5;
        cairo_line_to(cr, p.x + r * std::cos(a), p.y + r * std::sin(a));
      }
      cairo_close_path(cr);
      cairo_fill(cr);
      break;
  }
}

std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

std::string temporary_beside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

struct Output {
  std::FILE* file;
  bool ok = true;
  int error = 0;  // the errno of the first write that failed (ENOSPC, EFBIG, EIO)
};

cairo_status_t write_to(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<Output*>(closure);
  if (std::fwrite(data, 1, length, out->file) != length) {
    if (out->ok) out->error = errno;
    out->ok = false;
    return CAIRO_STATUS_WRITE_ERROR;
  }
  return CAIRO_STATUS_SUCCESS;
}

using SurfacePtr = std::shared_ptr<cairo_surface_t>;

// Renders a page of w x h pixels with `render` and writes it to `path`: PNG or SVG by the
// extension, beside the target and renamed over it, so the file is whole or not there at all.
void write_page(const std::string& path, int w, int h,
                const std::function<void(cairo_t*)>& render) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".svg") {
    throw DrawError(path + ": cannot tell the picture's type from '" + ext +
                    "'; expected .png or .svg");
  }
  const std::string tmp = temporary_beside(path);
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) throw DrawError("cannot write " + path + ": " + std::strerror(errno));
  Output out{file};
  cairo_status_t status;
  if (ext == ".png") {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cairo_t* cr = cairo_create(s);
    render(cr);
    status = cairo_status(cr);
    cairo_destroy(cr);
    if (status == CAIRO_STATUS_SUCCESS)
      status = cairo_surface_write_to_png_stream(s, write_to, &out);
    cairo_surface_destroy(s);
  } else {
    cairo_surface_t* s = cairo_svg_surface_create_for_stream(write_to, &out, w, h);
    cairo_t* cr = cairo_create(s);
    render(cr);
    status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(s);
    cairo_surface_destroy(s);
  }
  // fclose flushes what stdio still buffers: a full disk may show only here.
  const bool flushed = std::fflush(file) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file) == 0;
  const int close_errno = errno;
  if (status != CAIRO_STATUS_SUCCESS || !out.ok || !flushed || !closed ||
      std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = !out.ok ? out.error : !flushed ? flush_errno : !closed ? close_errno : errno;
    const std::string why = status != CAIRO_STATUS_SUCCESS && status != CAIRO_STATUS_WRITE_ERROR
                                ? cairo_status_to_string(status)
                                : std::strerror(error);
    std::remove(tmp.c_str());
    throw DrawError("cannot write " + path + ": " + why);
  }
}

}  // namespace

struct Plot::Impl {
  PageParts parts;
  std::string title, x_label, y_label, colour_bar_label;
  std::vector<Mark> marks;
  std::vector<LegendEntry> legend;
  std::vector<std::string> notes;

  double side_panel_width() const;
  double side_panel_height() const {
    return (legend.empty() ? 0 : 22.0 * legend.size() + 14) + 16.0 * notes.size() + 8;
  }
  Frame frame() const {
    PageParts p = parts;
    p.side_panel = side_panel_width();
    return layout_page(p);
  }
  void render(cairo_t* cr) const;
  void render_axes(cairo_t* cr, const Frame& f, bool grid) const;
  void render_colour_bar(cairo_t* cr, const Frame& f) const;
  void render_legend(cairo_t* cr, const Frame& f) const;
};

double Plot::Impl::side_panel_width() const {
  if (legend.empty() && notes.empty()) return 0;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(s);
  double w = 0;
  set_font(cr, 12);
  for (const LegendEntry& e : legend) w = std::max(w, 30 + text_width(cr, e.label));
  set_font(cr, 11);
  for (const std::string& n : notes) w = std::max(w, text_width(cr, n));
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return std::ceil(w) + 4;
}

void Plot::Impl::render_axes(cairo_t* cr, const Frame& f, bool grid) const {
  const Ticks tx = round_ticks(f.x, f.right - f.left);
  const Ticks ty = round_ticks(f.y, f.bottom - f.top, 55);
  if (grid) {
    set_stroke(cr, {colours::light_grey, 1});
    for (double x : tx.at) {
      const double px = std::round(f.px({x, 0}).x) + 0.5;
      cairo_move_to(cr, px, f.top);
      cairo_line_to(cr, px, f.bottom);
    }
    for (double y : ty.at) {
      const double py = std::round(f.px({0, y}).y) + 0.5;
      cairo_move_to(cr, f.left, py);
      cairo_line_to(cr, f.right, py);
    }
    cairo_stroke(cr);
    return;
  }
  set_stroke(cr, {colours::black, 1});
  set_font(cr, 11);
  for (double x : tx.at) {
    const double px = std::round(f.px({x, 0}).x) + 0.5;
    cairo_move_to(cr, px, f.bottom);
    cairo_line_to(cr, px, f.bottom + 5);
    cairo_stroke(cr);
    show_text(cr, px, f.bottom + 18, tick_label(x, tx.decimals), Align::Centre);
  }
  for (double y : ty.at) {
    const double py = std::round(f.px({0, y}).y) + 0.5;
    cairo_move_to(cr, f.left - 5, py);
    cairo_line_to(cr, f.left, py);
    cairo_stroke(cr);
    show_text(cr, f.left - 8, py + 4, tick_label(y, ty.decimals), Align::Right);
  }
}

void Plot::Impl::render_colour_bar(cairo_t* cr, const Frame& f) const {
  const double x = f.colour_bar_left, w = 16, top = f.top, bottom = f.bottom;
  cairo_pattern_t* g = cairo_pattern_create_linear(0, bottom, 0, top);
  for (int i = 0; i <= 40; ++i) {
    const Colour c = probability_colour(i / 40.0);
    cairo_pattern_add_color_stop_rgb(g, i / 40.0, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, x, top, w, bottom - top);
  cairo_set_source(cr, g);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(g);
  set_stroke(cr, {colours::black, 1});
  cairo_stroke(cr);
  set_font(cr, 11);
  for (int i = 0; i <= 5; ++i) {
    const double y = bottom - (bottom - top) * i / 5.0;
    cairo_move_to(cr, x + w, y);
    cairo_line_to(cr, x + w + 4, y);
    cairo_stroke(cr);
    show_text(cr, x + w + 7, y + 4, tick_label(i / 5.0, 1), Align::Left);
  }
  if (!colour_bar_label.empty()) {
    cairo_save(cr);
    cairo_translate(cr, x + w + 44, (top + bottom) / 2);
    cairo_rotate(cr, -kPi / 2);
    set_colour(cr, colours::black);
    show_text(cr, 0, 0, colour_bar_label, Align::Centre);
    cairo_restore(cr);
  }
}

void Plot::Impl::render_legend(cairo_t* cr, const Frame& f) const {
  const double x = f.side_panel_left;
  double y = f.top + 4;
  set_font(cr, 12);
  for (const LegendEntry& e : legend) {
    if (e.line) {
      set_stroke(cr, {e.colour, 3});
      cairo_move_to(cr, x, y + 7);
      cairo_line_to(cr, x + 22, y + 7);
      cairo_stroke(cr);
    } else {
      cairo_rectangle(cr, x + 4.5, y + 0.5, 14, 14);
      finish_shape(cr, {true, e.colour, true, {colours::black, 1}});
    }
    set_colour(cr, colours::black);
    show_text(cr, x + 30, y + 12, e.label, Align::Left);
    y += 22;
  }
  y += legend.empty() ? 8 : 14;
  set_font(cr, 11);
  set_colour(cr, {0.25, 0.25, 0.25});
  for (const std::string& n : notes) {
    show_text(cr, x, y, n, Align::Left);
    y += 16;
  }
}

void Plot::Impl::render(cairo_t* cr) const {
  const Frame f = frame();
  set_colour(cr, colours::white);
  cairo_paint(cr);
  if (parts.axes) render_axes(cr, f, true);
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
  cairo_clip(cr);
  for (const Mark& m : marks) {
    cairo_save(cr);
    m(cr, f);
    cairo_restore(cr);
  }
  cairo_restore(cr);
  cairo_rectangle(cr, std::round(f.left) + 0.5, std::round(f.top) + 0.5,
                  std::round(f.right - f.left), std::round(f.bottom - f.top));
  set_stroke(cr, {colours::black, 1});
  cairo_stroke(cr);
  if (parts.axes) render_axes(cr, f, false);
  set_colour(cr, colours::black);
  if (!title.empty()) {
    set_font(cr, 15, true);
    show_text(cr, (f.left + f.right) / 2, 25, title, Align::Centre);
  }
  set_font(cr, 12);
  if (!x_label.empty()) {
    show_text(cr, (f.left + f.right) / 2, parts.height - 10, x_label, Align::Centre);
  }
  if (!y_label.empty()) {
    cairo_save(cr);
    cairo_translate(cr, 20, (f.top + f.bottom) / 2);
    cairo_rotate(cr, -kPi / 2);
    show_text(cr, 0, 0, y_label, Align::Centre);
    cairo_restore(cr);
  }
  if (parts.colour_bar) render_colour_bar(cr, f);
  render_legend(cr, f);
}

Plot::Plot(int width, int height, Range x, Range y, bool equal_aspect) {
  if (width < 16 || height < 16 || width > kMaxPage || height > kMaxPage) {
    throw DrawError("a page must be 16 to " + std::to_string(kMaxPage) + " pixels each way, not " +
                    std::to_string(width) + " x " + std::to_string(height));
  }
  for (const Range& r : {x, y}) {
    if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || !(r.hi > r.lo)) {
      throw DrawError("a plot's data range must be finite with hi above lo");
    }
  }
  impl_ = new Impl;
  impl_->parts.width = width;
  impl_->parts.height = height;
  impl_->parts.x = x;
  impl_->parts.y = y;
  impl_->parts.equal_aspect = equal_aspect;
}

Plot::~Plot() { delete impl_; }

Plot::Plot(Plot&& other) noexcept : impl_(other.impl_) { other.impl_ = nullptr; }

Plot& Plot::operator=(Plot&& other) noexcept {
  std::swap(impl_, other.impl_);
  return *this;
}

int Plot::width() const { return impl_->parts.width; }
int Plot::height() const { return impl_->parts.height; }

void Plot::fit_height() {
  PageParts& p = impl_->parts;
  if (!p.equal_aspect) return;
  const Frame f = impl_->frame();
  const double margins = p.height - (f.bottom - f.top);
  const double across = (f.right - f.left) / (p.x.hi - p.x.lo);
  const double fitted =
      std::max(margins + (p.y.hi - p.y.lo) * across, f.top + impl_->side_panel_height());
  p.height = static_cast<int>(std::clamp(std::ceil(fitted), 16.0, double(kMaxPage)));
}

void Plot::title(const std::string& text) {
  impl_->title = text;
  impl_->parts.title = !text.empty();
}

void Plot::x_label(const std::string& text) {
  impl_->x_label = text;
  impl_->parts.x_label = !text.empty();
}

void Plot::y_label(const std::string& text) {
  impl_->y_label = text;
  impl_->parts.y_label = !text.empty();
}

void Plot::axes() { impl_->parts.axes = true; }

void Plot::heatmap(const GridView& grid, double hide_below) {
  if (grid.values == nullptr || grid.nx <= 0 || grid.ny <= 0) {
    throw DrawError("heatmap: the grid has no cells");
  }
  std::vector<Colour> c(static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny));
  for (size_t i = 0; i < c.size(); ++i) {
    const double v = grid.values[i];
    c[i] = std::isnan(v) || v < hide_below ? Colour{0, 0, 0, 0} : probability_colour(v);
  }
  cells(grid.origin, grid.cell, grid.nx, grid.ny, c);
}

void Plot::cells(Point origin, double cell, int nx, int ny, const std::vector<Colour>& colours) {
  check_point(origin, "cells");
  check_positive(cell, "cells: the cell size");
  if (nx <= 0 || ny <= 0 || nx > 32767 || ny > 32767 ||
      colours.size() != static_cast<size_t>(nx) * static_cast<size_t>(ny)) {
    throw DrawError("cells: " + std::to_string(colours.size()) + " colours for a grid of " +
                    std::to_string(nx) + " x " + std::to_string(ny) + " (1 to 32767 each way)");
  }
  SurfacePtr image(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, nx, ny), cairo_surface_destroy);
  if (cairo_surface_status(image.get()) != CAIRO_STATUS_SUCCESS) {
    throw DrawError("cells: no memory for a grid of " + std::to_string(nx) + " x " +
                    std::to_string(ny));
  }
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  const auto byte = [](double v) {
    return static_cast<uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  for (int iy = 0; iy < ny; ++iy) {
    // Image rows run from the top, the grid's from the lowest y.
    auto* row = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(ny - 1 - iy) * stride);
    for (int ix = 0; ix < nx; ++ix) {
      const Colour& c = colours[static_cast<size_t>(iy) * nx + ix];
      const double a = std::clamp(c.a, 0.0, 1.0);
      row[ix] = byte(a) << 24 | byte(c.r * a) << 16 | byte(c.g * a) << 8 | byte(c.b * a);
    }
  }
  cairo_surface_mark_dirty(image.get());
  impl_->marks.push_back([image, origin, cell, nx, ny](cairo_t* cr, const Frame& f) {
    const Point corner = f.px({origin.x - cell / 2, origin.y + (ny - 0.5) * cell});
    cairo_translate(cr, corner.x, corner.y);
    cairo_scale(cr, cell * f.sx(), cell * f.sy());
    cairo_set_source_surface(cr, image.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
    cairo_rectangle(cr, 0, 0, nx, ny);
    cairo_fill(cr);
  });
}

void Plot::colour_bar(const std::string& label) {
  impl_->colour_bar_label = label;
  impl_->parts.colour_bar = true;
}

void Plot::polygon(const std::vector<Point>& corners, const Shape& shape) {
  if (corners.size() < 3) throw DrawError("polygon: needs at least 3 corners");
  for (const Point& c : corners) check_point(c, "polygon");
  impl_->marks.push_back([corners, shape](cairo_t* cr, const Frame& f) {
    trace_polygon(cr, f, corners);
    finish_shape(cr, shape);
  });
}

void Plot::rectangle(Point centre, double yaw, double length, double width, const Shape& shape) {
  check_point(centre, "rectangle");
  check_positive(length, "rectangle: the length");
  check_positive(width, "rectangle: the width");
  if (!std::isfinite(yaw)) throw DrawError("rectangle: the yaw is not finite");
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<Point> corners;
  for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double lx = a * length / 2, ly = b * width / 2;
    corners.push_back({centre.x + c * lx - s * ly, centre.y + s * lx + c * ly});
  }
  polygon(corners, shape);
}

void Plot::circle(Point centre, double radius, const Shape& shape) {
  check_point(centre, "circle");
  check_positive(radius, "circle: the radius");
  impl_->marks.push_back([centre, radius, shape](cairo_t* cr, const Frame& f) {
    const Point p = f.px(centre);
    cairo_save(cr);
    cairo_translate(cr, p.x, p.y);
    cairo_scale(cr, f.sx(), f.sy());
    cairo_arc(cr, 0, 0, radius, 0, 2 * kPi);
    cairo_restore(cr);  // the outline's width stays in pixels
    finish_shape(cr, shape);
  });
}

void Plot::polyline(const std::vector<Point>& points, const Stroke& stroke) {
  if (points.size() < 2) throw DrawError("polyline: needs at least 2 points");
  for (const Point& p : points) check_point(p, "polyline");
  impl_->marks.push_back([points, stroke](cairo_t* cr, const Frame& f) {
    for (const Point& d : points) {
      const Point p = f.px(d);
      cairo_line_to(cr, p.x, p.y);
    }
    set_stroke(cr, stroke);
    cairo_stroke(cr);
  });
}

void Plot::markers(const std::vector<Point>& points, Marker marker, Colour colour, double size) {
  for (const Point& p : points) check_point(p, "markers");
  check_positive(size, "markers: the size");
  impl_->marks.push_back([points, marker, colour, size](cairo_t* cr, const Frame& f) {
    for (const Point& p : points) draw_marker(cr, f.px(p), marker, colour, size);
  });
}

void Plot::arrow(Point from, Point to, const Stroke& stroke) {
  check_point(from, "arrow");
  check_point(to, "arrow");
  impl_->marks.push_back([from, to, stroke](cairo_t* cr, const Frame& f) {
    const Point a = f.px(from), b = f.px(to);
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len < 1e-9) return;
    const double ux = dx / len, uy = dy / len;
    const double head = std::min(len, std::max(9.0, 3.5 * stroke.width));
    const Point base{b.x - ux * head, b.y - uy * head};
    set_stroke(cr, stroke);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, base.x + ux * 1, base.y + uy * 1);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_move_to(cr, b.x, b.y);
    cairo_line_to(cr, base.x - uy * head * 0.45, base.y + ux * head * 0.45);
    cairo_line_to(cr, base.x + uy * head * 0.45, base.y - ux * head * 0.45);
    cairo_close_path(cr);
    cairo_fill(cr);
  });
}

void Plot::horizontal_line(double y, const Stroke& stroke, const std::string& label) {
  if (!std::isfinite(y)) throw DrawError("horizontal_line: y is not finite");
  impl_->marks.push_back([y, stroke, label](cairo_t* cr, const Frame& f) {
    const double py = f.px({0, y}).y;
    set_stroke(cr, stroke);
    cairo_move_to(cr, f.left, py);
    cairo_line_to(cr, f.right, py);
    cairo_stroke(cr);
    if (!label.empty()) {
      set_font(cr, 11);
      show_text(cr, f.right - 6, py - 5, label, Align::Right);
    }
  });
}

void Plot::text(Point at, const std::string& text, double size, Colour colour, Align align) {
  check_point(at, "text");
  check_positive(size, "text: the size");
  impl_->marks.push_back([at, text, size, colour, align](cairo_t* cr, const Frame& f) {
    const Point p = f.px(at);
    set_font(cr, size);
    set_colour(cr, colour);
    show_text(cr, p.x, p.y, text, align);
  });
}

void Plot::legend(const std::vector<LegendEntry>& entries) { impl_->legend = entries; }

void Plot::note(const std::string& text) { impl_->notes.push_back(text); }

Point Plot::to_pixel(Point data) const { return impl_->frame().px(data); }

void Plot::save(const std::string& path) const {
  write_page(path, impl_->parts.width, impl_->parts.height,
             [this](cairo_t* cr) { impl_->render(cr); });
}

PlotRow::PlotRow(std::vector<Plot> plots) : plots_(std::move(plots)) {
  if (plots_.empty()) throw DrawError("a row of plots needs at least one plot");
}

int PlotRow::width() const {
  int w = 0;
  for (const Plot& p : plots_) w += p.width();
  return w;
}

int PlotRow::height() const {
  int h = 0;
  for (const Plot& p : plots_) h = std::max(h, p.height());
  return h;
}

Point PlotRow::to_pixel(size_t i, Point data) const {
  double left = 0;
  for (size_t k = 0; k < i && k < plots_.size(); ++k) left += plots_[k].width();
  const Point p = plot(i).to_pixel(data);
  return {left + p.x, p.y};
}

void PlotRow::save(const std::string& path) const {
  if (width() > kMaxPage) {
    throw DrawError("a row of plots must be at most " + std::to_string(kMaxPage) + " pixels wide");
  }
  write_page(path, width(), height(), [this](cairo_t* cr) {
    set_colour(cr, colours::white);
    cairo_paint(cr);
    double left = 0;
    for (const Plot& p : plots_) {
      cairo_save(cr);
      cairo_translate(cr, left, 0);
      cairo_rectangle(cr, 0, 0, p.width(), p.height());
      cairo_clip(cr);
      p.impl_->render(cr);
      cairo_restore(cr);
      left += p.width();
    }
  });
}

}  // namespace arplan::draw
