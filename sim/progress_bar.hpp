// The progress bar of the long sim and learning commands: on stderr, and only when that is a
// terminal, so logs and pipes get no carriage returns.
#pragma once

#include <functional>
#include <iosfwd>

namespace arplan::sim {

// A callback that redraws `[#####     ] done/total` on `err`, ending the line when done; an empty
// one unless `err` is std::cerr on a terminal.
std::function<void(int done, int total)> terminal_progress(std::ostream& err);

}  // namespace arplan::sim
