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

TEST(SimCommand, ScenarioReportsAFailureAsAResultNotAnError) {
  const CommandRun r = run({"scenario", "--world", testing::kitchen_path(), "--robot", "-0.2,0.3",
                            "--cup", "-0.2,0.1", "--arm", "right"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("success").get<bool>());
  EXPECT_EQ(j.at("reason"), "blocked");
  EXPECT_EQ(j.at("collided_with"), "table-1");
}

TEST(SimCommand, SweepWritesPngAndCsv) {
  const auto dir = std::filesystem::temp_directory_path() / "arplan-sim-command-test";
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "map.png").string(), csv = (dir / "map.csv").string();
  const CommandRun r = run({"sweep", "--world", testing::kitchen_path(), "--cup", "-0.2,0.1",
                            "--arm", "right", "--png", png, "--csv", csv, "--extent", "0.5"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("cells"), 1600);
  EXPECT_GT(j.at("successes").get<int>(), 0);
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,y,success,reason");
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

TEST(SimCommand, NanAndHugeNumbersGiveResultsNotCrashes) {
  const CommandRun not_a_number =
      run({"scenario", "--world", testing::kitchen_path(), "--robot", "nan,0", "--cup", "0,0.1"});
  ASSERT_EQ(not_a_number.code, 0) << not_a_number.err;
  EXPECT_EQ(nlohmann::json::parse(not_a_number.out).at("reason"), "invalid-input");
  const CommandRun far =
      run({"scenario", "--world", testing::kitchen_path(), "--robot", "1e300,0", "--cup", "0,0.1"});
  ASSERT_EQ(far.code, 0) << far.err;
  EXPECT_EQ(nlohmann::json::parse(far.out).at("reason"), "out-of-bounds");
  const CommandRun path = run({"render", "--world", testing::kitchen_path(), "--png",
                               (std::filesystem::temp_directory_path() / "arplan-nan.png").string(),
                               "--path", "nan,nan"});
  EXPECT_EQ(path.code, 0);
  EXPECT_EQ(nlohmann::json::parse(path.out).at("path_reason"), "invalid-input");
}

}  // namespace
}  // namespace arplan::sim
