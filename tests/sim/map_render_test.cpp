// The simulator's pictures, drawn through draw::Plot and read back with Cairo: each success
// cell in the success colour, the world's floor and walls where the room has them, and files
// written whole or not at all.
#include "sim/map_render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "picture_files.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

namespace fs = std::filesystem;

SweepRequest small_request() {
  SweepRequest rq;
  rq.cup = {0, 0.1};
  rq.arm = Arm::Left;
  rq.half_extent = 0.5;
  rq.seed = 77;
  rq.threads = 2;
  return rq;
}

using draw::testing::Png;

// One directory per test, since ctest runs the tests of one executable side by side.
struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("arplan-map-render-" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(Pictures, EachSuccessCellShowsTheSuccessColour) {
  TempDir dir;
  const WorldSpec w = testing::one_table_room();
  const SuccessMap m = sweep_success_map(w, small_request());
  // The cells where every episode succeeded.
  const auto always = std::count(m.succeeded.begin(), m.succeeded.end(), m.episodes);
  ASSERT_GT(always, 10);
  const draw::Plot plot = render_success_map(w, m);
  const std::string png = (dir.path / "map.png").string();
  plot.save(png);
  const Png img(png);
  ASSERT_TRUE(img.ok());
  const draw::Colour ok = outcome_colour(Reason::None);
  int shown = 0, wrong = 0;
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      const Vec2 c = m.centre(ix, iy);
      const bool green = img.near(plot.to_pixel({c.x, c.y}), ok, 0, 2);
      if (m.at(ix, iy) == Reason::None) {
        shown += green;
      } else {
        wrong += green;
      }
    }
  }
  // The robot's translucent footprint covers a few of the successes.
  EXPECT_GT(shown, always * 3 / 4);
  EXPECT_EQ(wrong, 0);
}

// A cell is shaded from its most frequent failure's colour towards green by its success rate.
TEST(Pictures, CellColourIsItsSuccessRate) {
  SuccessMap m;
  m.nx = 3;
  m.ny = 1;
  m.episodes = 4;
  m.succeeded = {0, 2, 4};
  m.outcome = {Reason::IkFailure, Reason::IkFailure, Reason::None};
  const draw::Colour fail = outcome_colour(Reason::IkFailure), ok = outcome_colour(Reason::None);
  const draw::Colour none = cell_colour(m, 0, 0), half = cell_colour(m, 1, 0);
  const draw::Colour all = cell_colour(m, 2, 0);
  EXPECT_DOUBLE_EQ(none.g, fail.g);
  EXPECT_DOUBLE_EQ(all.g, ok.g);
  EXPECT_DOUBLE_EQ(half.r, (fail.r + ok.r) / 2);
  EXPECT_DOUBLE_EQ(half.g, (fail.g + ok.g) / 2);
  EXPECT_DOUBLE_EQ(half.b, (fail.b + ok.b) / 2);
  EXPECT_NE(outcome_colour(Reason::None).g, outcome_colour(Reason::Collision).g);
}

TEST(Pictures, TheWorldShowsFloorWallsTablesAndTheRobot) {
  TempDir dir;
  const WorldSpec w = testing::one_table_room();
  const draw::Plot plot = render_world(w, w.robot_start, {{0, -1.2}, {1.0, -1.0}, {1.2, -0.5}});
  const std::string png = (dir.path / "world.png").string();
  plot.save(png);
  const Png img(png);
  ASSERT_TRUE(img.ok());
  EXPECT_TRUE(img.near(plot.to_pixel({-1.5, 1.5}), {0.94, 0.92, 0.87}, 0, 2)) << "the floor";
  EXPECT_TRUE(img.near(plot.to_pixel({-2.05, 0}), {0.27, 0.27, 0.31}, 0, 2)) << "the west wall";
  EXPECT_TRUE(img.near(plot.to_pixel({-0.6, 0.6}), draw::colours::table_wood, 0, 2)) << "the table";
  EXPECT_FALSE(img.near(plot.to_pixel({0, -1.2 - 0.1}), {0.94, 0.92, 0.87}, 0, 2)) << "the robot";
}

TEST(Pictures, AreWrittenWholeOrNotAtAll) {
  TempDir dir;
  const WorldSpec w = testing::one_table_room();
  const draw::Plot plot = render_world(w, w.robot_start);
  plot.save((dir.path / "world.svg").string());
  EXPECT_THROW(plot.save("/nonexistent-dir/world.png"), draw::DrawError);
  EXPECT_THROW(plot.save((dir.path / "world.bmp").string()), draw::DrawError);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path)) names.push_back(e.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"world.svg"});
}

}  // namespace
}  // namespace arplan::sim
