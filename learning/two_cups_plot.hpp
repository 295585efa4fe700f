// The plot of the paper's two-cup experiment (`rpl experiment two-cups`): the default plan's and
// the transformed plan's mean durations over the distance between the cups, with their spread,
// the distances where the transformation applied, and the paper's figures for comparison. The
// data is plain numbers, so the plot knows nothing of the planner that produced them.
#pragma once

#include <string>
#include <vector>

#include "draw/plot.hpp"

namespace arplan::learning {

struct TwoCupsPlotRow {
  double distance = 0;                              // m, between the cups
  double default_mean = 0, default_sd = 0;          // s, the default plan's durations
  double transformed_mean = 0, transformed_sd = 0;  // s, the plan the planner left
  bool applied = false;                             // whether a transformation was kept
  double p_value = 1;                               // Welch's t-test, default against transformed
  // A candidate the planner projected and turned down (slower, or succeeding less often).
  bool rejected_candidate = false;
  double candidate_mean = 0, candidate_success = 0;  // s, and a rate in [0, 1]
};

// What the paper reports: about `default_seconds` for the default plan at every distance, and
// about `transformed_seconds` for the transformed one up to `cut_off` metres, no transformation
// beyond.
struct TwoCupsPaperFigures {
  double default_seconds = 48, transformed_seconds = 32, cut_off = 0.45;
};

// The plot (save it with `save(path)`: PNG or SVG by the extension); draw::DrawError for no
// rows or a non-finite number.
draw::Plot two_cups_plot(const std::vector<TwoCupsPlotRow>& rows, const TwoCupsPaperFigures& paper,
                         int seeds);

}  // namespace arplan::learning
