// World files: the shipped kitchen, and errors that name file:line:col and the fault.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sim/world_reader.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

// The converted world, or the error message the conversion raised.
std::string error_of(const std::string& text) {
  try {
    world_from_datums(read_datums(text, "test.rpl"), "test.rpl");
  } catch (const WorldFileError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kRoom = "(world w (room :min (-2 -2) :max (2 2))\n";

TEST(WorldFile, KitchenHasOneTableTwoCupsAndTheTwelveTrainingPositions) {
  const WorldSpec w = testing::kitchen();
  EXPECT_EQ(w.name, "kitchen");
  ASSERT_EQ(w.tables.size(), 1u);
  EXPECT_DOUBLE_EQ(w.tables[0].height, 0.75);
  ASSERT_EQ(w.cups.size(), 2u);
  EXPECT_EQ(w.cups[0].on, "table-1");
  ASSERT_EQ(w.cup_position_sets.size(), 1u);
  EXPECT_EQ(w.cup_position_sets[0].positions.size(), 12u);
  EXPECT_EQ(w.obstacles.size(), 2u);
  EXPECT_TRUE(validate(w).empty());
  // Room to drive round the table: at least a base diameter between the table and every wall.
  const Table& t = w.tables[0];
  EXPECT_GT(w.room.max.y - (t.pose.y + t.width / 2), 0.6);
  EXPECT_GT((t.pose.x - t.length / 2) - w.room.min.x, 0.6);
  EXPECT_GT(w.room.max.x - (t.pose.x + t.length / 2), 0.6);
}

TEST(WorldFile, ACupOffItsTableIsAnErrorAtTheCupsLine) {
  const std::string e = error_of(std::string(kRoom) +
                                 "  (table t :pose (0 0 0) :size (1 1 0.75))\n"
                                 "  (cup c :on t :at (0.9 0) :radius 0.04 :height 0.1))");
  EXPECT_EQ(e.rfind("test.rpl:3:3: ", 0), 0u) << e;
  EXPECT_NE(e.find("off its support"), std::string::npos) << e;
}

TEST(WorldFile, ARobotStartingInsideATableOrAWallIsAnErrorAtTheRobotsLine) {
  const std::string table = std::string(kRoom) + "  (table t :pose (0 0 0) :size (1 1 0.75))\n";
  std::string e = error_of(table + "  (robot :pose (0.6 0 0)))");
  EXPECT_EQ(e.rfind("test.rpl:3:3: ", 0), 0u) << e;
  EXPECT_NE(e.find("inside table 't'"), std::string::npos) << e;
  e = error_of(table + "  (robot :pose (1.9 -1.5 0)))");
  EXPECT_EQ(e.rfind("test.rpl:3:3: ", 0), 0u) << e;
  EXPECT_NE(e.find("inside a wall"), std::string::npos) << e;
  EXPECT_EQ(error_of(table + "  (robot :pose (0.8 0 0)))"), "");  // 0.5 + 0.26 < 0.8: clear
}

TEST(WorldFile, ACupOnSomethingThatIsNoTableIsAnError) {
  const std::string e = error_of(std::string(kRoom) + "  (cup c :on nowhere :at (0 0)))");
  EXPECT_EQ(e.rfind("test.rpl:2:3: ", 0), 0u) << e;
  EXPECT_NE(e.find("'nowhere'"), std::string::npos) << e;
}

TEST(WorldFile, SyntaxErrorsCarryTheirPosition) {
  EXPECT_EQ(error_of("(world w\n  (room :min (0 0)"),
            "test.rpl:2:3: end of file inside a list opened here");
  EXPECT_EQ(error_of("(world w))"), "test.rpl:1:10: unexpected ')'");
  EXPECT_EQ(error_of("(world w #(1 2))"),
            "test.rpl:1:10: expected a list, symbol, number or string");
  EXPECT_EQ(error_of("(world w (a . b))"),
            "test.rpl:1:10: a dotted list has no meaning in a world file");
  EXPECT_EQ(error_of(std::string(200, '(')).rfind("test.rpl:1:200: end of file", 0), 0u);
}

TEST(WorldFile, StructuralFaultsNameWhatWasExpected) {
  EXPECT_NE(error_of("(room)").find("test.rpl:1:1: expected a (world NAME ...) form"),
            std::string::npos);
  EXPECT_NE(error_of("(world w)").find("needs a (room ...)"), std::string::npos);
  EXPECT_NE(error_of(std::string(kRoom) + " (sofa s))").find("test.rpl:2:2: unknown clause 'sofa'"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kRoom) + " (table t :pose (0 0) :size (1 1 1)))")
                .find("expected a pose (x y theta)"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kRoom) + " (table t :pose (0 0 zero) :size (1 1 1)))")
                .find("test.rpl:2:22: expected a number, found a symbol"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kRoom) + " (table t :pose (1e400 0 0) :size (1 1 1)))")
                .find("test.rpl:2:18: float out of range"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kRoom) + " (table t :size (1 1 1)))").find("missing :pose"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kRoom) + " (table t :pose (0 0 0) :size (1 1 1))\n"
                                          " (table t :pose (1 1 0) :size (1 1 1)))")
                .find("test.rpl:3:9: the name 't' is used twice"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kRoom) + " (table t :pose (5 0 0) :size (1 1 1)))")
                .find("does not fit inside the room"),
            std::string::npos);
}

// Found writing fuzz/world_fuzzer (fuzz/regressions/world/room-too-large-for-the-grid): a room
// 2e300 m across validated, and the navigation grid's cell count overflowed an int.
TEST(WorldFile, ARoomTooLargeToMapIsAnErrorAtTheWorld) {
  EXPECT_EQ(error_of("(world w\n (room :min (-1e300 -2) :max (1e300 2)))"),
            "test.rpl:1:1: the room must be at most 50 m on a side (the navigation grid maps "
            "its floor in 5 cm cells)");
  EXPECT_NE(error_of("(world w (room :min (0 0) :max (2 50.5)))").find("at most 50 m"),
            std::string::npos);
  EXPECT_EQ(error_of("(world w (room :min (-25 -25) :max (25 25)))"), "");
}

TEST(WorldFile, AMissingFileIsAnErrorNamingIt) {
  try {
    load_world_file("/nonexistent/world.rpl");
    FAIL() << "no error";
  } catch (const WorldFileError& e) {
    EXPECT_EQ(e.file, "/nonexistent/world.rpl");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(WorldFile, TheConverterAcceptsADatumTreeFromAnyReader) {
  // Built by hand, as an adapter from the runtime's reader would build it.
  auto sym = [](const char* s) {
    Datum d;
    d.kind = Datum::Kind::Symbol;
    d.text = s;
    return d;
  };
  auto num = [](double v) {
    Datum d;
    d.kind = Datum::Kind::Number;
    d.number = v;
    return d;
  };
  auto list = [](std::vector<Datum> items) {
    Datum d;
    d.items = std::move(items);
    return d;
  };
  const Datum world = list({sym("world"), sym("tiny"),
                            list({sym("room"), sym(":min"), list({num(-1), num(-1)}), sym(":max"),
                                  list({num(1), num(1)})})});
  const WorldSpec w = world_from_datums({world}, "built");
  EXPECT_EQ(w.name, "tiny");
  EXPECT_DOUBLE_EQ(w.room.max.x, 1);
}

TEST(WorldFile, DeeplyNestedInputIsRefusedNotOverflowed) {
  const std::string deep = std::string(100000, '(') + std::string(100000, ')');
  EXPECT_NE(error_of(deep).find("nested too deeply"), std::string::npos);
}

}  // namespace
}  // namespace arplan::sim
