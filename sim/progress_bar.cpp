#include "sim/progress_bar.hpp"

#include <unistd.h>

#include <iostream>
#include <string>

namespace arplan::sim {

std::function<void(int, int)> terminal_progress(std::ostream& err) {
  if (&err != &std::cerr || !::isatty(STDERR_FILENO)) return {};
  return [&err](int done, int total) {
    constexpr int kWidth = 40;
    const int filled =
        total > 0 ? static_cast<int>(static_cast<long>(done) * kWidth / total) : kWidth;
    err << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] " << done
        << "/" << total << (done == total ? "\n" : "") << std::flush;
  };
}

}  // namespace arplan::sim
