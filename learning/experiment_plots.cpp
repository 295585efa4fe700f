#include "learning/experiment_plots.hpp"

#include <algorithm>
#include <cstdio>

#include "draw/plot.hpp"

namespace arplan::learning {

namespace {

std::string fixed(double v, int decimals) {
  char s[32];
  std::snprintf(s, sizeof s, "%.*f", decimals, v);
  return s;
}

}  // namespace

void plot_joint_distance(const std::vector<JointDistanceRow>& rows, double threshold,
                         const std::string& path) {
  double lo = 20, hi = 60;
  for (const JointDistanceRow& r : rows) {
    lo = std::min(lo, r.distance * 100);
    hi = std::max(hi, r.distance * 100);
  }
  draw::Plot plot(900, 480, {lo - 2.5, hi + 2.5}, {0, 1.05});
  plot.title("Best joint place for two cups, one in each hand");
  plot.x_label("distance between the cups (cm)");
  plot.y_label("probability of grasping both");
  plot.axes();
  std::vector<draw::Point> curve;
  for (const JointDistanceRow& r : rows) curve.push_back({r.distance * 100, r.best.probability});
  plot.horizontal_line(threshold, {draw::colours::red, 1.5, true},
                       "threshold " + fixed(threshold, 2));
  plot.polyline(curve, {draw::colours::blue, 2.0, false});
  plot.markers(curve, draw::Marker::Dot, draw::colours::blue, 7);
  plot.legend({{"best joint probability", draw::colours::blue, true},
               {"threshold for the plan transformation", draw::colours::red, true}});
  plot.save(path);
}

void plot_pla4man_vs_fixed(const std::vector<Pla4manLevel>& levels, const std::string& path) {
  double hi = 1;
  for (const Pla4manLevel& l : levels) hi = std::max(hi, l.sigma * 100);
  draw::Plot plot(900, 480, {-0.5, hi + 0.5}, {0, 1.1});
  plot.title("PLA4MAN versus FIXED under cup-pose uncertainty");
  plot.x_label("standard deviation of the cup's observed position (cm)");
  plot.y_label("grasp success rate");
  plot.axes();
  std::vector<draw::Point> pla4man, fixed_offset;
  for (const Pla4manLevel& l : levels) {
    pla4man.push_back({l.sigma * 100, l.pla4man_rate()});
    fixed_offset.push_back({l.sigma * 100, l.fixed_rate()});
  }
  plot.polyline(pla4man, {draw::colours::green, 2.0, false});
  plot.markers(pla4man, draw::Marker::Dot, draw::colours::green, 7);
  plot.polyline(fixed_offset, {draw::colours::orange, 2.0, false});
  plot.markers(fixed_offset, draw::Marker::Square, draw::colours::orange, 7);
  for (const Pla4manLevel& l : levels) {
    const double top = std::max(l.pla4man_rate(), l.fixed_rate());
    const std::string p = l.p_value < 0.001 ? "p < 0.001" : "p = " + fixed(l.p_value, 3);
    plot.text({l.sigma * 100 - 0.3, std::min(top + 0.04, 1.06)}, p, 10);
  }
  plot.legend({{"PLA4MAN (best pose of the ARPLACE)", draw::colours::green, true},
               {"FIXED (one best offset)", draw::colours::orange, true}});
  plot.save(path);
}

}  // namespace arplan::learning
