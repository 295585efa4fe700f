// The drawing library's files, read back: PNGs with Cairo's own reader, SVGs as text.
#include "draw/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "picture_files.hpp"

namespace arplan::draw {
namespace {

namespace fs = std::filesystem;

using testing::Png;
using testing::read_all;
using testing::Rgb;
using TempDir = testing::PictureDir;

// To two levels a channel: these pixels are not blended with anything under them.
void expect_pixel(Rgb got, Colour want, const std::string& where) {
  testing::expect_colour(got, want, where, 2);
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Png, HasThePageSizeAndEachCellInItsProbabilityColour) {
  TempDir dir("arplan-draw-heatmap");
  Plot p(420, 300, {0, 4}, {0, 2});
  p.title("rates");
  p.x_label("x (m)");
  p.y_label("y (m)");
  p.axes();
  p.colour_bar("success rate");
  const float values[] = {0.0f, 0.25f, 0.5f, 1.0f, 0.9f, 0.75f, 0.6f, 0.1f};
  p.heatmap({{0.5, 0.5}, 1.0, 4, 2, values});
  const std::string path = dir.file("map.png");
  p.save(path);
  const Png png(path);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 420);
  EXPECT_EQ(png.height(), 300);
  for (int iy = 0; iy < 2; ++iy) {
    for (int ix = 0; ix < 4; ++ix) {
      // Off the cell's centre, where a grid line could run under it.
      const Point at = p.to_pixel({0.5 + ix + 0.2, 0.5 + iy + 0.15});
      expect_pixel(png.at(at), probability_colour(values[iy * 4 + ix]),
                   "cell " + std::to_string(ix) + "," + std::to_string(iy));
    }
  }
}

TEST(Png, CellsBelowTheThresholdOrNaNStayBlank) {
  TempDir dir("arplan-draw-hidden");
  Plot p(200, 200, {0, 2}, {0, 1});
  const float values[] = {0.05f, NAN};
  p.heatmap({{0.5, 0.5}, 1.0, 2, 1, values}, 0.1);
  p.save(dir.file("m.png"));
  const Png png(dir.file("m.png"));
  expect_pixel(png.at(p.to_pixel({0.3, 0.3})), colours::white, "below the threshold");
  expect_pixel(png.at(p.to_pixel({1.3, 0.3})), colours::white, "NaN");
}

TEST(Png, CategoryCellsKeepTheirOwnColours) {
  TempDir dir("arplan-draw-cells");
  Plot p(200, 200, {-1, 1}, {-1, 1}, true);
  p.cells({-0.5, -0.5}, 1.0, 2, 2, {colours::red, colours::blue, colours::green, {0, 0, 0, 0}});
  p.save(dir.file("c.png"));
  const Png png(dir.file("c.png"));
  expect_pixel(png.at(p.to_pixel({-0.5, -0.5})), colours::red, "south-west");
  expect_pixel(png.at(p.to_pixel({0.5, -0.5})), colours::blue, "south-east");
  expect_pixel(png.at(p.to_pixel({-0.5, 0.5})), colours::green, "north-west");
  expect_pixel(png.at(p.to_pixel({0.5, 0.5})), colours::white, "north-east, transparent");
}

TEST(Png, ShapesLandWhereTheirDataCoordinatesSay) {
  TempDir dir("arplan-draw-shapes");
  Plot p(300, 300, {0, 10}, {0, 10}, true);
  p.circle({2, 2}, 1, {true, colours::blue, false, {}});
  // Turned by 45 degrees: its centre is filled, its bounding box's corner is not.
  p.rectangle({7, 7}, M_PI / 4, 3, 1, {true, colours::green, false, {}});
  p.horizontal_line(5, {colours::red, 3});
  p.save(dir.file("s.png"));
  const Png png(dir.file("s.png"));
  expect_pixel(png.at(p.to_pixel({2, 2})), colours::blue, "circle");
  expect_pixel(png.at(p.to_pixel({2.5, 2.5})), colours::blue, "inside the circle");
  expect_pixel(png.at(p.to_pixel({2.9, 2.9})), colours::white, "outside the circle");
  expect_pixel(png.at(p.to_pixel({7, 7})), colours::green, "rectangle");
  expect_pixel(png.at(p.to_pixel({7.9, 7.9})), colours::green, "along the turned length");
  expect_pixel(png.at(p.to_pixel({7.9, 6.1})), colours::white, "across the turned width");
  expect_pixel(png.at(p.to_pixel({3, 5})), colours::red, "horizontal line");
}

TEST(Png, EqualAspectKeepsAMetreAsLongAcrossAsUp) {
  Plot p(800, 300, {0, 1}, {0, 1}, true);
  p.axes();
  const Point o = p.to_pixel({0, 0}), x = p.to_pixel({1, 0}), y = p.to_pixel({0, 1});
  EXPECT_NEAR(x.x - o.x, o.y - y.y, 1e-9);
  EXPECT_GT(x.x - o.x, 100);
}

TEST(Png, FitHeightLeavesNoRoomToSpareAroundAnEqualAspectMap) {
  Plot p(600, 2000, {0, 2}, {0, 1}, true);
  p.title("map");
  p.axes();
  p.fit_height();
  EXPECT_LT(p.height(), 500);
  EXPECT_LT(p.to_pixel({0, 1}).y, 40);
  EXPECT_GT(p.to_pixel({0, 0}).y, p.height() - 40);
  EXPECT_NEAR(p.to_pixel({2, 0}).x - p.to_pixel({0, 0}).x,
              2 * (p.to_pixel({0, 0}).y - p.to_pixel({0, 1}).y), 1);
  // Never shorter than the legend beside it.
  Plot q(600, 400, {0, 10}, {0, 0.1}, true);
  std::vector<LegendEntry> many(12, {"entry", colours::red});
  q.legend(many);
  q.fit_height();
  EXPECT_GT(q.height(), 12 * 22);
}

TEST(Png, TitlesAndLegendsMakeRoomBesideTheData) {
  Plot p(600, 400, {0, 1}, {0, 1});
  const Point before = p.to_pixel({1, 1});
  p.title("a title");
  p.legend({{"first", colours::red}, {"second series", colours::blue, false}});
  p.colour_bar("p");
  const Point after = p.to_pixel({1, 1});
  EXPECT_LT(after.x, before.x - 100);
  EXPECT_GT(after.y, before.y);
}

TEST(Png, TextIsDrawnInAFont) {
  TempDir dir("arplan-draw-text");
  Plot p(300, 100, {0, 1}, {0, 1});
  p.text({0.05, 0.3}, "WWWWWWWWWW", 30);
  p.save(dir.file("t.png"));
  const Png png(dir.file("t.png"));
  int dark = 0;
  for (int x = 0; x < 300; ++x) {
    for (int y = 0; y < 100; ++y) dark += png.at({double(x), double(y)}).r < 100;
  }
  EXPECT_GT(dark, 500);
}

TEST(Svg, HoldsItsTextAsGlyphs) {
  TempDir dir("arplan-draw-svg");
  Plot bare(300, 200, {0, 1}, {0, 1});
  bare.circle({0.5, 0.5}, 0.2, {});
  bare.save(dir.file("bare.svg"));
  Plot p(300, 200, {0, 1}, {0, 1});
  p.title("Success rate");
  p.text({0.1, 0.5}, "cup", 12, colours::black, Align::Centre);
  p.legend({{"table", colours::table_wood, false}});
  p.save(dir.file("p.svg"));
  const std::string svg = read_all(dir.file("p.svg"));
  EXPECT_EQ(svg.find("<?xml"), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"300"), std::string::npos);
  EXPECT_EQ(count(read_all(dir.file("bare.svg")), "glyph"), 0u);
  // One use of a glyph per letter drawn: "Success rate", "cup" and "table" have 18 besides spaces.
  EXPECT_GE(count(svg, "xlink:href=\"#glyph"), 19u);
}

TEST(Save, AnUnknownExtensionIsADrawErrorAndWritesNothing) {
  TempDir dir("arplan-draw-ext");
  Plot p(100, 100, {0, 1}, {0, 1});
  for (const char* name : {"map.jpg", "map", "map.png.txt", "dir.png/map"}) {
    try {
      p.save(dir.file(name));
      ADD_FAILURE() << name << " was saved";
    } catch (const DrawError& e) {
      EXPECT_NE(std::string(e.what()).find("expected .png or .svg"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Save, AnUnwritablePathIsADrawErrorAndLeavesNoFile) {
  TempDir dir("arplan-draw-unwritable");
  std::ofstream(dir.file("plain-file")) << "x";
  Plot p(100, 100, {0, 1}, {0, 1});
  for (const std::string& path :
       {std::string("/nonexistent-arplan-dir/map.png"), dir.file("plain-file/map.svg")}) {
    try {
      p.save(path);
      ADD_FAILURE() << path << " was saved";
    } catch (const DrawError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot write " + path), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists("/nonexistent-arplan-dir"));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain-file"});
}

TEST(Save, WritesBesideAndRenamesLeavingNoTemporaryFile) {
  TempDir dir("arplan-draw-atomic");
  Plot p(120, 80, {0, 1}, {0, 1});
  p.title("first");
  p.save(dir.file("a.png"));
  p.save(dir.file("a.png"));  // over the old one
  p.save(dir.file("a.SVG"));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.SVG", "a.png"}));
  EXPECT_TRUE(Png(dir.file("a.png")).ok());
}

TEST(BadInput, IsADrawErrorNamingWhatIsWrong) {
  EXPECT_THROW(Plot(0, 100, {0, 1}, {0, 1}), DrawError);
  EXPECT_THROW(Plot(100, 100000, {0, 1}, {0, 1}), DrawError);
  EXPECT_THROW(Plot(100, 100, {1, 1}, {0, 1}), DrawError);
  EXPECT_THROW(Plot(100, 100, {0, NAN}, {0, 1}), DrawError);
  Plot p(100, 100, {0, 1}, {0, 1});
  EXPECT_THROW(p.polygon({{0, 0}, {1, 1}}, {}), DrawError);
  EXPECT_THROW(p.polyline({{0, 0}}, {}), DrawError);
  EXPECT_THROW(p.circle({0, NAN}, 1, {}), DrawError);
  EXPECT_THROW(p.circle({0, 0}, -1, {}), DrawError);
  EXPECT_THROW(p.cells({0, 0}, 1, 2, 2, {colours::red}), DrawError);
  EXPECT_THROW(p.heatmap({{0, 0}, 1, 2, 2, nullptr}), DrawError);
  try {
    p.cells({0, 0}, 1, 2, 2, {colours::red});
  } catch (const DrawError& e) {
    EXPECT_NE(std::string(e.what()).find("1 colours for a grid of 2 x 2"), std::string::npos);
  }
}

TEST(PlotRow, PutsThePlotsSideBySideOnOnePage) {
  TempDir dir("arplan-draw-row");
  std::vector<Plot> plots;
  plots.emplace_back(200, 150, Range{0, 1}, Range{0, 1});
  plots.emplace_back(260, 180, Range{0, 1}, Range{0, 1});
  plots[0].rectangle({0.5, 0.5}, 0, 0.5, 0.5, {true, colours::red, false, {}});
  plots[1].rectangle({0.5, 0.5}, 0, 0.5, 0.5, {true, colours::blue, false, {}});
  const PlotRow row(std::move(plots));
  EXPECT_EQ(row.width(), 460);
  EXPECT_EQ(row.height(), 180);
  const Point left = row.to_pixel(0, {0.5, 0.5}), right = row.to_pixel(1, {0.5, 0.5});
  EXPECT_LT(left.x, 200);
  EXPECT_GT(right.x, 200);
  EXPECT_DOUBLE_EQ(right.x, 200 + row.plot(1).to_pixel({0.5, 0.5}).x);
  row.save(dir.file("row.png"));
  const Png png(dir.file("row.png"));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 460);
  EXPECT_EQ(png.height(), 180);
  expect_pixel(png.at(left), colours::red, "left plot");
  expect_pixel(png.at(right), colours::blue, "right plot");
  expect_pixel(png.at({100, 170}), colours::white, "below the shorter plot");
  row.save(dir.file("row.svg"));
  EXPECT_NE(read_all(dir.file("row.svg")).find("<svg"), std::string::npos);
  EXPECT_THROW(row.save(dir.file("row.gif")), DrawError);
  EXPECT_THROW(PlotRow({}), DrawError);
}

}  // namespace
}  // namespace arplan::draw
