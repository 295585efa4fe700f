// `rpl experiment NAME ...`, the paper's Section VII experiments (rpl reaches it through the
// learning module):
//   joint-distance     [--world W] [--gsm FILE --gsm FILE] [--cup-sigma S] [--threshold P]
//   [--samples N]
//                      [--seed S] [--png FILE]
//       the best joint probability of two cups 20-60 cm apart in 5 cm steps, as a table and a plot
//   pla4man-vs-fixed   [--world W] [--arm left|right] [--gsm FILE] [--episodes N] [--seed S]
//                      [--threads N] [--sigmas S1,S2,...] [--png FILE]
//       Fig. 10: success rates of PLA4MAN and FIXED at growing cup-pose uncertainty, with χ²
//       p-values
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace arplan::learning {

// `args` excludes "experiment". 0 on success, 1 when the run failed (a bad file, an unwritable
// output), 2 for a usage error.
int run_experiment_command(const std::vector<std::string>& args, std::ostream& out,
                           std::ostream& err);

}  // namespace arplan::learning
