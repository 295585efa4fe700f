// ARPLACE maps drawn as the paper's Fig. 2 and 8 are: the map fills its plot, the furniture and
// the cups sit on it to scale, and the best place carries the robot that would stand there.
#include "learning/arplace_picture.hpp"

#include <algorithm>
#include <cmath>

namespace arplan::learning {

namespace {

using namespace pictures;

draw::Range x_range(const ProbabilityMap& m) {
  const double lo = m.origin().x() - m.resolution() / 2;
  return {lo, lo + m.nx() * m.resolution()};
}

draw::Range y_range(const ProbabilityMap& m) {
  const double lo = m.origin().y() - m.resolution() / 2;
  return {lo, lo + m.ny() * m.resolution()};
}

void check_map(const ProbabilityMap* m) {
  if (m == nullptr || m->empty())
    throw draw::DrawError("an ARPLACE picture needs a map with cells");
  if (!(m->resolution() > 0) || !m->origin().allFinite()) {
    throw draw::DrawError("an ARPLACE map needs a positive resolution and a finite origin");
  }
}

bool has_ellipse(const MapScene& scene) {
  return std::any_of(scene.cups.begin(), scene.cups.end(),
                     [](const CupMark& c) { return !c.covariance.isZero(); });
}

bool best_marked(const ProbabilityMap& m, const MapPictureOptions& o) {
  return o.mark_best && m.max() > 0;
}

// What the picture shows of `m`: all of it, or with `o.fit` the box round its shown cells, the
// cups and the best place's robot, widened by the margin and cut to the map.
struct View {
  draw::Range x, y;
};

View view_of(const ProbabilityMap& m, const MapScene& scene, const MapPictureOptions& o) {
  const draw::Range all_x = x_range(m), all_y = y_range(m);
  if (!o.fit) return {all_x, all_y};
  if (!(o.fit_margin >= 0) || !std::isfinite(o.fit_margin))
    throw draw::DrawError("a map picture's fit margin must be finite and not negative");
  std::vector<Eigen::Vector2d> shown;
  for (int iy = 0; iy < m.ny(); ++iy) {
    for (int ix = 0; ix < m.nx(); ++ix) {
      if (m.at(ix, iy) >= o.hide_below && m.at(ix, iy) > 0) shown.push_back(m.centre(ix, iy));
    }
  }
  for (const CupMark& c : scene.cups) shown.push_back(c.position);
  if (best_marked(m, o)) {
    const Eigen::Vector2d best = m.argmax().position;
    shown.push_back(best - Eigen::Vector2d::Constant(o.robot_radius));
    shown.push_back(best + Eigen::Vector2d::Constant(o.robot_radius));
  }
  if (shown.empty()) return {all_x, all_y};
  const Extent e = extent_of(shown, o.fit_margin + m.resolution() / 2);
  const draw::Range x{std::max(e.x.lo, all_x.lo), std::min(e.x.hi, all_x.hi)};
  const draw::Range y{std::max(e.y.lo, all_y.lo), std::min(e.y.hi, all_y.hi)};
  // Cups off the map: keep the whole map rather than an empty view.
  if (!(x.hi > x.lo) || !(y.hi > y.lo)) return {all_x, all_y};
  return {x, y};
}

// Everything but the page size: the axes, the map, the scene, the best place and, when
// `side` says so, the colour bar, the legend and the notes right of the map.
void draw_map(draw::Plot& p, const ProbabilityMap& m, const MapScene& scene,
              const MapPictureOptions& o, const std::string& title, bool side, bool legend_ellipse,
              bool legend_best) {
  p.title(title);
  p.x_label("x (m)");
  p.y_label("y (m)");
  p.axes();
  p.heatmap({point(m.origin()), m.resolution(), m.nx(), m.ny(), m.cells().data()}, o.hide_below);
  // Translucent, so that a map reaching under the table still shows.
  for (const TableGeometry& t : scene.tables) table(p, t, 0.8);
  for (const CupMark& c : scene.cups) {
    if (!c.position.allFinite() || !(c.radius > 0)) {
      throw draw::DrawError("a cup needs a finite position and a positive radius");
    }
    cup(p, c.position, c.radius);
    if (!c.covariance.isZero()) two_sigma_ellipse(p, c.position, c.covariance);
  }
  // Labels last, so that no ellipse or table crosses them.
  for (const CupMark& c : scene.cups) {
    if (c.label.empty()) continue;
    const Eigen::Vector2d at = c.position + Eigen::Vector2d(c.radius + 0.02, c.radius);
    p.text(point(at), c.label, 11, kInk);
  }
  if (best_marked(m, o)) robot(p, m.argmax().position, m.heading, o.robot_radius);
  if (!side) return;
  p.colour_bar("probability of a successful grasp");
  std::vector<draw::LegendEntry> legend;
  if (!scene.tables.empty()) legend.push_back({"table", draw::colours::table_wood, false});
  if (!scene.cups.empty()) legend.push_back({"cup", kCupFill, false});
  if (legend_ellipse) legend.push_back({"cup position, 2σ", kEllipse});
  if (legend_best) legend.push_back({"robot at the best place", kRobot});
  p.legend(legend);
  for (const std::string& n : o.notes) p.note(n);
}

std::string best_note(const ProbabilityMap& m) {
  const MapCell best = m.argmax();
  return format("best (%.2f, %.2f) m, p = %.2f", best.position.x(), best.position.y(),
                best.probability);
}

}  // namespace

draw::Plot arplace_picture(const ProbabilityMap& map, const MapScene& scene,
                           const MapPictureOptions& options) {
  check_map(&map);
  MapPictureOptions o = options;
  std::vector<std::string> notes;
  notes.push_back(best_marked(map, o) ? best_note(map) : "no place succeeds");
  if (best_marked(map, o)) {
    notes.push_back(format("heading %.0f°", map.heading * 180 / M_PI));
  }
  notes.push_back(
      format("cell %.1f cm; blank below p = %.2f", map.resolution() * 100, o.hide_below));
  notes.insert(notes.end(), o.notes.begin(), o.notes.end());
  o.notes = notes;
  const bool best = best_marked(map, o);
  const View view = view_of(map, scene, o);
  return equal_aspect_page(view.x, view.y, o.data_width, [&](draw::Plot& p) {
    draw_map(p, map, scene, o, o.title, true, has_ellipse(scene), best);
  });
}

draw::PlotRow arplace_panels(const std::vector<MapPanel>& panels,
                             const MapPictureOptions& options) {
  if (panels.empty()) throw draw::DrawError("a row of ARPLACE maps needs at least one map");
  // One view for all, the union of the maps, so that the panels' axes line up.
  draw::Range x{1e300, -1e300}, y{1e300, -1e300};
  bool ellipse = false, best = false;
  for (const MapPanel& panel : panels) {
    check_map(panel.map);
    const View v = view_of(*panel.map, panel.scene, options);
    const draw::Range px = v.x, py = v.y;
    x = {std::min(x.lo, px.lo), std::max(x.hi, px.hi)};
    y = {std::min(y.lo, py.lo), std::max(y.hi, py.hi)};
    ellipse = ellipse || has_ellipse(panel.scene);
    best = best || best_marked(*panel.map, options);
  }
  MapPictureOptions o = options;
  o.notes.insert(o.notes.begin(), format("cell %.1f cm; blank below p = %.2f",
                                         panels.front().map->resolution() * 100, o.hide_below));
  std::vector<draw::Plot> plots;
  for (size_t i = 0; i < panels.size(); ++i) {
    const ProbabilityMap& m = *panels[i].map;
    const bool last = i + 1 == panels.size();
    const std::string title =
        panels[i].title + (best_marked(m, o) ? format(": best p = %.2f", m.max()) : ": p = 0");
    plots.push_back(equal_aspect_page(x, y, o.data_width, [&](draw::Plot& p) {
      draw_map(p, m, panels[i].scene, o, title, last, ellipse, best);
    }));
  }
  return draw::PlotRow(std::move(plots));
}

void write_map_png(const ProbabilityMap& map, const std::string& path, const MapScene& scene,
                   const MapPictureOptions& options) {
  if (path.size() < 4 || path.compare(path.size() - 4, 4, ".png") != 0)
    throw draw::DrawError(path + ": a map's PNG export needs a file name ending in .png");
  arplace_picture(map, scene, options).save(path);
}

}  // namespace arplan::learning
