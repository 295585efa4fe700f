// The soak's curves as pictures: resident memory against the work done, one plot per
// workload side by side, and the open file descriptors and memory mappings the same way.
#pragma once

#include <string>
#include <vector>

#include "bench/soak/process_probe.hpp"

namespace arplan::soak {

// Writes the memory curves to `memory_png` and the descriptor and mapping counts to
// `handles_png`; `note` says how the run was made.
void draw_soak(const std::vector<SoakSeries>& series, const std::string& memory_png,
               const std::string& handles_png, const std::string& note);

}  // namespace arplan::soak
