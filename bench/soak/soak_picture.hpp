// The soak's curves as pictures: resident memory against the work done, one plot per
// workload side by side, and the open file descriptors and memory mappings the same way.
#pragma once

#include <string>
#include <vector>

#include "bench/soak/process_probe.hpp"

namespace arplan::soak {

// Writes the memory curves to `memory_png` and the descriptor and mapping counts to
// `handles_png`, a dashed line at each series' end of warm-up (`warmed_up`, one per series,
// where the check's baseline is); `note` says how the run was made.
void draw_soak(const std::vector<SoakSeries>& series, const std::vector<double>& warmed_up,
               const std::string& memory_png, const std::string& handles_png,
               const std::string& note);

}  // namespace arplan::soak
