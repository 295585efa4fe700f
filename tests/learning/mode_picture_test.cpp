// The PDM's pictures read back: the mean boundary and its modes where H̄ ± k·sqrt(λ)·P puts
// them, the reconstructed boundaries where the GSM puts them.
#include "learning/mode_picture.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/picture_marks.hpp"
#include "picture_files.hpp"
#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

using namespace testing;
using namespace draw::testing;

// circle_gsm's modes move the circle: mode 0 in x, mode 1 in y, by sqrt(1 / 20) per unit of
// weight; with lambda = 0.04 and 0.03 and k = 2 the circle moves 2 * 0.2 / sqrt(20) m in x and
// 2 * sqrt(0.03) / sqrt(20) m in y.
const double kShiftX = 2 * 0.2 / std::sqrt(20.0), kShiftY = 2 * std::sqrt(0.03) / std::sqrt(20.0);

TEST(ModePicture, DrawsTheMeanAndEachModePushedKStandardDeviationsEitherWay) {
  PictureDir dir("arplan-mode-picture");
  const Gsm g = circle_gsm(0.3, {0, -0.6});
  const draw::Plot p = mode_picture(g);
  p.save(dir.file("modes.png"));
  const Png png(dir.file("modes.png"));
  ASSERT_TRUE(png.ok());
  // The mean: a circle of 0.3 m round (0, -0.6), its points dotted.
  expect_colour(png.at(p.to_pixel({0.3, -0.6})), pictures::kInk, "the mean's first point");
  expect_colour(png.at(p.to_pixel({-0.3, -0.6})), pictures::kInk, "the mean's 11th point");
  const draw::Colour m1 = draw::series_colour(0), m2 = draw::series_colour(1);
  EXPECT_TRUE(png.near(p.to_pixel({0.3 + kShiftX, -0.6}), m1, 1)) << "mode 1, +2 sigma";
  EXPECT_TRUE(png.near(p.to_pixel({-0.3 - kShiftX, -0.6}), m1, 1)) << "mode 1, -2 sigma";
  EXPECT_TRUE(png.near(p.to_pixel({0, -0.3 + kShiftY}), m2, 1)) << "mode 2, +2 sigma";
  EXPECT_TRUE(png.near(p.to_pixel({0, -0.9 - kShiftY}), m2, 1)) << "mode 2, -2 sigma";
  expect_colour(png.at(p.to_pixel({0.5, 0.4})), draw::colours::table_wood, "the table");

  ModePictureOptions o;
  o.k = 3;
  const draw::Plot three = mode_picture(g, o);
  three.save(dir.file("three.png"));
  EXPECT_TRUE(Png(dir.file("three.png")).near(three.to_pixel({0.3 + 1.5 * kShiftX, -0.6}), m1, 1))
      << "k = 3 pushes the mode further";
}

TEST(ModePicture, DrawsOneModeWhenTheGsmKeepsOne) {
  PictureDir dir("arplan-mode-picture-one");
  Gsm g = circle_gsm();
  g.modes.conservativeResize(Eigen::NoChange, 1);
  g.weights.conservativeResize(Eigen::NoChange, 1);
  const draw::Plot p = mode_picture(g);
  p.save(dir.file("one.png"));
  const Png png(dir.file("one.png"));
  EXPECT_TRUE(png.near(p.to_pixel({0.3 + kShiftX, -0.6}), draw::series_colour(0), 1));
  EXPECT_FALSE(png.near(p.to_pixel({0, -0.3 + kShiftY}), draw::series_colour(1), 1));
}

TEST(ReconstructionPicture, DrawsTheGsmsBoundaryForEachCupOverItsOriginal) {
  PictureDir dir("arplan-reconstruction-picture");
  const Gsm g = circle_gsm(0.3, {0, -0.6});
  std::vector<TrainingBoundary> originals(2);
  originals[0].cup = {-0.4, 0.2};
  originals[1].cup = {0.4, 0.3};
  for (TrainingBoundary& b : originals) {
    // The learned boundary: the GSM's, 5 cm larger.
    for (int i = 0; i < kBoundaryPoints; ++i) {
      const double a = 2 * M_PI * i / kBoundaryPoints;
      b.aligned.push_back(b.cup + Eigen::Vector2d(0, -0.6) +
                          0.35 * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  const draw::Plot p = reconstruction_picture(g, originals);
  p.save(dir.file("rebuilt.png"));
  const Png png(dir.file("rebuilt.png"));
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d c = originals[i].cup + Eigen::Vector2d(0, -0.6);
    const draw::Colour colour = pictures::position_colour(i, 2);
    // The rebuilt circle is solid: its south-most point is on it.
    expect_colour(png.at(p.to_pixel({c.x(), c.y() - 0.3})), colour, "rebuilt " + std::to_string(i));
    expect_colour(png.at(p.to_pixel({originals[i].cup.x(), originals[i].cup.y()})), colour,
                  "cup " + std::to_string(i));
  }
}

TEST(ModePicture, RefusesAGsmWhosePartsDoNotFitAndBadPaths) {
  PictureDir dir("arplan-mode-picture-errors");
  Gsm g = circle_gsm();
  g.stats.eigenvalues = {0.04};
  EXPECT_THROW(mode_picture(g), draw::DrawError);
  g = circle_gsm();
  g.mean.resize(10);
  EXPECT_THROW(mode_picture(g), draw::DrawError);
  EXPECT_THROW(reconstruction_picture(g, {TrainingBoundary{}}), draw::DrawError);
  g = circle_gsm();
  g.weights.resize(2, 2);
  EXPECT_THROW(mode_picture(g), draw::DrawError);
  ModePictureOptions o;
  o.k = 0;
  EXPECT_THROW(mode_picture(circle_gsm(), o), draw::DrawError);
  EXPECT_THROW(reconstruction_picture(circle_gsm(), {}), draw::DrawError);
  EXPECT_THROW(reconstruction_picture(circle_gsm(), {TrainingBoundary{}}), draw::DrawError);
  const draw::Plot p = mode_picture(circle_gsm());
  EXPECT_THROW(p.save(dir.file("nowhere/modes.svg")), draw::DrawError);
  p.save(dir.file("modes.svg"));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"modes.svg"});
}

}  // namespace
}  // namespace arplan::learning
