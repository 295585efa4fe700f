#include "learning/statistics.hpp"

#include <cmath>

namespace arplan::learning {

ChiSquare chi_square_2x2(int a, int n_a, int b, int n_b) {
  const double n = n_a + n_b;
  const double successes = a + b, failures = n - successes;
  if (n_a <= 0 || n_b <= 0 || successes <= 0 || failures <= 0) return {};
  const double observed[2][2] = {{double(a), double(n_a - a)}, {double(b), double(n_b - b)}};
  const double rows[2] = {double(n_a), double(n_b)};
  const double cols[2] = {successes, failures};
  ChiSquare c;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double expected = rows[i] * cols[j] / n;
      c.statistic += (observed[i][j] - expected) * (observed[i][j] - expected) / expected;
    }
  }
  // With one degree of freedom the χ² survival function is erfc(sqrt(x / 2)).
  c.p_value = std::erfc(std::sqrt(c.statistic / 2));
  return c;
}

}  // namespace arplan::learning
