#include "learning/statistics.hpp"

#include <cmath>
#include <stdexcept>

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

namespace arplan::learning {

namespace {

// The continued fraction I_x(a, b) = x^a (1-x)^b / (a B(a, b)) / g with
// g = 1 + d_1 / (1 + d_2 / (1 + ...)), whose terms alternate between the odd form
// d_{2m+1} = -(a+m)(a+b+m)x / ((a+2m)(a+2m+1)) and the even form d_{2m} = m(b-m)x /
// ((a+2m-1)(a+2m)). g is evaluated front to back by Lentz's method, which needs no guess of how
// many terms it takes. It converges fast for x < (a+1)/(a+b+2); the caller uses the symmetry
// I_x(a, b) = 1 - I_{1-x}(b, a) above that.
double beta_continued_fraction(double x, double a, double b) {
  constexpr double kTiny = 1e-300, kEpsilon = 1e-15;
  constexpr int kMaxTerms = 20000;
  double g = 1, c = 1, d = 0;
  for (int k = 1; k <= kMaxTerms; ++k) {
    const double term =
        k % 2 == 1 ? -(a + (k - 1) / 2) * (a + b + (k - 1) / 2) * x / ((a + (k - 1)) * (a + k))
                   : (k / 2) * (b - k / 2) * x / ((a + k - 1) * (a + k));
    d = 1 + term * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    d = 1 / d;
    c = 1 + term / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    const double step = c * d;
    g *= step;
    if (std::fabs(step - 1) < kEpsilon) break;
  }
  return 1 / g;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double variance_of(const std::vector<double>& v, double mean) {
  double s = 0;
  for (double x : v) s += (x - mean) * (x - mean);
  return s / static_cast<double>(v.size() - 1);
}

}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  if (!(a > 0) || !(b > 0) || !(x >= 0 && x <= 1) || !std::isfinite(a) || !std::isfinite(b)) {
    throw std::invalid_argument("regularized_incomplete_beta: needs a, b > 0 and x in [0, 1]");
  }
  if (x == 0 || x == 1) return x;
  // x^a (1-x)^b / (a B(a, b)) in logarithms, so large a and b do not overflow.
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1) / (a + b + 2)) return std::exp(log_front) * beta_continued_fraction(x, a, b) / a;
  return 1 - std::exp(log_front) * beta_continued_fraction(1 - x, b, a) / b;
}

double student_t_cdf(double t, double df) {
  if (!(df > 0)) throw std::invalid_argument("student_t_cdf: the degrees of freedom must be > 0");
  if (std::isnan(t)) return t;
  if (std::isinf(t)) return t > 0 ? 1 : 0;
  // P(|T| > |t|) = I_{df/(df+t²)}(df/2, 1/2); each tail holds half of it.
  const double tails = regularized_incomplete_beta(df / (df + t * t), df / 2, 0.5);
  return t > 0 ? 1 - tails / 2 : tails / 2;
}

WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) {
    throw std::invalid_argument("welch_t_test: each sample needs at least two values");
  }
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double ma = mean_of(a), mb = mean_of(b);
  const double ea = variance_of(a, ma) / na, eb = variance_of(b, mb) / nb;  // squared errors
  WelchTest w;
  if (ea + eb == 0) {
    w.df = na + nb - 2;
    w.t = ma == mb ? 0 : std::copysign(INFINITY, ma - mb);
    w.p_value = ma == mb ? 1 : 0;
    return w;
  }
  w.t = (ma - mb) / std::sqrt(ea + eb);
  w.df = (ea + eb) * (ea + eb) / (ea * ea / (na - 1) + eb * eb / (nb - 1));
  w.p_value = 2 * student_t_cdf(-std::fabs(w.t), w.df);
  return w;
}

}  // namespace arplan::learning
