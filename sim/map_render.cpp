// Both renderers share one mapping from world metres to pixels (north up) and one way of
// drawing furniture, so the heat map and the world picture agree on what a table looks like.
#include "sim/map_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/robot_spec.hpp"

namespace arplan::sim {

namespace {

constexpr Rgb kInk{30, 30, 30};
constexpr Rgb kTable{181, 137, 90};
constexpr Rgb kObstacle{120, 120, 135};
constexpr Rgb kCup{250, 250, 250};
constexpr Rgb kPath{30, 90, 220};

struct View {
  double x0, y1;  // world coordinates of the top-left corner of the plot
  double scale;   // pixels per metre
  int left, top;  // pixel offset of the plot

  PixelPoint px(Vec2 w) const { return {left + (w.x - x0) * scale, top + (y1 - w.y) * scale}; }
};

std::vector<PixelPoint> rectangle(const View& v, const Pose2& pose, double sx, double sy) {
  std::vector<PixelPoint> p;
  for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    p.push_back(v.px(to_world(pose, {a * sx / 2, b * sy / 2})));
  }
  return p;
}

void furniture(RasterImage& img, const View& v, const WorldSpec& w, double table_alpha) {
  for (const Table& t : w.tables) {
    const auto r = rectangle(v, t.pose, t.length, t.width);
    img.fill_polygon(r, kTable, table_alpha);
    img.outline_polygon(r, kInk, 2);
  }
  for (const Obstacle& o : w.obstacles) {
    const auto r = rectangle(v, o.pose, o.size.x, o.size.y);
    img.fill_polygon(r, kObstacle, 0.8);
    img.outline_polygon(r, kInk, 1);
    if (o.kind == ObstacleKind::Chair) {
      // A chair's back is drawn along its rear edge so its facing can be read.
      const Vec2 a = to_world(o.pose, {-o.size.x / 2, -o.size.y / 2});
      const Vec2 b = to_world(o.pose, {-o.size.x / 2, o.size.y / 2});
      const PixelPoint pa = v.px(a), pb = v.px(b);
      img.line(pa.x, pa.y, pb.x, pb.y, kInk, 4);
    }
  }
}

void cup_marker(RasterImage& img, const View& v, Vec2 c, double radius) {
  const PixelPoint p = v.px(c);
  const double r = std::max(2.0, radius * v.scale);
  img.fill_circle(p.x, p.y, r + 1.5, kInk);
  img.fill_circle(p.x, p.y, r, kCup);
}

// Ticks every `step` metres along the bottom and left of the box [x0, x1] x [y0, y1], drawn
// `margin` pixels outside it (the world picture has its walls there).
void axes(RasterImage& img, const View& v, double x0, double x1, double y0, double y1, double step,
          double margin = 0) {
  const PixelPoint a = v.px({x0, y0}), b = v.px({x1, y1});
  if (margin == 0) img.outline_polygon({{a.x, b.y}, {b.x, b.y}, {b.x, a.y}, {a.x, a.y}}, kInk, 1);
  char label[32];
  for (long i = std::lround(std::ceil(x0 / step - 1e-9)); i * step <= x1 + 1e-9; ++i) {
    const PixelPoint p = v.px({i * step, y0});
    const double y = p.y + margin;
    img.line(p.x, y, p.x, y + 5, kInk);
    std::snprintf(label, sizeof label, "%.2f", i * step);
    img.text(static_cast<int>(p.x) - RasterImage::text_width(label) / 2, static_cast<int>(y) + 8,
             label, kInk);
  }
  for (long i = std::lround(std::ceil(y0 / step - 1e-9)); i * step <= y1 + 1e-9; ++i) {
    const PixelPoint p = v.px({x0, i * step});
    const double x = p.x - margin;
    img.line(x - 5, p.y, x, p.y, kInk);
    std::snprintf(label, sizeof label, "%.2f", i * step);
    img.text(static_cast<int>(x) - 8 - RasterImage::text_width(label), static_cast<int>(p.y) - 3,
             label, kInk);
  }
}

}  // namespace

Rgb outcome_colour(Reason r) {
  switch (r) {
    case Reason::None:
      return {46, 170, 80};
    case Reason::IkFailure:
      return {244, 196, 188};
    case Reason::Collision:
      return {190, 50, 50};
    case Reason::MissedObject:
      return {250, 165, 40};
    case Reason::Blocked:
      return {165, 165, 165};
    case Reason::OutOfBounds:
      return {225, 225, 225};
    default:
      return {150, 90, 190};
  }
}

Rgb rate_colour(const SuccessMap& m, int ix, int iy) {
  const Rgb ok = outcome_colour(Reason::None), failed = outcome_colour(m.at(ix, iy));
  const double f = m.rate(ix, iy);
  auto mix = [f](uint8_t a, uint8_t b) {
    return static_cast<uint8_t>(std::lround(a + f * (static_cast<double>(b) - a)));
  };
  return {mix(failed.r, ok.r), mix(failed.g, ok.g), mix(failed.b, ok.b)};
}

RasterImage render_world(const WorldSpec& w, const Pose2& robot, const std::vector<Vec2>& path,
                         const RobotSpec& spec) {
  const Room& room = w.room;
  const double t = room.wall_thickness;
  const double scale =
      std::clamp(900.0 / std::max(room.max.x - room.min.x, room.max.y - room.min.y), 20.0, 200.0);
  const View v{room.min.x - t, room.max.y + t, scale, 80, 40};
  const int width = static_cast<int>((room.max.x - room.min.x + 2 * t) * scale) + 110;
  const int height = static_cast<int>((room.max.y - room.min.y + 2 * t) * scale) + 80;
  RasterImage img(width, height, {255, 255, 255});
  const PixelPoint o0 = v.px({room.min.x - t, room.max.y + t});
  const PixelPoint o1 = v.px({room.max.x + t, room.min.y - t});
  img.fill_rect(static_cast<int>(o0.x), static_cast<int>(o0.y), static_cast<int>(o1.x),
                static_cast<int>(o1.y), {70, 70, 80});
  const PixelPoint f0 = v.px({room.min.x, room.max.y}), f1 = v.px({room.max.x, room.min.y});
  img.fill_rect(static_cast<int>(f0.x), static_cast<int>(f0.y), static_cast<int>(f1.x),
                static_cast<int>(f1.y), {236, 232, 222});
  furniture(img, v, w, 1.0);
  for (const Cup& c : w.cups) cup_marker(img, v, c.position, c.radius);
  for (const Table& tb : w.tables) {
    const PixelPoint p = v.px({tb.pose.x, tb.pose.y});
    img.text(static_cast<int>(p.x) - RasterImage::text_width(tb.name) / 2,
             static_cast<int>(p.y) - 3, tb.name, kInk);
  }
  for (const Obstacle& o : w.obstacles) {
    const PixelPoint p = v.px({o.pose.x, o.pose.y + o.size.y / 2});
    img.text(static_cast<int>(p.x) - RasterImage::text_width(o.name) / 2,
             static_cast<int>(p.y) - 12, o.name, kInk);
  }
  for (size_t i = 1; i < path.size(); ++i) {
    const PixelPoint a = v.px(path[i - 1]), b = v.px(path[i]);
    img.line(a.x, a.y, b.x, b.y, kPath, 3);
  }
  for (const Vec2& p : path) {
    const PixelPoint q = v.px(p);
    img.fill_circle(q.x, q.y, 4, kPath);
  }
  const PixelPoint rp = v.px({robot.x, robot.y});
  img.fill_circle(rp.x, rp.y, spec.base_radius * scale, {60, 60, 60});
  img.fill_circle(rp.x, rp.y, spec.base_radius * scale - 2, {200, 215, 240});
  const PixelPoint nose = v.px(to_world(robot, {spec.base_radius, 0}));
  img.line(rp.x, rp.y, nose.x, nose.y, kInk, 3);
  axes(img, v, room.min.x, room.max.x, room.min.y, room.max.y, 1.0, t * scale);
  img.text(60, 12, "world " + w.name + (path.empty() ? "" : " with planned path"), kInk, 2);
  return img;
}

RasterImage render_success_map(const WorldSpec& w, const SuccessMap& m) {
  const double cell_px = 8;
  const double scale = cell_px / m.cell;
  const double x0 = m.origin.x - m.cell / 2, y0 = m.origin.y - m.cell / 2;
  const double x1 = x0 + m.nx * m.cell, y1 = y0 + m.ny * m.cell;
  const View v{x0, y1, scale, 70, 50};
  const int plot_w = static_cast<int>(m.nx * cell_px), plot_h = static_cast<int>(m.ny * cell_px);
  RasterImage img(plot_w + 70 + 230, plot_h + 50 + 50);
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      const PixelPoint p = v.px({x0 + ix * m.cell, y0 + (iy + 1) * m.cell});
      img.fill_rect(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)),
                    static_cast<int>(std::lround(p.x + cell_px)),
                    static_cast<int>(std::lround(p.y + cell_px)), rate_colour(m, ix, iy));
    }
  }
  // Furniture is drawn translucent over the cells so the blocked cells under it stay visible.
  furniture(img, v, w, 0.35);
  img.fill_rect(0, 0, v.left, img.height(), {255, 255, 255});
  img.fill_rect(v.left + plot_w + 1, 0, img.width(), img.height(), {255, 255, 255});
  img.fill_rect(0, 0, img.width(), v.top, {255, 255, 255});
  img.fill_rect(0, v.top + plot_h + 1, img.width(), img.height(), {255, 255, 255});
  cup_marker(img, v, m.cup, 0.04);
  axes(img, v, x0, x1, y0, y1, 0.25);

  char title[160];
  std::snprintf(title, sizeof title, "success map: cup (%.2f, %.2f), %s arm", m.cup.x, m.cup.y,
                arm_name(m.arm));
  img.text(v.left, 14, title, kInk, 2);
  int lx = v.left + plot_w + 20, ly = v.top + 4;
  const Reason shown[] = {Reason::None,         Reason::IkFailure, Reason::Collision,
                          Reason::MissedObject, Reason::Blocked,   Reason::OutOfBounds,
                          Reason::NoPath};
  for (Reason r : shown) {
    const int n = static_cast<int>(std::count(m.outcome.begin(), m.outcome.end(), r));
    img.fill_rect(lx, ly, lx + 16, ly + 16, outcome_colour(r));
    char label[64];
    std::snprintf(label, sizeof label, "%s %d", r == Reason::None ? "success" : reason_name(r), n);
    img.text(lx + 24, ly + 4, label, kInk);
    ly += 24;
  }
  ly += 10;
  char info[96];
  std::snprintf(info, sizeof info, "cell %.1f cm", m.cell * 100);
  img.text(lx, ly, info, kInk);
  std::snprintf(info, sizeof info, "%d cells, %d threads", m.nx * m.ny, m.threads);
  img.text(lx, ly + 14, info, kInk);
  img.text(lx, ly + 28, "robot faces table edge", kInk);
  img.text(lx, ly + 42, "axes in metres", kInk);
  std::snprintf(info, sizeof info, "shade: success rate of %d", m.episodes);
  img.text(lx, ly + 56, info, kInk);
  img.text(lx, ly + 70, "episodes, from failure", kInk);
  img.text(lx, ly + 84, "colour to green", kInk);
  return img;
}

}  // namespace arplan::sim
