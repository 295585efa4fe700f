// The learning statistics as `rpl learn` prints them: ours beside the paper's (its Section VI).
#pragma once

#include <string>

#include "learning/gsm.hpp"

namespace arplan::learning {

// A table of lines, each indented by two spaces, then the notes.
std::string statistics_report(const LearningStats& stats, int kept_modes);

}  // namespace arplan::learning
