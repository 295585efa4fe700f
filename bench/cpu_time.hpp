// What the C++ benchmarks time with: this thread's CPU time, which other users of the shared
// machine do not inflate, per call of a function, and the median of rounds.
#pragma once

#include <time.h>

#include <algorithm>
#include <vector>

namespace arplan::bench {

inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds per call of `f`, over `calls` calls.
template <typename F>
double cpu_per_call(int calls, F f) {
  const double t0 = thread_cpu_seconds();
  for (int i = 0; i < calls; ++i) f();
  return (thread_cpu_seconds() - t0) / calls;
}

inline double median(std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  return xs[xs.size() / 2];
}

}  // namespace arplan::bench
