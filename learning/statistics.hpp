// The significance tests of the experiments: Pearson's chi-squared test on a 2 x 2 table of
// successes and failures of two methods (the paper's Fig. 10), and Welch's two-sample t-test on
// two plans' durations (the two-cup experiment), with the distributions they need.
#pragma once

#include <vector>

namespace arplan::learning {

struct ChiSquare {
  double statistic = 0;
  double p_value = 1;  // one degree of freedom
};

// `a` of `n_a` trials succeeded for one method, `b` of `n_b` for the other. Without Yates'
// correction, as a plain χ² test; a table with an empty row or column (both methods always or
// never succeed) has no evidence either way: statistic 0, p = 1.
ChiSquare chi_square_2x2(int a, int n_a, int b, int n_b);

// The regularized incomplete beta function I_x(a, b), for a, b > 0 and x in [0, 1];
// std::invalid_argument outside that domain.
double regularized_incomplete_beta(double x, double a, double b);

// P(T <= t) for Student's t distribution with `df` > 0 degrees of freedom (not necessarily
// whole, as Welch's test needs).
double student_t_cdf(double t, double df);

struct WelchTest {
  double t = 0;        // (mean a - mean b) / its standard error
  double df = 0;       // the Welch-Satterthwaite degrees of freedom
  double p_value = 1;  // two-sided
};

// Welch's two-sample t-test: whether the means of `a` and `b` differ, without assuming equal
// variances. Each sample needs at least two values (std::invalid_argument otherwise). Samples
// without spread are a limit case: equal means give t = 0 and p = 1, different ones an infinite
// t and p = 0.
WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace arplan::learning
