// The PDM's pictures: what the modes do to the mean boundary, and how well the GSM gives back
// the boundaries it was learned from.
#include "learning/mode_picture.hpp"

#include <cmath>
#include <numeric>

#include "learning/picture_marks.hpp"

namespace arplan::learning {

namespace {

using namespace pictures;

void check_gsm(const Gsm& g) {
  const int n = 2 * kBoundaryPoints;
  if (g.mean.size() != n || g.modes.rows() != n || g.weights.rows() != 3 ||
      g.weights.cols() != g.modes.cols()) {
    throw draw::DrawError(
        format("a GSM to draw needs a mean of %.0f numbers, %.0f-row modes and "
               "3 rows of weights, one column per mode",
               n, n));
  }
  if (!g.mean.allFinite() || !g.modes.allFinite() || !g.weights.allFinite()) {
    throw draw::DrawError("a GSM to draw has numbers that are not finite");
  }
}

std::vector<Eigen::Vector2d> shape_points(const Eigen::VectorXd& h) {
  std::vector<Eigen::Vector2d> p(kBoundaryPoints);
  for (int i = 0; i < kBoundaryPoints; ++i) p[i] = {h[i], h[kBoundaryPoints + i]};
  return p;
}

// The table's near half in the edge frame, for the extent of a picture that shows it.
void add_table_extent(const Gsm& g, std::vector<Eigen::Vector2d>& everything) {
  const TableGeometry t = in_edge_frame(g.training_table);
  everything.push_back({-t.length / 2, 0});
  everything.push_back({t.length / 2, t.width / 2});
}

void axes(draw::Plot& p, const std::string& title) {
  p.title(title);
  p.x_label("x along the table edge (m)");
  p.y_label("y into the table (m)");
  p.axes();
}

}  // namespace

draw::Plot mode_picture(const Gsm& gsm, const ModePictureOptions& o) {
  check_gsm(gsm);
  if (!(o.k > 0) || !std::isfinite(o.k)) {
    throw draw::DrawError(format("mode picture: k must be positive and finite, not %g", o.k));
  }
  const int modes = std::min(2, gsm.kept_modes());
  const std::vector<double>& lambda = gsm.stats.eigenvalues;
  if (static_cast<int>(lambda.size()) < modes) {
    throw draw::DrawError(
        format("mode picture: the GSM keeps %.0f modes but holds %.0f "
               "eigenvalues",
               gsm.kept_modes(), double(lambda.size())));
  }
  for (int i = 0; i < modes; ++i) {
    if (!(lambda[i] >= 0) || !std::isfinite(lambda[i])) {
      throw draw::DrawError(
          format("mode picture: eigenvalue %.0f is %g, not a variance", i + 1, lambda[i]));
    }
  }
  const double energy = std::accumulate(lambda.begin(), lambda.end(), 0.0);
  const std::vector<Eigen::Vector2d> mean = shape_points(gsm.mean);
  std::vector<std::vector<Eigen::Vector2d>> plus(modes), minus(modes);
  std::vector<Eigen::Vector2d> everything = mean;
  for (int i = 0; i < modes; ++i) {
    const Eigen::VectorXd d = o.k * std::sqrt(lambda[i]) * gsm.modes.col(i);
    plus[i] = shape_points(gsm.mean + d);
    minus[i] = shape_points(gsm.mean - d);
    everything.insert(everything.end(), plus[i].begin(), plus[i].end());
    everything.insert(everything.end(), minus[i].begin(), minus[i].end());
  }
  if (o.table) add_table_extent(gsm, everything);
  const Extent e = extent_of(everything, 0.06);
  return equal_aspect_page(e.x, e.y, o.data_width, [&](draw::Plot& p) {
    axes(p, o.title);
    if (o.table) table(p, in_edge_frame(gsm.training_table));
    std::vector<draw::LegendEntry> legend{{"mean boundary H̄", kInk}};
    for (int i = 0; i < modes; ++i) {
      const draw::Colour c = draw::series_colour(i);
      p.polyline(closed(plus[i]), {c, 2});
      p.polyline(closed(minus[i]), {c, 2, true});
      legend.push_back(
          {format("mode %.0f: H̄ ± %g·√λ%.0f·P", i + 1, o.k, i + 1) + std::to_string(i + 1), c});
    }
    p.polyline(closed(mean), {kInk, 2.5});
    p.markers(points(mean), draw::Marker::Dot, kInk, 5);
    if (o.table) legend.push_back({"table", draw::colours::table_wood, false});
    p.legend(legend);
    p.note(format("solid: +%g·√λ, dashed: −%g·√λ", o.k, o.k));
    for (int i = 0; i < modes; ++i) {
      p.note(format("λ%.0f = %.3g m², %.1f %% of the energy", i + 1, lambda[i],
                    energy > 0 ? 100 * lambda[i] / energy : 0));
    }
    p.note(format("%.0f modes kept, %.1f %% of the energy", gsm.kept_modes(),
                  100 * gsm.stats.energy_kept));
  });
}

draw::Plot reconstruction_picture(const Gsm& gsm, const std::vector<TrainingBoundary>& originals,
                                  const ReconstructionPictureOptions& o) {
  check_gsm(gsm);
  if (originals.empty()) throw draw::DrawError("reconstruction picture: no training boundaries");
  const int n = static_cast<int>(originals.size());
  std::vector<std::vector<Eigen::Vector2d>> original(n), rebuilt(n);
  std::vector<Eigen::Vector2d> everything;
  for (int i = 0; i < n; ++i) {
    const TrainingBoundary& b = originals[i];
    original[i] = b.aligned.empty() ? b.contour : b.aligned;
    if (original[i].size() < 3) {
      throw draw::DrawError(
          format("reconstruction picture: boundary %.0f has %.0f points, "
                 "fewer than 3",
                 i + 1, double(original[i].size())));
    }
    rebuilt[i] = gsm.boundary(b.cup);
    everything.insert(everything.end(), original[i].begin(), original[i].end());
    everything.insert(everything.end(), rebuilt[i].begin(), rebuilt[i].end());
    everything.push_back(b.cup);
  }
  if (o.table) add_table_extent(gsm, everything);
  const Extent e = extent_of(everything, 0.06);
  return equal_aspect_page(e.x, e.y, o.data_width, [&](draw::Plot& p) {
    axes(p, o.title);
    if (o.table) table(p, in_edge_frame(gsm.training_table));
    std::vector<draw::LegendEntry> legend;
    for (int i = 0; i < n; ++i) {
      const draw::Colour c = position_colour(i, n);
      p.polyline(closed(original[i]), {c, 1.5, true});
      p.polyline(closed(rebuilt[i]), {c, 2.2});
      p.circle(point(originals[i].cup), 0.04, {true, c, true, {kInk, 1.2}});
      legend.push_back(
          {format("%.0f: cup (%.2f, %.2f)", i + 1, originals[i].cup.x(), originals[i].cup.y()), c});
    }
    if (o.table) legend.push_back({"table", draw::colours::table_wood, false});
    p.legend(legend);
    p.note("solid: H̄ + P·(W·[1 t]) for the cup t");
    p.note("dashed: the learned boundary");
    p.note(format("%.0f modes kept", gsm.kept_modes()));
  });
}

}  // namespace arplan::learning
