// ARPLACE map pictures read back: the cells in their probability colours, the scene where its
// coordinates say, the best place marked, one scale across side-by-side panels, whole files.
#include "learning/arplace_picture.hpp"

#include <gtest/gtest.h>

#include "picture_files.hpp"
#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

using namespace testing;
using namespace draw::testing;
using pictures::kEllipse;
using pictures::kInk;
using pictures::kRobot;

// 2 x 2.5 m over the kitchen table's front half at 2.5 cm: a ramp rising with x, zero in the
// left quarter, and one best cell.
ProbabilityMap ramp_map(Eigen::Vector2d best = {0.5, -0.8}) {
  ProbabilityMap m({-1 + 0.0125, -1.5 + 0.0125}, 0.025, 80, 100);
  for (int iy = 0; iy < m.ny(); ++iy) {
    for (int ix = 0; ix < m.nx(); ++ix) m.at(ix, iy) = ix < 20 ? 0.0f : 0.3f + 0.5f * ix / 80;
  }
  const int bx = static_cast<int>((best.x() - m.origin().x()) / 0.025 + 0.5);
  const int by = static_cast<int>((best.y() - m.origin().y()) / 0.025 + 0.5);
  m.at(bx, by) = 0.97f;
  m.heading = M_PI / 2;
  return m;
}

MapScene kitchen_scene() {
  MapScene s;
  s.tables.push_back(kitchen_table());
  CupMark c;
  c.position = {0.2, 0.2};
  c.covariance << 0.01, 0, 0, 0.0025;
  s.cups.push_back(c);
  return s;
}

draw::Point centre_of(const ProbabilityMap& m, int ix, int iy) {
  return {m.centre(ix, iy).x(), m.centre(ix, iy).y()};
}

TEST(ArplacePicture, PaintsEachCellInItsProbabilityColourAndLeavesZeroBlank) {
  PictureDir dir("arplan-arplace-picture-cells");
  const ProbabilityMap m = ramp_map();
  const draw::Plot p = arplace_picture(m, kitchen_scene());
  p.save(dir.file("map.png"));
  const Png png(dir.file("map.png"));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), p.width());
  EXPECT_EQ(png.height(), p.height());
  for (int ix : {30, 50, 70}) {
    expect_colour(png.at(p.to_pixel(centre_of(m, ix, 5))), draw::probability_colour(m.at(ix, 5)),
                  "cell " + std::to_string(ix));
  }
  expect_colour(png.at(p.to_pixel(centre_of(m, 5, 5))), draw::colours::white, "a zero cell");
}

TEST(ArplacePicture, MarksTheBestPlaceWithTheRobotAndItsHeading) {
  PictureDir dir("arplan-arplace-picture-best");
  const ProbabilityMap m = ramp_map({0.5, -0.8});
  const draw::Plot p = arplace_picture(m, kitchen_scene());
  p.save(dir.file("map.png"));
  const Png png(dir.file("map.png"));
  const draw::Point best = p.to_pixel({m.argmax().position.x(), m.argmax().position.y()});
  expect_colour(png.at(best), kRobot, "the best cell's cross");
  // The heading arrow points north (the map's heading), the footprint is 0.26 m round.
  const Eigen::Vector2d at = m.argmax().position;
  const auto px = [&](double dx, double dy) { return p.to_pixel({at.x() + dx, at.y() + dy}); };
  EXPECT_TRUE(png.near(px(0, 0.26 * 1.2), kRobot, 1)) << "the arrow's tip";
  EXPECT_FALSE(png.near(px(0.26 * 0.8, 0), kRobot, 2)) << "east: no arrow";
  // The footprint, 0.26 m round, is dashed: most of 16 points round it are on a dash.
  int on_outline = 0;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * (k + 0.5) / 16;
    on_outline += png.near(px(0.26 * std::cos(a), 0.26 * std::sin(a)), kRobot, 2, 60);
  }
  EXPECT_GE(on_outline, 10) << "the footprint's outline";
  // Without the mark, the cell shows its own colour.
  MapPictureOptions o;
  o.mark_best = false;
  const draw::Plot plain = arplace_picture(m, kitchen_scene(), o);
  plain.save(dir.file("plain.png"));
  expect_colour(Png(dir.file("plain.png")).at(plain.to_pixel({at.x(), at.y()})),
                draw::probability_colour(0.97), "the best cell unmarked");
}

TEST(ArplacePicture, DrawsTheTableTheCupAndItsTwoSigmaEllipseToScale) {
  PictureDir dir("arplan-arplace-picture-scene");
  const ProbabilityMap m = ramp_map();
  const draw::Plot p = arplace_picture(m, kitchen_scene());
  p.save(dir.file("map.png"));
  const Png png(dir.file("map.png"));
  // The table top over blank cells (x < -0.5) is its wood, slightly translucent.
  expect_colour(png.at(p.to_pixel({-0.65, 0.55})), over(draw::colours::table_wood, 0.8),
                "the table");
  expect_colour(png.at(p.to_pixel({0.2, 0.2})), pictures::kCupFill, "the cup");
  // sigma_x = 0.1, sigma_y = 0.05: the ellipse passes 0.2 m east and west, 0.1 m north.
  int found = 0;
  for (draw::Point at : {draw::Point{0.4, 0.2}, {0.0, 0.2}, {0.2, 0.3}, {0.2, 0.1}}) {
    found += png.near(p.to_pixel(at), kEllipse, 3, 60);
  }
  EXPECT_GE(found, 3) << "dashes of the 2-sigma ellipse";
  EXPECT_FALSE(png.near(p.to_pixel({0.2, 0.45}), kEllipse, 3, 60)) << "beyond 2 sigma";
  EXPECT_FALSE(png.near(p.to_pixel({0.5, 0.2}), kEllipse, 3, 60)) << "beyond 2 sigma in x";
}

TEST(ArplacePicture, WritesACupsLabelBesideIt) {
  PictureDir dir("arplan-arplace-picture-label");
  MapScene scene = kitchen_scene();
  scene.cups[0].covariance.setZero();
  const draw::Plot plain = arplace_picture(ramp_map(), scene);
  scene.cups[0].label = "cup 1";
  const draw::Plot labelled = arplace_picture(ramp_map(), scene);
  plain.save(dir.file("plain.png"));
  labelled.save(dir.file("labelled.png"));
  const Png a(dir.file("plain.png")), b(dir.file("labelled.png"));
  // Ink right of the cup, a glyph's height above its centre, only where there is a label.
  int ink_plain = 0, ink_labelled = 0;
  for (double dx = 0.07; dx < 0.2; dx += 0.01) {
    const draw::Point at = labelled.to_pixel({0.2 + dx, 0.2 + 0.06});
    ink_plain += a.near(at, kInk, 2, 60);
    ink_labelled += b.near(at, kInk, 2, 60);
  }
  EXPECT_EQ(ink_plain, 0);
  EXPECT_GE(ink_labelled, 3);
}

TEST(ArplacePicture, KeepsAMetreAsLongAcrossAsUp) {
  const draw::Plot p = arplace_picture(ramp_map(), kitchen_scene());
  const draw::Point o = p.to_pixel({0, 0}), x = p.to_pixel({1, 0}), y = p.to_pixel({0, 1});
  EXPECT_NEAR(x.x - o.x, o.y - y.y, 1e-6);
  EXPECT_NEAR(x.x - o.x, 560 / 2.0, 1.0) << "the map's 2 m span the default 560 pixels";
}

TEST(ArplacePicture, WritesWholePngAndSvgFilesAndNothingElse) {
  PictureDir dir("arplan-arplace-picture-files");
  const draw::Plot p = arplace_picture(ramp_map(), kitchen_scene());
  p.save(dir.file("map.png"));
  p.save(dir.file("map.svg"));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"map.png", "map.svg"}));
  EXPECT_TRUE(Png(dir.file("map.png")).ok());
  const std::string svg = read_all(dir.file("map.svg"));
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - std::string("</svg>\n").size());
}

TEST(ArplacePicture, FitShowsOnlyTheShownCellsTheCupsAndTheRobotWithTheMargin) {
  // 3 x 3 m, all zero but a 0.2 m square of cells round (0.5, -0.8).
  ProbabilityMap m({-1.5 + 0.0125, -1.5 + 0.0125}, 0.025, 120, 120);
  for (int iy = 0; iy < m.ny(); ++iy) {
    for (int ix = 0; ix < m.nx(); ++ix) {
      if ((m.centre(ix, iy) - Eigen::Vector2d(0.5, -0.8)).cwiseAbs().maxCoeff() < 0.1)
        m.at(ix, iy) = 0.6f;
    }
  }
  MapScene scene = kitchen_scene();  // a cup at (0.2, 0.2)
  MapPictureOptions o;
  o.mark_best = false;
  const draw::Plot whole = arplace_picture(m, scene, o);
  o.fit = true;
  o.fit_margin = 0.1;
  const draw::Plot fitted = arplace_picture(m, scene, o);
  // The view is x in [0.1, 0.7], y in [-1.0, 0.3] (cells, cup and margin): at one width in
  // pixels, a metre is 3 / 0.6 = 5 times as long as on the whole map.
  const auto metre = [](const draw::Plot& p) {
    return p.to_pixel({1, 0}).x - p.to_pixel({0, 0}).x;
  };
  EXPECT_NEAR(metre(fitted) / metre(whole), 3.0 / 0.625, 0.1);
  PictureDir dir("arplan-arplace-picture-fit");
  fitted.save(dir.file("fit.png"));
  const Png png(dir.file("fit.png"));
  ASSERT_TRUE(png.ok());
  expect_colour(png.at(fitted.to_pixel({0.5, -0.8})), draw::probability_colour(0.6),
                "a shown cell");
  o.fit_margin = -1;
  EXPECT_THROW(arplace_picture(m, scene, o), draw::DrawError);
}

TEST(WriteMapPng, WritesTheMapAsArplacePictureDrawsItWithOrWithoutAScene) {
  PictureDir dir("arplan-write-map-png");
  const ProbabilityMap m = ramp_map();
  write_map_png(m, dir.file("bare.png"));
  write_map_png(m, dir.file("scene.png"), kitchen_scene());
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"bare.png", "scene.png"}));
  const draw::Plot p = arplace_picture(m, {});
  const Png png(dir.file("bare.png"));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), p.width());
  EXPECT_EQ(png.height(), p.height());
  expect_colour(png.at(p.to_pixel(centre_of(m, 50, 5))), draw::probability_colour(m.at(50, 5)),
                "cell 50");
  EXPECT_TRUE(Png(dir.file("scene.png")).ok());
}

TEST(WriteMapPng, RefusesOtherFormatsAndUnwritablePathsWritingNothing) {
  PictureDir dir("arplan-write-map-png-bad");
  EXPECT_THROW(write_map_png(ramp_map(), dir.file("map.svg")), draw::DrawError);
  EXPECT_THROW(write_map_png(ramp_map(), dir.file("no/such/dir/map.png")), draw::DrawError);
  EXPECT_THROW(write_map_png(ProbabilityMap(), dir.file("empty.png")), draw::DrawError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ArplacePicture, BadPathsAndBadInputAreDrawErrors) {
  PictureDir dir("arplan-arplace-picture-errors");
  const draw::Plot p = arplace_picture(ramp_map(), kitchen_scene());
  EXPECT_THROW(p.save(dir.file("map.jpeg")), draw::DrawError);
  EXPECT_THROW(p.save(dir.file("no/such/dir/map.png")), draw::DrawError);
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_THROW(arplace_picture(ProbabilityMap(), kitchen_scene()), draw::DrawError);
  MapScene bad = kitchen_scene();
  bad.cups[0].covariance << 0.01, 0, 0, -0.01;
  EXPECT_THROW(arplace_picture(ramp_map(), bad), draw::DrawError);
  bad.cups[0].covariance << 0.01, 0.002, 0, 0.01;
  EXPECT_THROW(arplace_picture(ramp_map(), bad), draw::DrawError);
  bad = kitchen_scene();
  bad.cups[0].radius = 0;
  EXPECT_THROW(arplace_picture(ramp_map(), bad), draw::DrawError);
  MapPictureOptions o;
  o.data_width = 5;
  EXPECT_THROW(arplace_picture(ramp_map(), kitchen_scene(), o), draw::DrawError);
  EXPECT_THROW(arplace_panels({}), draw::DrawError);
  EXPECT_THROW(arplace_panels({{nullptr, {}, "none"}}), draw::DrawError);
}

TEST(ArplacePicture, AnAllZeroMapHasNoBestPlace) {
  PictureDir dir("arplan-arplace-picture-zero");
  ProbabilityMap m({0, -1}, 0.025, 40, 40);
  const draw::Plot p = arplace_picture(m, {});
  p.save(dir.file("zero.png"));
  const Png png(dir.file("zero.png"));
  expect_colour(png.at(p.to_pixel(centre_of(m, 1, 1))), draw::colours::white,
                "no robot at the first cell");
}

TEST(ArplacePanels, ShowsTheMapsSideBySideAtOneScaleEachWithItsBestPlace) {
  PictureDir dir("arplan-arplace-panels");
  const ProbabilityMap left = ramp_map({-0.3, -0.6}), right = ramp_map({0.6, -0.9});
  ProbabilityMap joint({-0.5 + 0.0125, -1.5 + 0.0125}, 0.025, 40, 60);  // a narrower map
  for (float& v : joint.cells()) v = 0.5f;
  joint.at(20, 30) = 0.9f;
  const MapScene scene = kitchen_scene();
  const draw::PlotRow row = arplace_panels(
      {{&left, scene, "left arm"}, {&right, scene, "right arm"}, {&joint, scene, "both cups"}});
  ASSERT_EQ(row.size(), 3u);
  const auto metre = [&](size_t i) {
    return row.to_pixel(i, {1, -1}).x - row.to_pixel(i, {0, -1}).x;
  };
  EXPECT_NEAR(metre(0), metre(1), 1e-6);
  EXPECT_NEAR(metre(0), metre(2), 1e-6) << "the narrower map is drawn at the same scale";
  EXPECT_NEAR(metre(0), 560 / 2.0, 1.0) << "the union of the maps spans 560 pixels";
  EXPECT_LT(row.plot(0).width(), row.plot(2).width() + 150)
      << "only the last panel carries the colour bar and legend";
  row.save(dir.file("row.png"));
  const Png png(dir.file("row.png"));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), row.width());
  EXPECT_EQ(png.height(), row.height());
  const std::vector<const ProbabilityMap*> maps{&left, &right, &joint};
  for (size_t i = 0; i < 3; ++i) {
    const Eigen::Vector2d best = maps[i]->argmax().position;
    expect_colour(png.at(row.to_pixel(i, {best.x(), best.y()})), kRobot,
                  "best of panel " + std::to_string(i));
  }
  expect_colour(png.at(row.to_pixel(2, {0.33, -1.33})), draw::probability_colour(0.5),
                "a joint cell");
  expect_colour(png.at(row.to_pixel(2, {0.83, -1.33})), draw::colours::white,
                "beyond the narrower joint map");
  EXPECT_NEAR(row.to_pixel(0, {0, 0}).y, row.to_pixel(2, {0, 0}).y, 1e-6) << "axes line up";
  row.save(dir.file("row.svg"));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"row.png", "row.svg"}));
}

}  // namespace
}  // namespace arplan::learning
