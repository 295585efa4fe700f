// The paper's FIXED baseline ("well-in-reach"): always stand at one offset from the object, the
// offset "with the best possible overall performance". It is found from the same experience
// the GSM is learned from, not picked by hand.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace arplan::learning {

// One episode of the experience: the base goal relative to the cup, in the table-edge frame.
struct OffsetSample {
  Eigen::Vector2d offset{0, 0};
  bool success = false;
};

struct FixedOffset {
  Eigen::Vector2d offset{0, 0};  // robot minus cup, edge frame
  double success_rate = 0;       // of the episodes pooled around it
  int episodes = 0;
};

// Episodes are binned by offset into `bin`-sized cells pooled with their eight neighbours, so
// each rate rests on a few dozen episodes; the cell whose pooled rate has the highest Wilson
// lower bound wins (more episodes break ties, then the lower cell index). Throws
// std::invalid_argument on an empty set or one without a success.
FixedOffset best_fixed_offset(const std::vector<OffsetSample>& experience, double bin = 0.05);

}  // namespace arplan::learning
