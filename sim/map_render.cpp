// Both pictures draw furniture, cups and the robot the same way, so the success map and the
// world picture agree on what a table looks like.
#include "sim/map_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace arplan::sim {

namespace {

using draw::Colour;
using draw::Plot;
namespace colours = draw::colours;

constexpr Colour kWall{0.27, 0.27, 0.31}, kFloor{0.94, 0.92, 0.87}, kObstacle{0.55, 0.55, 0.62},
    kCup{1, 1, 1}, kPath{0.12, 0.35, 0.86}, kRobot{0.62, 0.75, 0.94}, kInk{0.12, 0.12, 0.12};

draw::Point pt(Vec2 v) { return {v.x, v.y}; }

std::string format(const char* f, double a, double b) {
  char s[128];
  std::snprintf(s, sizeof s, f, a, b);
  return s;
}

void furniture(Plot& plot, const WorldSpec& w, double alpha) {
  for (const Table& t : w.tables) {
    Colour wood = colours::table_wood;
    wood.a = alpha;
    plot.rectangle({t.pose.x, t.pose.y}, t.pose.theta, t.length, t.width,
                   {true, wood, true, {kInk, 1.5}});
  }
  for (const Obstacle& o : w.obstacles) {
    Colour grey = kObstacle;
    grey.a = alpha;
    plot.rectangle({o.pose.x, o.pose.y}, o.pose.theta, o.size.x, o.size.y,
                   {true, grey, true, {kInk, 1}});
    if (o.kind == ObstacleKind::Chair) {
      // A chair's back along its rear edge shows which way it faces.
      plot.polyline({pt(to_world(o.pose, {-o.size.x / 2, -o.size.y / 2})),
                     pt(to_world(o.pose, {-o.size.x / 2, o.size.y / 2}))},
                    {kInk, 4});
    }
  }
}

void cup(Plot& plot, Vec2 at, double radius) {
  plot.circle(pt(at), radius, {true, kCup, true, {kInk, 1.5}});
}

// The base's footprint to scale and an arrow along its heading; only outlined where it stands
// over a map, so that the cells under it stay visible.
void robot(Plot& plot, const Pose2& pose, const RobotSpec& spec, bool filled) {
  plot.circle({pose.x, pose.y}, spec.base_radius, {filled, kRobot, true, {kInk, 1.5, !filled}});
  plot.arrow({pose.x, pose.y}, pt(to_world(pose, {spec.base_radius * 1.25, 0})), {kInk, 2.5});
}

void metre_axes(Plot& plot, const std::string& title) {
  plot.title(title);
  plot.x_label("x (m)");
  plot.y_label("y (m)");
  plot.axes();
}

// A page wide enough for the legend beside the data, as tall as the data's aspect asks.
Plot map_page(draw::Range x, draw::Range y, int data_width) {
  const double aspect = (y.hi - y.lo) / (x.hi - x.lo);
  const int height = static_cast<int>(std::clamp(data_width * aspect, 250.0, 1400.0)) + 92;
  return Plot(data_width + 300, height, x, y, true);
}

// The success cell nearest the middle of all successes: where the picture shows the robot.
bool typical_success(const SuccessMap& m, Vec2& at) {
  Vec2 sum{0, 0};
  int n = 0;
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      if (m.at(ix, iy) != Reason::None) continue;
      sum = {sum.x + m.centre(ix, iy).x, sum.y + m.centre(ix, iy).y};
      ++n;
    }
  }
  if (n == 0) return false;
  const Vec2 mean{sum.x / n, sum.y / n};
  double best = std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      const Vec2 c = m.centre(ix, iy);
      const double d = std::hypot(c.x - mean.x, c.y - mean.y);
      if (m.at(ix, iy) == Reason::None && d < best) {
        best = d;
        at = c;
      }
    }
  }
  return true;
}

}  // namespace

Colour outcome_colour(Reason r) {
  switch (r) {
    case Reason::None:
      return {0.18, 0.67, 0.31};
    case Reason::IkFailure:
      return {0.96, 0.77, 0.74};
    case Reason::Collision:
      return {0.75, 0.20, 0.20};
    case Reason::MissedObject:
      return {0.98, 0.65, 0.16};
    case Reason::Blocked:
      return {0.65, 0.65, 0.65};
    case Reason::OutOfBounds:
      return {0.88, 0.88, 0.88};
    default:
      return {0.59, 0.35, 0.75};
  }
}

Colour cell_colour(const SuccessMap& map, int ix, int iy) {
  const Colour ok = outcome_colour(Reason::None), failed = outcome_colour(map.at(ix, iy));
  const double f = map.rate(ix, iy);
  auto mix = [f](double a, double b) { return a + f * (b - a); };
  return {mix(failed.r, ok.r), mix(failed.g, ok.g), mix(failed.b, ok.b)};
}

Plot render_world(const WorldSpec& w, const Pose2& start, const std::vector<Vec2>& path,
                  const RobotSpec& spec) {
  const Room& room = w.room;
  const double t = room.wall_thickness;
  Plot plot = map_page({room.min.x - t - 0.1, room.max.x + t + 0.1},
                       {room.min.y - t - 0.1, room.max.y + t + 0.1}, 800);
  metre_axes(plot, "world " + w.name + (path.empty() ? "" : " with a planned path"));
  plot.rectangle({(room.min.x + room.max.x) / 2, (room.min.y + room.max.y) / 2}, 0,
                 room.max.x - room.min.x + 2 * t, room.max.y - room.min.y + 2 * t,
                 {true, kWall, false, {}});
  plot.rectangle({(room.min.x + room.max.x) / 2, (room.min.y + room.max.y) / 2}, 0,
                 room.max.x - room.min.x, room.max.y - room.min.y, {true, kFloor, false, {}});
  furniture(plot, w, 1.0);
  for (const Cup& c : w.cups) cup(plot, c.position, c.radius);
  for (const Table& tb : w.tables) {
    plot.text({tb.pose.x, tb.pose.y}, tb.name, 12, kInk, draw::Align::Centre);
  }
  for (const Obstacle& o : w.obstacles) {
    plot.text({o.pose.x, o.pose.y + std::max(o.size.x, o.size.y) / 2 + 0.05}, o.name, 11, kInk,
              draw::Align::Centre);
  }
  std::vector<draw::LegendEntry> legend{{"wall", kWall, false},
                                        {"table", colours::table_wood, false},
                                        {"obstacle", kObstacle, false},
                                        {"cup", kCup, false}};
  if (path.size() >= 2) {
    std::vector<draw::Point> points;
    for (const Vec2& p : path) points.push_back(pt(p));
    plot.polyline(points, {kPath, 3});
    plot.markers(points, draw::Marker::Dot, kPath, 7);
    plot.markers({points.back()}, draw::Marker::Star, kPath, 16);
    legend.push_back({"planned path", kPath});
  }
  robot(plot, start, spec, true);
  legend.push_back({"robot at its start", kRobot, false});
  plot.legend(legend);
  plot.note(format("start (%.2f, %.2f)", start.x, start.y));
  plot.note("robot " + std::to_string(std::lround(spec.base_radius * 200)) + " cm across");
  if (!path.empty()) plot.note("path: " + std::to_string(path.size()) + " waypoints");
  plot.fit_height();
  return plot;
}

Plot render_success_map(const WorldSpec& w, const SuccessMap& m, const RobotSpec& spec) {
  const double x0 = m.origin.x - m.cell / 2, y0 = m.origin.y - m.cell / 2;
  Plot plot = map_page({x0, x0 + m.nx * m.cell}, {y0, y0 + m.ny * m.cell}, 600);
  metre_axes(
      plot, format("success map: cup (%.2f, %.2f), ", m.cup.x, m.cup.y) + arm_name(m.arm) + " arm");
  std::vector<Colour> cells;
  cells.reserve(m.outcome.size());
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) cells.push_back(cell_colour(m, ix, iy));
  }
  plot.cells(pt(m.origin), m.cell, m.nx, m.ny, cells);
  // Translucent, so that the cells under the furniture stay visible.
  furniture(plot, w, 0.35);
  for (const Cup& c : w.cups) cup(plot, c.position, c.radius);
  cup(plot, m.cup, 0.04);
  std::vector<draw::LegendEntry> legend;
  for (Reason r : {Reason::None, Reason::IkFailure, Reason::Collision, Reason::MissedObject,
                   Reason::Blocked, Reason::NoPath, Reason::OutOfBounds}) {
    const auto n = std::count(m.outcome.begin(), m.outcome.end(), r);
    if (n == 0 && r != Reason::None) continue;
    legend.push_back({std::string(r == Reason::None ? "all succeeded" : reason_name(r)) + "  " +
                          std::to_string(n),
                      outcome_colour(r), false});
  }
  legend.push_back({"table", colours::table_wood, false});
  Vec2 at;
  if (typical_success(m, at)) {
    const Table* table = nearest_table(w, at);
    robot(plot, {at.x, at.y, table ? heading_facing_table(*table, at) : 0.0}, spec, false);
    legend.push_back({"robot at a success", kInk});
  }
  plot.legend(legend);
  plot.note(format("cell %.1f cm, %.0f cells", m.cell * 100, m.nx * m.ny));
  plot.note(format("%.0f threads, %.2f s", m.threads, m.seconds));
  plot.note("the robot faces the table edge");
  plot.note("shade: success rate of " + std::to_string(m.episodes) + " episodes,");
  plot.note("from the failure's colour to green");
  plot.fit_height();
  return plot;
}

}  // namespace arplan::sim
