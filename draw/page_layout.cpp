#include "draw/page_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace arplan::draw {

namespace {

constexpr double kColourBarWidth = 76;  // the bar, its tick labels and its turned label

}  // namespace

Frame layout_page(const PageParts& p) {
  Frame f;
  f.left = 14 + (p.axes ? 46 : 0) + (p.y_label ? 20 : 0);
  f.top = p.title ? 38 : 14;
  f.bottom = p.height - (14 + (p.axes ? 18 : 0) + (p.x_label ? 22 : 0));
  double right = p.width - 16;
  if (p.side_panel > 0) right -= p.side_panel + 18;
  if (p.colour_bar) right -= kColourBarWidth;
  f.right = std::max(f.left + 1, right);
  f.bottom = std::max(f.top + 1, f.bottom);
  f.colour_bar_left = f.right + 18;
  f.side_panel_left = f.right + 18 + (p.colour_bar ? kColourBarWidth : 0);
  f.x = p.x;
  f.y = p.y;
  if (p.equal_aspect) {
    const double sx = (f.right - f.left) / (p.x.hi - p.x.lo);
    const double sy = (f.bottom - f.top) / (p.y.hi - p.y.lo);
    const double s = std::min(sx, sy);
    const double half_x = (f.right - f.left) / s / 2, half_y = (f.bottom - f.top) / s / 2;
    const double cx = (p.x.lo + p.x.hi) / 2, cy = (p.y.lo + p.y.hi) / 2;
    f.x = {cx - half_x, cx + half_x};
    f.y = {cy - half_y, cy + half_y};
  }
  return f;
}

Ticks round_ticks(Range r, double pixels, double spacing) {
  const double span = r.hi - r.lo;
  const double wanted = std::max(2.0, pixels / spacing);
  const double raw = span / wanted;
  const double magnitude = std::pow(10, std::floor(std::log10(raw)));
  const double n = raw / magnitude;
  const double step = (n < 1.5 ? 1 : n < 3 ? 2 : n < 7 ? 5 : 10) * magnitude;
  Ticks t;
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  for (double k = std::ceil(r.lo / step - 1e-9); k * step <= r.hi + 1e-9 * step; k += 1) {
    t.at.push_back(k * step);
  }
  return t;
}

std::string tick_label(double v, int decimals) {
  char s[64];
  std::snprintf(s, sizeof s, "%.*f", decimals, v);
  std::string label = s;
  // "-0.00" reads as a sign error on an axis.
  if (label.find_first_not_of("-0.") == std::string::npos && label[0] == '-') label.erase(0, 1);
  return label;
}

}  // namespace arplan::draw
