// The significance test of the paper's Fig. 10: Pearson's chi-squared test on a 2 x 2 table of
// successes and failures of two methods.
#pragma once

namespace arplan::learning {

struct ChiSquare {
  double statistic = 0;
  double p_value = 1;  // one degree of freedom
};

// `a` of `n_a` trials succeeded for one method, `b` of `n_b` for the other. Without Yates'
// correction, as a plain χ² test; a table with an empty row or column (both methods always or
// never succeed) has no evidence either way: statistic 0, p = 1.
ChiSquare chi_square_2x2(int a, int n_a, int b, int n_b);

}  // namespace arplan::learning
