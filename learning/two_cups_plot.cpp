#include "learning/two_cups_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace arplan::learning {

namespace {

// A vertical bar of ±sd about the mean at x, with short caps.
void error_bar(draw::Plot& plot, double x, double mean, double sd, draw::Colour colour) {
  if (!(sd > 0)) return;
  const draw::Stroke stroke{colour, 1.5, false};
  plot.polyline({{x, mean - sd}, {x, mean + sd}}, stroke);
  for (double y : {mean - sd, mean + sd}) plot.polyline({{x - 0.5, y}, {x + 0.5, y}}, stroke);
}

std::string p_label(double p) {
  if (p < 0.001) return "p<0.001";
  char t[32];
  std::snprintf(t, sizeof t, "p=%.3f", p);
  return t;
}

}  // namespace

draw::Plot two_cups_plot(const std::vector<TwoCupsPlotRow>& rows, const TwoCupsPaperFigures& paper,
                         int seeds) {
  if (rows.empty()) throw draw::DrawError("the two-cup plot needs at least one distance");
  double lo = rows.front().distance * 100, hi = lo, top = paper.default_seconds;
  for (const TwoCupsPlotRow& r : rows) {
    lo = std::min(lo, r.distance * 100);
    hi = std::max(hi, r.distance * 100);
    top = std::max({top, r.default_mean + r.default_sd, r.transformed_mean + r.transformed_sd});
  }
  draw::Plot plot(960, 520, {lo - 2.5, hi + 2.5}, {0, top * 1.15});
  plot.title("Picking up two cups: the default plan and the transformed one");
  plot.x_label("distance between the cups (cm)");
  plot.y_label("plan duration (s)");
  plot.axes();

  // The paper's figures, dashed, under ours.
  const draw::Stroke paper_default{draw::colours::blue, 1.2, true};
  const draw::Stroke paper_transformed{draw::colours::green, 1.2, true};
  plot.polyline({{lo - 2.5, paper.default_seconds}, {hi + 2.5, paper.default_seconds}},
                paper_default);
  const double cut = std::min(paper.cut_off * 100, hi + 2.5);
  if (cut > lo - 2.5) {
    plot.polyline({{lo - 2.5, paper.transformed_seconds}, {cut, paper.transformed_seconds}},
                  paper_transformed);
  }

  std::vector<draw::Point> defaults, transformed, applied, left_alone;
  for (const TwoCupsPlotRow& r : rows) {
    const double x = r.distance * 100;
    defaults.push_back({x, r.default_mean});
    transformed.push_back({x, r.transformed_mean});
    (r.applied ? applied : left_alone).push_back({x, r.transformed_mean});
    error_bar(plot, x - 0.4, r.default_mean, r.default_sd, draw::colours::blue);
    error_bar(plot, x + 0.4, r.transformed_mean, r.transformed_sd, draw::colours::green);
    if (r.rejected_candidate) {
      plot.markers({{x, r.candidate_mean}}, draw::Marker::Plus, draw::colours::grey, 9);
      plot.text({x + 0.8, r.candidate_mean - top * 0.01},
                std::to_string(static_cast<int>(std::lround(100 * r.candidate_success))) + " % ok",
                10, draw::colours::grey);
    }
    if (r.applied) {
      plot.text({x, r.transformed_mean + r.transformed_sd + top * 0.03}, p_label(r.p_value), 10,
                draw::colours::black, draw::Align::Centre);
    }
  }
  if (rows.size() > 1) {
    plot.polyline(defaults, {draw::colours::blue, 2.0, false});
    plot.polyline(transformed, {draw::colours::green, 2.0, false});
  }
  plot.markers(defaults, draw::Marker::Dot, draw::colours::blue, 7);
  if (!applied.empty()) plot.markers(applied, draw::Marker::Square, draw::colours::green, 8);
  if (!left_alone.empty()) plot.markers(left_alone, draw::Marker::Cross, draw::colours::red, 9);

  plot.legend({{"default plan (ours)", draw::colours::blue, true},
               {"plan after planning (ours)", draw::colours::green, true},
               {"square: transformation applied", draw::colours::green, false},
               {"cross: plan left alone", draw::colours::red, false},
               {"plus: a candidate turned down", draw::colours::grey, false},
               {"dashed: the paper's figures", draw::colours::grey, true}});
  plot.note(std::to_string(seeds) + " seeds per distance; bars: +/- 1 sd");
  plot.note("p: Welch's t-test, default against transformed");
  return plot;
}

}  // namespace arplan::learning
