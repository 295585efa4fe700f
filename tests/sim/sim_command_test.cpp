// The `sim` command front end: JSON results, files written, usage errors returning 2 and bad
// world files returning 1 with their position.
#include "sim/sim_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

struct CommandRun {
  int code;
  std::string out, err;
};

CommandRun run(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int code = run_sim_command(args, out, err);
  return {code, out.str(), err.str()};
}

TEST(SimCommand, ScenarioPrintsOneJsonResult) {
  const CommandRun r = run({"scenario", "--world", testing::kitchen_path(), "--robot",
                            "-0.15,-0.45", "--cup", "-0.2,0.1", "--arm", "left", "--seed", "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("success").get<bool>()) << r.out;
  EXPECT_EQ(j.at("reason"), "none");
  EXPECT_GT(j.at("duration").get<double>(), 0);
  EXPECT_EQ(j.at("arm"), "left");
}

// The episode drives from the start: its goal, the pose it really reached and its belief,
// with the belief's covariance, are in the result, and a start the base cannot stand at is an
// error naming the option.
TEST(SimCommand, ScenarioReportsTheGoalThePoseReachedAndTheBelief) {
  const CommandRun r =
      run({"scenario", "--world", testing::kitchen_path(), "--robot", "-0.15,-0.45", "--start",
           "1.5,-1.8,0", "--cup", "-0.2,0.1", "--arm", "left", "--seed", "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("goal").at("x"), -0.15);
  EXPECT_NE(j.at("reached").at("x"), -0.15);
  EXPECT_NE(j.at("belief").at("x"), j.at("reached").at("x"));
  EXPECT_EQ(j.at("belief_covariance").size(), 3u);
  EXPECT_GT(j.at("belief_covariance")[0].get<double>(), 0);
  const CommandRun bad = run({"scenario", "--world", testing::kitchen_path(), "--robot",
                              "-0.15,-0.45", "--start", "-0.2,0.3", "--cup", "-0.2,0.1"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(bad.err,
            "sim scenario: --start -0.2,0.3: the start (-0.2, 0.3) would stand inside "
            "'table-1'\n");
}

TEST(SimCommand, ScenarioReportsAFailureAsAResultNotAnError) {
  // A pose the base can stand at, too far from the cup for the arm.
  const CommandRun r = run({"scenario", "--world", testing::kitchen_path(), "--robot", "-0.2,-0.9",
                            "--cup", "-0.2,0.1", "--arm", "right"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("success").get<bool>());
  EXPECT_EQ(j.at("reason"), "ik-failure");
}

TEST(SimCommand, APositionTheWorldCannotHaveIsAnErrorLikeABadWorldFiles) {
  const CommandRun inside = run({"scenario", "--world", testing::kitchen_path(), "--robot",
                                 "-0.2,0.3", "--cup", "-0.2,0.1", "--arm", "right"});
  EXPECT_EQ(inside.code, 1);
  EXPECT_EQ(inside.out, "");
  EXPECT_EQ(inside.err,
            "sim scenario: --robot -0.2,0.3: the robot at (-0.2, 0.3) would stand inside "
            "'table-1'\n");
  const auto png = (std::filesystem::temp_directory_path() / "arplan-off-table.png").string();
  std::filesystem::remove(png);
  const CommandRun off = run(
      {"sweep", "--world", testing::kitchen_path(), "--cup", "9,9", "--arm", "left", "--png", png});
  EXPECT_EQ(off.code, 1);
  EXPECT_EQ(off.out, "");
  EXPECT_EQ(off.err,
            "sim sweep: --cup 9,9: cup 'cup-1' is off its support 'table-1' at (9.000000, "
            "9.000000)\n");
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(SimCommand, SweepWritesPngAndCsv) {
  const auto dir = std::filesystem::temp_directory_path() / "arplan-sim-command-test";
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "map.png").string(), csv = (dir / "map.csv").string();
  const CommandRun r =
      run({"sweep", "--world", testing::kitchen_path(), "--cup", "-0.2,0.1", "--arm", "right",
           "--png", png, "--csv", csv, "--extent", "0.5", "--episodes", "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("cells"), 1600);
  EXPECT_EQ(j.at("episodes"), 3);
  EXPECT_GT(j.at("successes").get<int>(), 0);
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,y,rate,successes,episodes,reason");
  // Not a terminal: no progress bar on the error stream.
  EXPECT_EQ(r.err, "");
  std::filesystem::remove_all(dir);
}

TEST(SimCommand, RenderDrawsTheWorldAndAPlannedPath) {
  const auto png = (std::filesystem::temp_directory_path() / "arplan-sim-render.png").string();
  const CommandRun r =
      run({"render", "--world", testing::kitchen_path(), "--png", png, "--path", "1.0,1.5,0"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("path_reason"), "none");
  EXPECT_GT(j.at("path_length").get<double>(), 3.0);
  EXPECT_TRUE(std::filesystem::exists(png));
  std::filesystem::remove(png);
}

TEST(SimCommand, UsageErrorsReturnTwo) {
  EXPECT_EQ(run({}).code, 2);
  EXPECT_EQ(run({"fly"}).code, 2);
  EXPECT_EQ(run({"sweep", "--world", testing::kitchen_path(), "--cup", "0,0.1"}).code, 2);
  EXPECT_EQ(run({"sweep", "--world", testing::kitchen_path(), "--cup", "0,0.1", "--arm", "middle",
                 "--png", "x.png"})
                .code,
            2);
  EXPECT_EQ(
      run({"scenario", "--world", testing::kitchen_path(), "--robot", "a,b", "--cup", "0,0"}).code,
      2);
  EXPECT_EQ(
      run({"scenario", "--world", testing::kitchen_path(), "--robot", "0", "--cup", "0,0"}).code,
      2);
  const CommandRun r = run({"render", "--world"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("needs a value"), std::string::npos);
  EXPECT_NE(r.err.find("usage:"), std::string::npos);
}

TEST(SimCommand, ABadWorldFileIsReportedWithItsPosition) {
  const auto path = (std::filesystem::temp_directory_path() / "arplan-bad-world.rpl").string();
  {
    std::ofstream(path)
        << "(world w\n  (room :min (-1 -1) :max (1 1))\n  (cup c :on t :at (0 0)))\n";
  }
  const CommandRun r = run({"render", "--world", path, "--png", path + ".png"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind(path + ":3:3: ", 0), 0u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path + ".png"));
  std::filesystem::remove(path);
}

TEST(SimCommand, NanAndHugeNumbersAreClearErrorsNotCrashes) {
  const CommandRun not_a_number =
      run({"scenario", "--world", testing::kitchen_path(), "--robot", "nan,0", "--cup", "0,0.1"});
  EXPECT_EQ(not_a_number.code, 2);
  EXPECT_NE(not_a_number.err.find("--robot: 'nan' is not a finite number"), std::string::npos)
      << not_a_number.err;
  const CommandRun far =
      run({"scenario", "--world", testing::kitchen_path(), "--robot", "1e300,0", "--cup", "0,0.1"});
  EXPECT_EQ(far.code, 1);
  EXPECT_NE(far.err.find("is not on the room's floor"), std::string::npos) << far.err;
  const auto png = (std::filesystem::temp_directory_path() / "arplan-nan.png").string();
  std::filesystem::remove(png);
  const CommandRun path =
      run({"render", "--world", testing::kitchen_path(), "--png", png, "--path", "nan,nan"});
  EXPECT_EQ(path.code, 2);
  EXPECT_FALSE(std::filesystem::exists(png));
}

}  // namespace
}  // namespace arplan::sim
