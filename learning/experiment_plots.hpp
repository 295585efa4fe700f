// The experiments' plots, as the paper draws them: the joint-distance curve with its threshold,
// and Fig. 10's success rates of PLA4MAN and FIXED with the χ² p-values. PNG or SVG by extension.
#pragma once

#include <string>
#include <vector>

#include "learning/joint_distance.hpp"
#include "learning/pla4man_experiment.hpp"

namespace arplan::learning {

void plot_joint_distance(const std::vector<JointDistanceRow>& rows, double threshold,
                         const std::string& path);

void plot_pla4man_vs_fixed(const std::vector<Pla4manLevel>& levels, const std::string& path);

}  // namespace arplan::learning
