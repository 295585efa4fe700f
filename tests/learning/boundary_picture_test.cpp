// The training boundaries' picture read back: each boundary in its position's colour on its
// line, the experience where it was gathered, the aligned points as markers.
#include "learning/boundary_picture.hpp"

#include <gtest/gtest.h>

#include "learning/picture_marks.hpp"
#include "picture_files.hpp"
#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

using namespace testing;
using namespace draw::testing;
using Experience = BoundaryPictureOptions::Experience;

// A square of side 0.4 round `centre`, counter-clockwise, as `n` points from its south-west
// corner.
std::vector<Eigen::Vector2d> square(Eigen::Vector2d centre, int n) {
  std::vector<Eigen::Vector2d> p;
  const Eigen::Vector2d corner[4] = {{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}};
  for (int i = 0; i < n; ++i) {
    const double s = 4.0 * i / n;
    const int side = static_cast<int>(s);
    const double f = s - side;
    p.push_back(centre + corner[side] + f * (corner[(side + 1) % 4] - corner[side]));
  }
  return p;
}

// Two positions 0.8 m apart, each with one success inside and one failure outside.
std::vector<TrainingBoundary> two_positions() {
  std::vector<TrainingBoundary> b(2);
  for (int i = 0; i < 2; ++i) {
    const double x = i == 0 ? -0.4 : 0.4;
    b[i].cup = {x, 0.2};
    b[i].contour = square({x, -0.6}, 64);
    b[i].aligned = square({x, -0.6}, kBoundaryPoints);
    b[i].experience = {{{x + 0.05, -0.55}, true}, {{x + 0.05, -0.95}, false}};
  }
  return b;
}

draw::Point pt(double x, double y) { return {x, y}; }

TEST(BoundaryPicture, DrawsEachBoundaryInItsPositionsColourOnItsLine) {
  PictureDir dir("arplan-boundary-picture-lines");
  BoundaryPictureOptions o;
  o.table = pictures::in_edge_frame(kitchen_table());
  const draw::Plot p = boundary_picture(two_positions(), o);
  p.save(dir.file("b.png"));
  const Png png(dir.file("b.png"));
  ASSERT_TRUE(png.ok());
  for (int i = 0; i < 2; ++i) {
    const double x = i == 0 ? -0.4 : 0.4;
    const draw::Colour c = pictures::position_colour(i, 2);
    EXPECT_TRUE(png.near(p.to_pixel(pt(x - 0.2, -0.55)), c, 1)) << "west side of " << i;
    EXPECT_TRUE(png.near(p.to_pixel(pt(x + 0.05, -0.4)), c, 1)) << "north side of " << i;
    expect_colour(png.at(p.to_pixel(pt(x, 0.2))), c, "cup " + std::to_string(i));
    // No experience by default: the success region's middle stays blank.
    expect_colour(png.at(p.to_pixel(pt(x + 0.05, -0.55))), draw::colours::white,
                  "inside " + std::to_string(i));
  }
  expect_colour(png.at(p.to_pixel(pt(0, 0.3))), draw::colours::table_wood, "the table");
  const draw::Point o0 = p.to_pixel(pt(0, 0)), x1 = p.to_pixel(pt(1, 0)), y1 = p.to_pixel(pt(0, 1));
  EXPECT_NEAR(x1.x - o0.x, o0.y - y1.y, 1e-6) << "equal aspect";
}

TEST(BoundaryPicture, DrawsTheExperienceOfOnePositionOrOfAll) {
  PictureDir dir("arplan-boundary-picture-experience");
  constexpr draw::Colour kSuccess{0.10, 0.62, 0.20}, kFailure{0.84, 0.15, 0.16};
  BoundaryPictureOptions o;
  o.experience = Experience::One;
  o.experience_of = 1;
  const draw::Plot one = boundary_picture(two_positions(), o);
  one.save(dir.file("one.png"));
  const Png a(dir.file("one.png"));
  EXPECT_TRUE(a.near(one.to_pixel(pt(0.45, -0.55)), over(kSuccess, 0.85), 1)) << "success of 1";
  EXPECT_TRUE(a.near(one.to_pixel(pt(0.45, -0.95)), over(kFailure, 0.45), 1)) << "failure of 1";
  expect_colour(a.at(one.to_pixel(pt(-0.35, -0.55))), draw::colours::white, "position 0's");
  // The other boundaries step back: position 0's line is faded.
  EXPECT_TRUE(
      a.near(one.to_pixel(pt(-0.6, -0.55)), over(pictures::position_colour(0, 2), 0.35), 1, 20));
  o.experience = Experience::All;
  const draw::Plot all = boundary_picture(two_positions(), o);
  all.save(dir.file("all.png"));
  const Png b(dir.file("all.png"));
  EXPECT_TRUE(b.near(all.to_pixel(pt(-0.35, -0.55)), over(kSuccess, 0.85), 1)) << "success of 0";
  EXPECT_TRUE(b.near(all.to_pixel(pt(-0.35, -0.95)), over(kFailure, 0.45), 1)) << "failure of 0";
}

TEST(BoundaryPicture, MarksTheAlignedPointsAndBoxesTheFirst) {
  PictureDir dir("arplan-boundary-picture-aligned");
  const std::vector<TrainingBoundary> b = two_positions();
  BoundaryPictureOptions o;
  o.aligned_points = true;
  const draw::Plot p = boundary_picture(b, o);
  p.save(dir.file("aligned.png"));
  const Png png(dir.file("aligned.png"));
  for (int i = 0; i < 2; ++i) {
    const draw::Colour c = pictures::position_colour(i, 2);
    for (int k : {3, 7, 12, 18}) {
      const Eigen::Vector2d a = b[i].aligned[k];
      expect_colour(png.at(p.to_pixel({a.x(), a.y()})), c,
                    "point " + std::to_string(k) + " of " + std::to_string(i));
    }
    const Eigen::Vector2d first = b[i].aligned[0];
    expect_colour(png.at(p.to_pixel({first.x(), first.y()})), pictures::kInk, "the first point");
  }
}

TEST(BoundaryPicture, DrawsOnlyThePositionsAskedFor) {
  PictureDir dir("arplan-boundary-picture-only");
  BoundaryPictureOptions o;
  o.only = {1};
  const draw::Plot p = boundary_picture(two_positions(), o);
  p.save(dir.file("only.png"));
  const Png png(dir.file("only.png"));
  EXPECT_TRUE(png.near(p.to_pixel(pt(0.2, -0.6)), pictures::position_colour(1, 2), 1));
  // Laid out about position 1 alone: position 0's boundary is off the page or not drawn.
  const draw::Point west0 = p.to_pixel(pt(-0.6, -0.6));
  if (west0.x >= 3) {
    EXPECT_FALSE(png.near(west0, pictures::position_colour(0, 2), 2));
  }
  EXPECT_LT(west0.x, p.to_pixel(pt(0.2, -0.6)).x);
}

TEST(BoundaryPicture, GivesTwelvePositionsTwelveColours) {
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < i; ++j) {
      const draw::Colour a = pictures::position_colour(i, 12), b = pictures::position_colour(j, 12);
      EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.1)
          << i << " and " << j;
    }
  }
}

TEST(BoundaryPicture, WritesWholeFilesAndRefusesBadInput) {
  PictureDir dir("arplan-boundary-picture-errors");
  const draw::Plot p = boundary_picture(two_positions());
  p.save(dir.file("b.svg"));
  EXPECT_NE(read_all(dir.file("b.svg")).find("</svg>"), std::string::npos);
  EXPECT_THROW(p.save(dir.file("missing/b.png")), draw::DrawError);
  EXPECT_THROW(p.save(dir.file("b.txt")), draw::DrawError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"b.svg"});

  EXPECT_THROW(boundary_picture({}), draw::DrawError);
  BoundaryPictureOptions o;
  o.only = {2};
  EXPECT_THROW(boundary_picture(two_positions(), o), draw::DrawError);
  o = {};
  o.experience = Experience::One;
  o.experience_of = -1;
  EXPECT_THROW(boundary_picture(two_positions(), o), draw::DrawError);
  std::vector<TrainingBoundary> short_contour = two_positions();
  short_contour[1].contour.resize(2);
  EXPECT_THROW(boundary_picture(short_contour), draw::DrawError);
  std::vector<TrainingBoundary> unaligned = two_positions();
  unaligned[0].aligned.clear();
  o = {};
  o.aligned_points = true;
  EXPECT_THROW(boundary_picture(unaligned, o), draw::DrawError);
  try {
    o = {};
    o.only = {5};
    boundary_picture(two_positions(), o);
  } catch (const draw::DrawError& e) {
    EXPECT_NE(std::string(e.what()).find("position 5 is not one of the 2"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace arplan::learning
