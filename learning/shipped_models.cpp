// The models of learning/models/, compiled in so that ARPLACE works without learning first.
#include "learning/gsm.hpp"

namespace arplan::learning {

extern const char* const kShippedGsmLeft;
extern const char* const kShippedGsmRight;

const Gsm& shipped_gsm(Arm arm) {
  // Parsed on first use; a parse error here is a build fault, so it is left to propagate.
  static const Gsm left = parse_gsm(kShippedGsmLeft, "learning/models/left.gsm.json (compiled in)");
  static const Gsm right =
      parse_gsm(kShippedGsmRight, "learning/models/right.gsm.json (compiled in)");
  return arm == Arm::Left ? left : right;
}

}  // namespace arplan::learning
