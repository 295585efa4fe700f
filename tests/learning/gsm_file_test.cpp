// The GSM file: a round trip keeps every field, and each kind of damage is an error naming the
// file and the fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "learning/gsm.hpp"
#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

namespace fs = std::filesystem;

class GsmFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("arplan_gsm_file_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  // The message of reading `text` from a file called `name`.
  std::string error_reading(const std::string& name, const std::string& text) const {
    const std::string p = write(name, text);
    try {
      read_gsm(p);
    } catch (const GsmError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(p + ": ", 0), 0u) << "the message does not start with the file: " << m;
      return m;
    }
    return "no error";
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
  fs::path dir_;
};

void expect_same(const Gsm& a, const Gsm& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.arm, b.arm);
  EXPECT_EQ(a.table_height, b.table_height);
  EXPECT_EQ(a.training_table.name, b.training_table.name);
  EXPECT_EQ(a.training_table.centre, b.training_table.centre);
  EXPECT_EQ(a.training_table.length, b.training_table.length);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.modes, b.modes);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.t_min, b.t_min);
  EXPECT_EQ(a.t_max, b.t_max);
  EXPECT_EQ(a.stats.world, b.stats.world);
  EXPECT_EQ(a.stats.positions, b.stats.positions);
  EXPECT_EQ(a.stats.episodes_per_position, b.stats.episodes_per_position);
  EXPECT_EQ(a.stats.seed, b.stats.seed);
  EXPECT_EQ(a.stats.eigenvalues, b.stats.eigenvalues);
  EXPECT_EQ(a.stats.mode_correlation, b.stats.mode_correlation);
  EXPECT_EQ(a.stats.notes, b.stats.notes);
}

TEST_F(GsmFile, RoundTripsEveryField) {
  Gsm g = testing::circle_gsm(0.25, {0.05, -0.55}, Arm::Right);
  g.stats.seed = 18446744073709551615ull;
  g.stats.svm_test_error = 0.05;
  g.mean[3] = 0.1 + 1e-15;  // shortest round-trip formatting keeps every bit
  write_gsm(g, path("right.gsm.json"));
  const Gsm back = read_gsm(path("right.gsm.json"));
  expect_same(g, back);
  EXPECT_EQ(back.stats.svm_test_error, 0.05);
  expect_same(g, parse_gsm(gsm_json(g), "text"));
  EXPECT_EQ(back.boundary({0.1, 0.2}), g.boundary({0.1, 0.2}));
}

TEST_F(GsmFile, WritingReplacesTheFileWholeAndRefusesABadModel) {
  const std::string p = path("left.gsm.json");
  write_gsm(testing::circle_gsm(0.2), p);
  write_gsm(testing::circle_gsm(0.4), p);
  EXPECT_EQ(read_gsm(p).mean, testing::circle_gsm(0.4).mean);
  Gsm nan = testing::circle_gsm();
  nan.modes(5, 1) = std::nan("");
  EXPECT_THROW(write_gsm(nan, p), GsmError);
  EXPECT_EQ(read_gsm(p).mean, testing::circle_gsm(0.4).mean);
  EXPECT_THROW(write_gsm(testing::circle_gsm(), path("no-such-dir/x.json")), GsmError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);  // no temporary left
}

TEST_F(GsmFile, AMissingFileIsNamed) {
  try {
    read_gsm(path("absent.json"));
    FAIL();
  } catch (const GsmError& e) {
    EXPECT_EQ(std::string(e.what()),
              path("absent.json") + ": cannot open GSM file (missing or unreadable)");
  }
}

TEST_F(GsmFile, CorruptTruncatedAndEmptyFilesAreNamed) {
  const std::string good = gsm_json(testing::circle_gsm());
  EXPECT_NE(
      error_reading("truncated.json", good.substr(0, good.size() / 2)).find("truncated GSM file"),
      std::string::npos);
  EXPECT_NE(error_reading("corrupt.json", replaced(good, "\"mean\"", "\"mean\" ]"))
                .find("corrupt GSM file"),
            std::string::npos);
  EXPECT_NE(error_reading("empty.json", "").find("empty"), std::string::npos);
  EXPECT_NE(error_reading("array.json", "[1, 2]").find("not a GSM file"), std::string::npos);
  EXPECT_NE(error_reading("other.json", "{\"format\": \"png\"}").find("not a GSM file"),
            std::string::npos);
}

TEST_F(GsmFile, AnotherVersionIsNamed) {
  const std::string good = gsm_json(testing::circle_gsm());
  EXPECT_NE(error_reading("v2.json", replaced(good, "\"version\": 1", "\"version\": 2"))
                .find("GSM version 2, this build reads version 1"),
            std::string::npos);
}

TEST_F(GsmFile, WrongDimensionsAreNamedByField) {
  Gsm short_mean = testing::circle_gsm();
  short_mean.mean.conservativeResize(39);
  std::string text = gsm_json(testing::circle_gsm());
  // Drop the mean's last number.
  const size_t mean = text.find("\"mean\"");
  const size_t close = text.find(']', mean);
  const size_t comma = text.rfind(',', close);
  const std::string cut = text.substr(0, comma) + text.substr(close);
  EXPECT_NE(error_reading("mean39.json", cut).find("'mean': has 39 numbers, expected 40"),
            std::string::npos);
  EXPECT_THROW(write_gsm(short_mean, path("x.json")), GsmError);

  Gsm three_rows = testing::circle_gsm();
  three_rows.weights.conservativeResize(3, 1);
  EXPECT_THROW(write_gsm(three_rows, path("x.json")), GsmError);
  // A weights row one short of the two modes.
  const size_t w = text.find("\"weights\"");
  const size_t row_end = text.find(']', text.find('[', text.find('[', w) + 1));
  const size_t row_comma = text.rfind(',', row_end);
  const std::string short_row = text.substr(0, row_comma) + text.substr(row_end);
  EXPECT_NE(
      error_reading("weights.json", short_row).find("'weights[0]': has 1 numbers, expected 2"),
      std::string::npos);
}

TEST_F(GsmFile, NaNsMissingFieldsAndWrongTypesAreNamedByField) {
  Gsm g = testing::circle_gsm();
  g.mean[7] = 1234.5;
  const std::string text = gsm_json(g);
  EXPECT_NE(error_reading("nan.json", replaced(text, "1234.5", "null"))
                .find("'mean[7]': not a finite number"),
            std::string::npos);
  EXPECT_NE(error_reading("string.json", replaced(text, "1234.5", "\"x\""))
                .find("'mean[7]': expected a number"),
            std::string::npos);
  EXPECT_NE(error_reading("tmax.json", replaced(text, "\"t_max\"", "\"t_maximum\""))
                .find("'t_max': missing"),
            std::string::npos);
  EXPECT_NE(error_reading("arm.json", replaced(text, "\"left\"", "\"middle\""))
                .find("'arm': expected \"left\" or \"right\""),
            std::string::npos);
  EXPECT_NE(error_reading("stats.json", replaced(text, "\"seed\": 7", "\"seed\": -7"))
                .find("'stats.seed'"),
            std::string::npos);
  EXPECT_NE(error_reading("height.json",
                          replaced(text, "\"table_height\": 0.75", "\"table_height\": \"high\""))
                .find("'table_height': expected a number"),
            std::string::npos);
}

}  // namespace
}  // namespace arplan::learning
