// Welch's t-test and the distributions under it, against closed forms, printed tables and R's
// output for a classic data set.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "learning/statistics.hpp"

namespace arplan::learning {
namespace {

TEST(IncompleteBeta, MatchesItsClosedForms) {
  for (double x : {0.0, 0.05, 0.3, 0.5, 0.77, 0.99, 1.0}) {
    EXPECT_NEAR(regularized_incomplete_beta(x, 2.5, 1), std::pow(x, 2.5), 1e-12) << x;
    EXPECT_NEAR(regularized_incomplete_beta(x, 1, 3.5), 1 - std::pow(1 - x, 3.5), 1e-12) << x;
    // I_x(1/2, 1/2) is the arcsine distribution.
    EXPECT_NEAR(regularized_incomplete_beta(x, 0.5, 0.5),
                2 / std::numbers::pi * std::asin(std::sqrt(x)), 1e-12)
        << x;
  }
  EXPECT_NEAR(regularized_incomplete_beta(0.5, 40, 40), 0.5, 1e-12);
  EXPECT_NEAR(regularized_incomplete_beta(0.3, 2, 3) + regularized_incomplete_beta(0.7, 3, 2), 1,
              1e-12);
}

TEST(IncompleteBeta, RejectsArgumentsOutsideItsDomain) {
  EXPECT_THROW(regularized_incomplete_beta(1.5, 1, 1), std::invalid_argument);
  EXPECT_THROW(regularized_incomplete_beta(0.5, 0, 1), std::invalid_argument);
  EXPECT_THROW(regularized_incomplete_beta(0.5, 1, -2), std::invalid_argument);
  EXPECT_THROW(regularized_incomplete_beta(NAN, 1, 1), std::invalid_argument);
}

TEST(StudentT, MatchesItsClosedForms) {
  for (double t : {-30.0, -2.0, -0.4, 0.0, 0.4, 1.0, 3.0, 30.0}) {
    // One degree of freedom: the Cauchy distribution.
    EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / std::numbers::pi, 1e-12) << t;
    // Two: 1/2 + t / (2 sqrt(2 + t²)).
    EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-12) << t;
  }
  EXPECT_EQ(student_t_cdf(INFINITY, 3), 1);
  EXPECT_EQ(student_t_cdf(-INFINITY, 3), 0);
  EXPECT_THROW(student_t_cdf(1, 0), std::invalid_argument);
}

TEST(StudentT, MatchesPrintedCriticalValues) {
  // Two-sided 5 % and 1 % points of the usual t table (three decimals, hence the tolerance).
  const struct {
    double df, t, upper;
  } table[] = {{1, 12.706, 0.975}, {5, 2.571, 0.975},  {5, 4.032, 0.995},  {10, 2.228, 0.975},
               {10, 1.812, 0.95},  {30, 2.042, 0.975}, {1e7, 1.960, 0.975}};
  for (const auto& row : table) {
    EXPECT_NEAR(student_t_cdf(row.t, row.df), row.upper, 1e-4) << row.df << " " << row.t;
    EXPECT_NEAR(student_t_cdf(-row.t, row.df), 1 - row.upper, 1e-4) << row.df << " " << row.t;
  }
}

TEST(WelchTest, MatchesRForTheSleepData) {
  // R: t.test(extra ~ group, data = sleep) gives t = -1.8608, df = 17.776, p-value = 0.07939.
  const std::vector<double> one = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
  const std::vector<double> two = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
  const WelchTest w = welch_t_test(one, two);
  EXPECT_NEAR(w.t, -1.8608, 5e-5);
  EXPECT_NEAR(w.df, 17.776, 5e-4);
  EXPECT_NEAR(w.p_value, 0.07939, 5e-6);
  EXPECT_NEAR(welch_t_test(two, one).p_value, w.p_value, 1e-15);  // two-sided
}

TEST(WelchTest, UnequalVariancesUseWelchSatterthwaite) {
  // means 3 and 6, variances 2.5 and 10: t = -3 / sqrt(2.5), df = 2.5² / (0.5²/4 + 2²/4).
  const WelchTest w = welch_t_test({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  EXPECT_NEAR(w.t, -3 / std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(w.df, 6.25 / (0.0625 + 1), 1e-12);
  EXPECT_NEAR(w.p_value, 2 * student_t_cdf(w.t, w.df), 1e-15);
  EXPECT_GT(w.p_value, 0.1);
  EXPECT_LT(w.p_value, 0.12);
}

TEST(WelchTest, SamplesWithoutSpreadAreLimitCases) {
  EXPECT_EQ(welch_t_test({48, 48, 48}, {48, 48}).p_value, 1);
  EXPECT_EQ(welch_t_test({48, 48, 48}, {48, 48}).t, 0);
  const WelchTest w = welch_t_test({48, 48}, {32, 32});
  EXPECT_EQ(w.p_value, 0);
  EXPECT_TRUE(std::isinf(w.t) && w.t > 0);
  EXPECT_LT(welch_t_test({48.1, 47.9, 48.0}, {32.2, 31.8, 32.0}).p_value, 1e-4);
}

TEST(WelchTest, NeedsTwoValuesPerSample) {
  EXPECT_THROW(welch_t_test({1}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(welch_t_test({1, 2}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace arplan::learning
