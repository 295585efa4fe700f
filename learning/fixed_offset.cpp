#include "learning/fixed_offset.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace arplan::learning {

namespace {

// The lower end of the 95 % Wilson score interval: a rate that a handful of episodes cannot
// inflate, so one lucky success does not outrank forty episodes at 90 %.
double wilson_lower_bound(int successes, int episodes) {
  constexpr double z = 1.96;
  const double n = episodes, p = successes / n;
  const double centre = p + z * z / (2 * n);
  const double spread = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  return (centre - spread) / (1 + z * z / n);
}

}  // namespace

FixedOffset best_fixed_offset(const std::vector<OffsetSample>& experience, double bin) {
  if (!(bin > 0)) throw std::invalid_argument("the offset bin must be positive");
  struct Tally {
    int episodes = 0, successes = 0;
  };
  std::map<std::pair<long, long>, Tally> cells;
  bool any_success = false;
  for (const OffsetSample& s : experience) {
    if (!s.offset.allFinite()) continue;
    Tally& t = cells[{std::lround(s.offset.x() / bin), std::lround(s.offset.y() / bin)}];
    ++t.episodes;
    t.successes += s.success;
    any_success |= s.success;
  }
  if (!any_success) {
    throw std::invalid_argument(
        "the experience holds no successful episode to take an offset from");
  }
  FixedOffset best;
  double best_bound = -1;
  for (const auto& [key, unused] : cells) {
    Tally pooled;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = cells.find({key.first + dx, key.second + dy});
        if (it == cells.end()) continue;
        pooled.episodes += it->second.episodes;
        pooled.successes += it->second.successes;
      }
    }
    const double bound = wilson_lower_bound(pooled.successes, pooled.episodes);
    if (bound > best_bound || (bound == best_bound && pooled.episodes > best.episodes)) {
      best_bound = bound;
      best.success_rate = static_cast<double>(pooled.successes) / pooled.episodes;
      best.episodes = pooled.episodes;
      best.offset = {key.first * bin, key.second * bin};
    }
  }
  return best;
}

}  // namespace arplan::learning
