#include <gtest/gtest.h>

#include <cmath>

#include "draw/plot.hpp"

namespace arplan::draw {
namespace {

TEST(ColourScale, RunsFromRedThroughYellowToGreen) {
  const Colour lo = probability_colour(0), mid = probability_colour(0.5),
               hi = probability_colour(1);
  EXPECT_GT(lo.r, 0.8);
  EXPECT_LT(lo.g, 0.3);
  EXPECT_GT(mid.r, 0.9);
  EXPECT_GT(mid.g, 0.8);
  EXPECT_LT(mid.b, 0.5);
  EXPECT_LT(hi.r, 0.2);
  EXPECT_GT(hi.g, 0.5);
}

TEST(ColourScale, ClampsOutsideZeroToOneAndNaN) {
  EXPECT_DOUBLE_EQ(probability_colour(-3).r, probability_colour(0).r);
  EXPECT_DOUBLE_EQ(probability_colour(7).g, probability_colour(1).g);
  EXPECT_DOUBLE_EQ(probability_colour(NAN).r, probability_colour(0).r);
}

TEST(ColourScale, GreenGrowsSteadilyUpToYellow) {
  for (int i = 0; i < 10; ++i) {
    EXPECT_LT(probability_colour(i * 0.05).g, probability_colour((i + 1) * 0.05).g) << i;
  }
}

TEST(SeriesColours, CycleAndDiffer) {
  const Colour a = series_colour(0), b = series_colour(1);
  EXPECT_NE(a.r + 2 * a.g + 4 * a.b, b.r + 2 * b.g + 4 * b.b);
  EXPECT_DOUBLE_EQ(series_colour(10).r, a.r);
  EXPECT_DOUBLE_EQ(series_colour(-1).r, series_colour(9).r);
}

}  // namespace
}  // namespace arplan::draw
