// The shared marks of the learning layer's pictures, drawn as sim/map_render.cpp draws the
// simulator's, so a table looks the same in every picture ARPlan makes.
#include "learning/picture_marks.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace arplan::learning::pictures {

std::vector<draw::Point> points(const std::vector<Eigen::Vector2d>& v) {
  std::vector<draw::Point> out;
  out.reserve(v.size());
  for (const Eigen::Vector2d& p : v) out.push_back(point(p));
  return out;
}

std::vector<draw::Point> closed(const std::vector<Eigen::Vector2d>& v) {
  std::vector<draw::Point> p = points(v);
  p.push_back(p.front());
  return p;
}

std::string format(const char* f, double a, double b, double c) {
  char s[160];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}

void table(draw::Plot& plot, const TableGeometry& t, double alpha) {
  draw::Colour wood = draw::colours::table_wood;
  wood.a = alpha;
  plot.rectangle(point(t.centre), t.yaw, t.length, t.width, {true, wood, true, {kInk, 1.5}});
}

void cup(draw::Plot& plot, const Eigen::Vector2d& at, double radius) {
  plot.circle(point(at), radius, {true, kCupFill, true, {kInk, 1.5}});
}

void two_sigma_ellipse(draw::Plot& plot, const Eigen::Vector2d& mean,
                       const Eigen::Matrix2d& covariance) {
  const double scale = std::max(1.0, covariance.cwiseAbs().maxCoeff());
  if (!covariance.allFinite() || std::abs(covariance(0, 1) - covariance(1, 0)) > 1e-9 * scale) {
    throw draw::DrawError("a cup's covariance must be finite and symmetric");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance);
  if (eig.eigenvalues().minCoeff() < -1e-12 * scale) {
    throw draw::DrawError("a cup's covariance must be positive semi-definite");
  }
  // 2 sigma along each principal axis; a degenerate axis still shows as a line.
  const Eigen::Vector2d half = 2 * eig.eigenvalues().cwiseMax(0).cwiseSqrt();
  if (half.maxCoeff() <= 0) return;
  std::vector<draw::Point> outline;
  constexpr int kSides = 72;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    const Eigen::Vector2d p =
        mean + eig.eigenvectors() * Eigen::Vector2d(half.x() * std::cos(a), half.y() * std::sin(a));
    outline.push_back(point(p));
  }
  outline.push_back(outline.front());
  plot.polyline(outline, {kEllipse, 2, true});
}

void robot(draw::Plot& plot, const Eigen::Vector2d& at, double heading, double radius) {
  plot.circle(point(at), radius, {false, {}, true, {kRobot, 2, true}});
  const Eigen::Vector2d tip =
      at + 1.25 * radius * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  plot.arrow(point(at), point(tip), {kRobot, 2.5});
  plot.markers({point(at)}, draw::Marker::Plus, kRobot, 12);
}

draw::Colour position_colour(int i, int n) {
  if (n <= 10) return draw::series_colour(i);
  // Hues spread evenly, alternating dark and light so that neighbours differ.
  const double h = 6.0 * i / n, v = i % 2 == 0 ? 0.80 : 0.60, s = 0.85;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h) % 6) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  return {r + m, g + m, b + m};
}

Extent extent_of(const std::vector<Eigen::Vector2d>& v, double margin) {
  if (v.empty()) return {};
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector2d& p : v) {
    if (!p.allFinite()) throw draw::DrawError("a point to draw is not finite");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {{lo.x() - margin, hi.x() + margin}, {lo.y() - margin, hi.y() + margin}};
}

draw::Plot equal_aspect_page(draw::Range x, draw::Range y, double data_width,
                             const std::function<void(draw::Plot&)>& draw) {
  if (!(data_width >= 16 && data_width <= 8000)) {
    throw draw::DrawError(
        format("a picture's data must be 16 to 8000 pixels across, not %.0f", data_width));
  }
  constexpr int kTall = 16000;  // so that the width, not the height, sets the scale
  const int guess = static_cast<int>(std::ceil(data_width)) + 400;
  draw::Plot probe(guess, kTall, x, y, true);
  draw(probe);
  const double measured = probe.to_pixel({x.hi, y.lo}).x - probe.to_pixel({x.lo, y.lo}).x;
  draw::Plot page(static_cast<int>(std::lround(guess - measured + data_width)), kTall, x, y, true);
  draw(page);
  page.fit_height();
  return page;
}

TableGeometry in_edge_frame(const TableGeometry& t) {
  TableGeometry local = t;
  local.centre = {0, t.width / 2};
  local.yaw = 0;
  return local;
}

}  // namespace arplan::learning::pictures
