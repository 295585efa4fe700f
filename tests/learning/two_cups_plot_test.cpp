// The two-cup experiment's plot read back: both plans' means where the data puts them, a square
// where the transformation applied and a cross where the plan was left alone, the paper's
// figures as dashed lines, and one distance or bad data handled.
#include "learning/two_cups_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "picture_files.hpp"

namespace arplan::learning {
namespace {

using namespace draw::testing;

const std::vector<TwoCupsPlotRow> kRows = {
    {0.20, 50, 1, 35, 0.4, true, 1e-6},
    {0.40, 51, 1, 35, 0.4, true, 1e-6},
    {0.60, 52, 0.5, 52, 0.5, false, 1, true, 28, 0.3},
};

TEST(TwoCupsPlot, DrawsBothPlansAndMarksWhereTheTransformationApplied) {
  PictureDir dir("arplan-two-cups-plot");
  const draw::Plot p = two_cups_plot(kRows, {}, 10);
  p.save(dir.file("two-cups.png"));
  const Png png(dir.file("two-cups.png"));
  ASSERT_TRUE(png.ok());
  EXPECT_TRUE(png.near(p.to_pixel({20, 50}), draw::colours::blue, 2)) << "default at 20 cm";
  EXPECT_TRUE(png.near(p.to_pixel({60, 52}), draw::colours::blue, 4)) << "default at 60 cm";
  // Squares (green) where it applied, a red cross where the plan was left alone.
  EXPECT_TRUE(png.near(p.to_pixel({20, 35}), draw::colours::green, 2)) << "transformed at 20";
  EXPECT_TRUE(png.near(p.to_pixel({40, 35}), draw::colours::green, 2)) << "transformed at 40";
  EXPECT_TRUE(png.near(p.to_pixel({60, 52}), draw::colours::red, 3)) << "left alone at 60";
  EXPECT_FALSE(png.near(p.to_pixel({20, 35}), draw::colours::red, 3));
  // The candidate turned down at 60 cm, in grey.
  EXPECT_TRUE(png.near(p.to_pixel({60, 28}), draw::colours::grey, 2));
  EXPECT_FALSE(png.near(p.to_pixel({40, 28}), draw::colours::grey, 2));
  // The curve of the transformed plan climbs between 40 and 60 cm.
  EXPECT_TRUE(png.near(p.to_pixel({50, (35 + 52) / 2.0}), draw::colours::green, 2, 40));
  // The paper's 32 s, dashed, up to 45 cm and not beyond; its 48 s all the way.
  bool dashes_at_32 = false;
  for (double x = 20; x <= 44 && !dashes_at_32; x += 0.5) {
    dashes_at_32 = png.near(p.to_pixel({x, 32}), draw::colours::green, 1, 60);
  }
  EXPECT_TRUE(dashes_at_32);
  for (double x = 47; x <= 62; x += 0.5) {
    EXPECT_FALSE(png.near(p.to_pixel({x, 32}), draw::colours::green, 1, 60)) << x;
  }
  bool dashes_at_48 = false;
  for (double x = 50; x <= 58 && !dashes_at_48; x += 0.5) {
    dashes_at_48 = png.near(p.to_pixel({x, 48}), draw::colours::blue, 1, 60);
  }
  EXPECT_TRUE(dashes_at_48);
}

TEST(TwoCupsPlot, DrawsASingleDistance) {
  PictureDir dir("arplan-two-cups-plot-one");
  const draw::Plot p = two_cups_plot({kRows[0]}, {}, 3);
  p.save(dir.file("one.png"));
  const Png png(dir.file("one.png"));
  ASSERT_TRUE(png.ok());
  EXPECT_TRUE(png.near(p.to_pixel({20, 35}), draw::colours::green, 2));
}

TEST(TwoCupsPlot, RejectsNoRowsAndNonFiniteData) {
  EXPECT_THROW(two_cups_plot({}, {}, 10), draw::DrawError);
  std::vector<TwoCupsPlotRow> bad = kRows;
  bad[1].transformed_mean = NAN;
  EXPECT_THROW(two_cups_plot(bad, {}, 10), draw::DrawError);
}

}  // namespace
}  // namespace arplan::learning
