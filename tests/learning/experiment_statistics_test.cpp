// The χ² test and the FIXED baseline's offset, on tables and experience whose answers are known.
#include <gtest/gtest.h>

#include "learning/fixed_offset.hpp"
#include "learning/statistics.hpp"

namespace arplan::learning {
namespace {

TEST(ChiSquare, MatchesAHandComputedTable) {
  // 180/200 against 150/200: expected 165 and 35 per row, so χ² = 2 (15²/165 + 15²/35).
  const ChiSquare c = chi_square_2x2(180, 200, 150, 200);
  EXPECT_NEAR(c.statistic, 2 * (225.0 / 165 + 225.0 / 35), 1e-9);
  EXPECT_LT(c.p_value, 0.001);  // above χ²(1)'s 0.1 % critical value, 10.83
  EXPECT_GT(c.p_value, 1e-5);
}

TEST(ChiSquare, CriticalValueGivesFivePercent) {
  // 3.841 is χ²(1)'s 5 % critical value; 120/200 against 101/200 comes close to it.
  const ChiSquare c = chi_square_2x2(120, 200, 101, 200);
  EXPECT_NEAR(c.statistic, 3.65, 0.01);
  EXPECT_GT(c.p_value, 0.05);
  EXPECT_LT(c.p_value, 0.06);
}

TEST(ChiSquare, EqualRatesAndDegenerateTablesShowNoDifference) {
  EXPECT_NEAR(chi_square_2x2(50, 100, 50, 100).p_value, 1.0, 1e-12);
  EXPECT_EQ(chi_square_2x2(200, 200, 200, 200).p_value, 1.0);  // both always succeed
  EXPECT_EQ(chi_square_2x2(0, 200, 0, 200).p_value, 1.0);
  EXPECT_EQ(chi_square_2x2(0, 0, 5, 10).p_value, 1.0);
}

TEST(FixedOffset, PicksTheRegionWhereMostEpisodesSucceed) {
  std::vector<OffsetSample> experience;
  // A grid of offsets; success only within 12 cm of (0.15, -0.55).
  for (int ix = -20; ix <= 20; ++ix) {
    for (int iy = -30; iy <= -5; ++iy) {
      const Eigen::Vector2d o(ix * 0.025, iy * 0.025);
      experience.push_back({o, (o - Eigen::Vector2d(0.15, -0.55)).norm() < 0.12});
    }
  }
  const FixedOffset best = best_fixed_offset(experience);
  EXPECT_NEAR(best.offset.x(), 0.15, 0.051);
  EXPECT_NEAR(best.offset.y(), -0.55, 0.051);
  EXPECT_DOUBLE_EQ(best.success_rate, 1.0);
  EXPECT_GE(best.episodes, 9);
}

TEST(FixedOffset, ALuckyLoneEpisodeDoesNotWin) {
  std::vector<OffsetSample> experience;
  for (int k = 0; k < 40; ++k) experience.push_back({{0.0, -0.5 + 0.001 * (k % 5)}, k % 10 != 0});
  experience.push_back({{0.6, -0.9}, true});  // one success far away, alone in its cells
  const FixedOffset best = best_fixed_offset(experience);
  EXPECT_NEAR(best.offset.y(), -0.5, 0.051);
  EXPECT_EQ(best.episodes, 40);
}

TEST(FixedOffset, RefusesExperienceWithoutSuccess) {
  EXPECT_THROW(best_fixed_offset({}), std::invalid_argument);
  EXPECT_THROW(best_fixed_offset({{{0, -0.5}, false}}), std::invalid_argument);
}

}  // namespace
}  // namespace arplan::learning
