#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "learning/experience.hpp"

using namespace arplan::learning;

namespace {

ExperienceSet sample_set() {
  ExperienceSet s;
  s.world = "kitchen";
  s.arm = Arm::Right;
  s.seed = 42;
  s.episodes.push_back({0, {-0.45, 0.1}, {-0.5, -0.4}, {-0.45, 0.1}, {-0.5, -0.4}, true});
  s.episodes.push_back({1, {0.15, 0.2}, {0.3, -0.7}, {0.15, 0.2}, {0.1 / 3, -2.0 / 3}, false});
  return s;
}

std::string error_of(const std::string& text) {
  try {
    parse_experience_csv(text, "exp.csv");
  } catch (const ExperienceError& e) {
    return e.what();
  }
  return "";
}

const std::string kHeader = std::string(kExperienceColumns) + "\n";

}  // namespace

TEST(ExperienceCsv, RoundTrips) {
  const ExperienceSet s = sample_set();
  const ExperienceSet r = parse_experience_csv(experience_csv(s), "x");
  EXPECT_EQ(r.world, "kitchen");
  EXPECT_EQ(r.arm, Arm::Right);
  EXPECT_EQ(r.seed, 42u);
  ASSERT_EQ(r.episodes.size(), 2u);
  EXPECT_EQ(r.positions(), 2);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.episodes[i].position, s.episodes[i].position);
    EXPECT_TRUE(r.episodes[i].cup_world.isApprox(s.episodes[i].cup_world));
    EXPECT_EQ(r.episodes[i].robot_edge, s.episodes[i].robot_edge);  // exactly
    EXPECT_EQ(r.episodes[i].success, s.episodes[i].success);
  }
  EXPECT_EQ(experience_csv(r), experience_csv(s));
}

TEST(ExperienceCsv, FileRoundTripsAndMissingFileIsAnError) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "learning_experience_test.csv").string();
  write_experience(sample_set(), path);
  EXPECT_EQ(read_experience(path).episodes.size(), 2u);
  std::filesystem::remove(path);
  EXPECT_THROW(read_experience(path), ExperienceError);
}

TEST(ExperienceCsv, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(error_of(""),
            std::string("exp.csv:1: expected the column line '") + kExperienceColumns + "'");
  EXPECT_NE(error_of("position,x\n").find("exp.csv:1: expected the column line"),
            std::string::npos);
  EXPECT_EQ(error_of("# arm left\n" + kHeader + "0,1,2,3\n"),
            "exp.csv:3: expected 10 comma-separated fields, found 4");
  EXPECT_EQ(error_of(kHeader + "0,0,0,0,0,0,0,0,0,1\n0,a,0,0,0,0,0,0,0,1\n"),
            "exp.csv:3: expected a finite number for cup_x, found 'a'");
  EXPECT_EQ(error_of(kHeader + "0,0,0,0,0,0,0,0,0,2\n"),
            "exp.csv:2: expected an integer from 0 to 1 for success, found '2'");
  EXPECT_EQ(error_of(kHeader + "-1,0,0,0,0,0,0,0,0,1\n"),
            "exp.csv:2: expected an integer from 0 to 100000 for position, found '-1'");
  EXPECT_EQ(error_of(kHeader + "0,0,0,0,nan,0,0,0,0,1\n"),
            "exp.csv:2: expected a finite number for robot_y, found 'nan'");
  EXPECT_EQ(error_of("# arm middle\n" + kHeader),
            "exp.csv:1: expected the arm to be left or right, found 'middle'");
}
