// Fig. 4 and 5 of the paper on one plot: each training position's boundary and cup in its own
// colour, so the eye follows how the success region moves with the cup.
#include "learning/boundary_picture.hpp"

#include <algorithm>

#include "learning/picture_marks.hpp"

namespace arplan::learning {

namespace {

using namespace pictures;

// Failures outnumber successes many times over, so they are drawn lighter and under them.
constexpr draw::Colour kSuccess{0.10, 0.62, 0.20, 0.85}, kFailure{0.84, 0.15, 0.16, 0.45};

std::vector<int> shown_positions(const std::vector<TrainingBoundary>& positions,
                                 const BoundaryPictureOptions& o) {
  const int n = static_cast<int>(positions.size());
  std::vector<int> shown = o.only;
  if (shown.empty()) {
    for (int i = 0; i < n; ++i) shown.push_back(i);
  }
  for (int i : shown) {
    if (i < 0 || i >= n) {
      throw draw::DrawError(format("boundary picture: position %.0f is not one of the %.0f", i, n));
    }
  }
  return shown;
}

void check_position(const TrainingBoundary& b, int i, bool aligned) {
  if (b.contour.size() < 3) {
    throw draw::DrawError(
        format("boundary picture: position %.0f's contour has %.0f points, fewer than 3", i,
               double(b.contour.size())));
  }
  if (aligned && b.aligned.empty()) {
    throw draw::DrawError(format("boundary picture: position %.0f has no aligned points", i));
  }
}

}  // namespace

draw::Plot boundary_picture(const std::vector<TrainingBoundary>& positions,
                            const BoundaryPictureOptions& o) {
  if (positions.empty()) throw draw::DrawError("boundary picture: no training positions");
  using Experience = BoundaryPictureOptions::Experience;
  const int n = static_cast<int>(positions.size());
  const std::vector<int> shown = shown_positions(positions, o);
  if (o.experience == Experience::One && (o.experience_of < 0 || o.experience_of >= n)) {
    throw draw::DrawError(
        format("boundary picture: the experience of position %.0f was asked "
               "for, but there are %.0f positions",
               o.experience_of, n));
  }
  std::vector<int> with_experience;
  if (o.experience == Experience::All) with_experience = shown;
  if (o.experience == Experience::One) with_experience = {o.experience_of};

  std::vector<Eigen::Vector2d> everything;
  for (int i : shown) {
    const TrainingBoundary& b = positions[i];
    check_position(b, i, o.aligned_points);
    everything.insert(everything.end(), b.contour.begin(), b.contour.end());
    everything.push_back(b.cup);
  }
  for (int i : with_experience) {
    for (const ExperiencePoint& e : positions[i].experience) everything.push_back(e.robot);
  }
  if (o.table) {
    // The table's near half: enough to show where the edge and the cups are.
    everything.push_back(o.table->centre - Eigen::Vector2d(o.table->length, o.table->width) / 2);
    everything.push_back(o.table->centre + Eigen::Vector2d(o.table->length, 0) / 2);
  }
  const Extent e = extent_of(everything, 0.08);

  return equal_aspect_page(e.x, e.y, o.data_width, [&](draw::Plot& p) {
    p.title(o.title);
    p.x_label("x along the table edge (m)");
    p.y_label("y into the table (m)");
    p.axes();
    if (o.table) table(p, *o.table);
    int successes = 0, failures = 0;
    for (int i : with_experience) {
      std::vector<draw::Point> good, bad;
      for (const ExperiencePoint& x : positions[i].experience) {
        (x.success ? good : bad).push_back(point(x.robot));
      }
      p.markers(bad, draw::Marker::Dot, kFailure, 4);
      p.markers(good, draw::Marker::Dot, kSuccess, 5);
      successes += static_cast<int>(good.size());
      failures += static_cast<int>(bad.size());
    }
    std::vector<draw::LegendEntry> legend;
    for (int i : shown) {
      const TrainingBoundary& b = positions[i];
      const draw::Colour c = position_colour(i, n);
      // With one position's experience shown, the other boundaries step back.
      const bool faded = o.experience == Experience::One && i != o.experience_of;
      draw::Colour line = c;
      if (faded) line.a = 0.35;
      p.polyline(closed(b.contour), {line, o.aligned_points || faded ? 1.2 : 2.2});
      p.circle(point(b.cup), o.cup_radius, {true, c, true, {kInk, 1.2}});
      legend.push_back({format("%.0f: cup (%.2f, %.2f)", i + 1, b.cup.x(), b.cup.y()), c});
    }
    if (o.aligned_points) {
      for (int i : shown) {
        const TrainingBoundary& b = positions[i];
        const draw::Colour c = position_colour(i, n);
        p.markers(points(b.aligned), draw::Marker::Dot, c, 6);
        // The first point boxed, so the correspondence between boundaries can be read off.
        p.markers({point(b.aligned.front())}, draw::Marker::Square, kInk, 9);
        if (shown.size() <= 4) {
          // Each number outside its boundary, away from the boundary's centre.
          Eigen::Vector2d centre = Eigen::Vector2d::Zero();
          for (const Eigen::Vector2d& a : b.aligned) centre += a;
          centre /= static_cast<double>(b.aligned.size());
          for (size_t k = 0; k < b.aligned.size(); ++k) {
            const Eigen::Vector2d away = (b.aligned[k] - centre).normalized();
            const Eigen::Vector2d at = b.aligned[k] + 0.03 * away - Eigen::Vector2d(0, 0.008);
            p.text(point(at), std::to_string(k + 1), 9, kInk, draw::Align::Centre);
          }
        }
      }
    }
    if (o.table) legend.push_back({"table", draw::colours::table_wood, false});
    if (!with_experience.empty()) {
      legend.push_back({format("success (%.0f)", successes), kSuccess, false});
      legend.push_back({format("failure (%.0f)", failures), kFailure, false});
    }
    p.legend(legend);
    p.note("boundaries of the SVMs' success regions");
    p.note("base positions, table-edge frame");
    if (o.aligned_points) p.note("dots: the aligned points; boxed: the first");
    if (o.experience == Experience::One) {
      p.note(format("experience of position %.0f", o.experience_of + 1));
    }
  });
}

}  // namespace arplan::learning
