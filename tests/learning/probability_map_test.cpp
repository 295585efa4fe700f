// The ARPLACE grid: lookup, argmax, proportional sampling, thresholding, CSV, size limits.
#include "learning/probability_map.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace arplan::learning {
namespace {

TEST(ProbabilityMap, LooksUpTheCellOfAPointAndZeroOffTheGrid) {
  ProbabilityMap m({1.0, 2.0}, 0.1, 4, 3);
  m.at(2, 1) = 0.5f;
  EXPECT_DOUBLE_EQ(m.probability({1.2, 2.1}), 0.5);
  EXPECT_DOUBLE_EQ(m.probability({1.24, 2.06}), 0.5);  // within the cell's half width
  EXPECT_DOUBLE_EQ(m.probability({1.1, 2.1}), 0.0);
  EXPECT_DOUBLE_EQ(m.probability({0.9, 2.1}), 0.0);  // left of the grid
  EXPECT_DOUBLE_EQ(m.probability({1.2, 9.0}), 0.0);
  EXPECT_EQ(m.centre(3, 2), Eigen::Vector2d(1.0 + 0.1 * 3, 2.0 + 0.1 * 2));
}

TEST(ProbabilityMap, ArgmaxOfEquallyNearMaximaIsTheFirstInRowMajorOrder) {
  ProbabilityMap m({0, 0}, 1, 3, 3);
  m.at(2, 0) = 0.8f;
  m.at(0, 2) = 0.8f;
  m.at(1, 1) = 0.3f;
  EXPECT_FLOAT_EQ(m.max(), 0.8f);
  const MapCell best = m.argmax();
  EXPECT_EQ(best.position, Eigen::Vector2d(2, 0));
  EXPECT_FLOAT_EQ(best.probability, 0.8f);
  EXPECT_THROW(ProbabilityMap().argmax(), std::domain_error);
}

TEST(ProbabilityMap, ArgmaxOfAPlateauIsItsMiddleNotItsRim) {
  ProbabilityMap m({0, 0}, 1, 9, 7);
  for (int ix = 2; ix <= 6; ++ix) {
    for (int iy = 1; iy <= 3; ++iy) m.at(ix, iy) = 1.0f;
  }
  m.at(4, 5) = 0.9f;
  const MapCell best = m.argmax();
  EXPECT_EQ(best.position, Eigen::Vector2d(4, 2));
  EXPECT_FLOAT_EQ(best.probability, 1.0f);
}

TEST(ProbabilityMap, SamplesInProportionToProbability) {
  ProbabilityMap m({0, 0}, 1, 4, 1);
  m.at(1, 0) = 0.25f;
  m.at(3, 0) = 0.75f;
  std::mt19937_64 rng(3);
  int at3 = 0, at1 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = m.sample(rng);
    if (p.x() == 3) ++at3;
    if (p.x() == 1) ++at1;
  }
  EXPECT_EQ(at1 + at3, n);
  EXPECT_NEAR(double(at3) / n, 0.75, 0.015);
  EXPECT_THROW(ProbabilityMap({0, 0}, 1, 2, 2).sample(rng), std::domain_error);
}

TEST(ProbabilityMap, ThresholdingZeroesTheCellsBelow) {
  ProbabilityMap m({0, 0}, 1, 3, 1);
  m.at(0, 0) = 0.2f;
  m.at(1, 0) = 0.85f;
  m.at(2, 0) = 0.9f;
  m.heading = 1.5;
  const ProbabilityMap t = m.thresholded(0.85);
  EXPECT_EQ(t.cells(), (std::vector<float>{0, 0.85f, 0.9f}));
  EXPECT_EQ(t.heading, 1.5);
  EXPECT_FLOAT_EQ(m.at(0, 0), 0.2f);
}

TEST(ProbabilityMap, CsvHasAHeaderAndOneLinePerCell) {
  ProbabilityMap m({0.5, -1}, 0.25, 2, 2);
  m.at(1, 1) = 0.5f;
  EXPECT_EQ(m.csv(),
            "x,y,probability\n0.5000,-1.0000,0\n0.7500,-1.0000,0\n0.5000,-0.7500,0\n"
            "0.7500,-0.7500,0.5\n");
  const auto dir = std::filesystem::temp_directory_path() / "arplan_probability_map_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "map.csv").string();
  m.write_csv(path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), m.csv());
  EXPECT_THROW(m.write_csv((dir / "no-such-dir" / "map.csv").string()), std::runtime_error);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // no temp left
  std::filesystem::remove_all(dir);
}

TEST(ProbabilityMap, AGridTooLargeForMemoryIsAClearError) {
  try {
    ProbabilityMap({0, 0}, 0.025, 40000, 40000);
    FAIL() << "a 1.6e9-cell grid was allocated";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exceed the limit"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ProbabilityMap({0, 0}, 0, 2, 2), std::invalid_argument);
  EXPECT_THROW(ProbabilityMap({0, 0}, 0.1, -1, 2), std::invalid_argument);
}

}  // namespace
}  // namespace arplan::learning
