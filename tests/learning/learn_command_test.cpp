#include "learning/learn_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "learning/gsm.hpp"

using arplan::learning::run_learn_command;

namespace {

const std::string kWorld = ARPLAN_SOURCE_DIR "/examples/worlds/kitchen.rpl";

struct CommandRun {
  int status;
  std::string out, err;
};

CommandRun learn(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int status = run_learn_command(args, out, err);
  return {status, out.str(), err.str()};
}

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("learn_command_test_" + name)).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(LearnCommand, UsageErrorsAreStatusTwo) {
  EXPECT_EQ(learn({"--world", kWorld, "--arm", "left"}).status, 2);  // no --out
  const CommandRun bad_arm = learn({"--world", kWorld, "--arm", "middle", "--out", temp("x.json")});
  EXPECT_EQ(bad_arm.status, 2);
  EXPECT_NE(bad_arm.err.find("--arm expects left or right, got 'middle'"), std::string::npos);
  EXPECT_EQ(learn({"--world", kWorld, "--arm", "left", "--out", temp("x.json"), "--episodes", "x"})
                .status,
            2);
  EXPECT_EQ(learn({"--world", kWorld, "--arm", "left", "--out", temp("x.json"), "--experience",
                   "a.csv", "--from-experience", "b.csv"})
                .status,
            2);
  EXPECT_EQ(
      learn({"--world", kWorld, "--arm", "left", "--out", temp("x.json"), "--bogus", "1"}).status,
      2);
  EXPECT_FALSE(std::filesystem::exists(temp("x.json")));
}

TEST(LearnCommand, LearnsWritesTheExperienceAndRelearnsTheSameModel) {
  const std::string csv = temp("left.csv"), gsm = temp("left.json"), again = temp("again.json");
  const CommandRun r = learn({"--world", kWorld, "--arm", "left", "--episodes", "60", "--seed", "3",
                              "--threads", "2", "--out", gsm, "--experience", csv});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("SVM error, 66/33 split"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("paper"), std::string::npos);
  EXPECT_NE(r.out.find("wrote " + gsm), std::string::npos);
  const arplan::learning::Gsm g = arplan::learning::read_gsm(gsm);
  EXPECT_EQ(g.arm, arplan::learning::Arm::Left);
  EXPECT_EQ(g.stats.positions, 12);
  EXPECT_EQ(g.stats.episodes_per_position, 60);
  EXPECT_EQ(g.stats.seed, 3u);
  EXPECT_EQ(g.stats.position_set, "fig-4");

  const CommandRun re =
      learn({"--world", kWorld, "--arm", "left", "--out", again, "--from-experience", csv});
  ASSERT_EQ(re.status, 0) << re.err;
  EXPECT_EQ(slurp(again), slurp(gsm));

  const CommandRun wrong_arm = learn(
      {"--world", kWorld, "--arm", "right", "--out", temp("r.json"), "--from-experience", csv});
  EXPECT_EQ(wrong_arm.status, 1);
  EXPECT_NE(wrong_arm.err.find(csv + ": the experience is for the left arm, not the right"),
            std::string::npos)
      << wrong_arm.err;
  EXPECT_FALSE(std::filesystem::exists(temp("r.json")));
  for (const std::string& p : {csv, gsm, again}) std::filesystem::remove(p);
}

TEST(LearnCommand, BadFilesAreStatusOneNamingThem) {
  const std::string csv = temp("bad.csv");
  { std::ofstream(csv) << "# arm left\nposition,cup_x\n"; }
  const CommandRun bad = learn(
      {"--world", kWorld, "--arm", "left", "--out", temp("b.json"), "--from-experience", csv});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find(csv + ":2: expected the column line"), std::string::npos) << bad.err;
  std::filesystem::remove(csv);
  const CommandRun no_world =
      learn({"--world", temp("missing.rpl"), "--arm", "left", "--out", temp("b.json")});
  EXPECT_EQ(no_world.status, 1);
  EXPECT_NE(no_world.err.find("missing.rpl"), std::string::npos) << no_world.err;
  EXPECT_FALSE(std::filesystem::exists(temp("b.json")));
}
