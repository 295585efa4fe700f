// What a soak watches of its own process: resident memory, open file descriptors and memory
// mappings, read from /proc/self, and the check that none of them grows once warmed up.
#pragma once

#include <string>
#include <vector>

namespace arplan::soak {

struct ProcessSample {
  long rss_kb = 0;   // resident set, /proc/self/statm
  int fds = 0;       // entries of /proc/self/fd, less the one the count itself opens
  int mappings = 0;  // lines of /proc/self/maps
};

ProcessSample sample_process();

// One sample taken after `step` units of work (runs, tasks, simulated seconds).
struct SoakPoint {
  double step = 0;
  ProcessSample sample;
};

struct SoakSeries {
  std::string name;  // e.g. "projections"
  std::string unit;  // what a step counts, e.g. "runs"
  std::vector<SoakPoint> points;
};

// The verdict on a series: resident memory at the last sample exceeds the first sample taken at
// or after `warmed_up` by at most `rss_growth` (0.05 is 5 %), and the last sample has no more
// file descriptors or mappings than that one. `message` gives the figures either way.
struct SoakVerdict {
  bool ok = false;
  std::string message;
};

SoakVerdict check_flat(const SoakSeries& series, double warmed_up, double rss_growth);

}  // namespace arplan::soak
