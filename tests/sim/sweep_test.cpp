// The sweep: parallel runs give the same map as a sequential one, and its CSV lists every cell
// (its pictures are tested in map_render_test.cpp).
#include "sim/sweep.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

SweepRequest noisy_request(int threads) {
  SweepRequest rq;
  rq.cup = {0, 0.1};
  rq.arm = Arm::Left;
  rq.half_extent = 0.5;
  // Belief a little off the truth, so execution noise (and thus each cell's seed) matters.
  rq.estimate_offset = {0.024, 0.0};
  rq.seed = 77;
  rq.threads = threads;
  return rq;
}

TEST(Sweep, ParallelEpisodesGiveTheSequentialMap) {
  const WorldSpec w = testing::one_table_room();
  const SuccessMap one = sweep_success_map(w, noisy_request(1));
  const SuccessMap two = sweep_success_map(w, noisy_request(2));
  const SuccessMap five = sweep_success_map(w, noisy_request(5));
  ASSERT_EQ(one.outcome.size(), 40u * 40u);
  EXPECT_EQ(one.outcome, two.outcome);
  EXPECT_EQ(one.outcome, five.outcome);
  EXPECT_EQ(one.succeeded, two.succeeded);
  EXPECT_EQ(one.succeeded, five.succeeded);
  EXPECT_EQ(five.threads, 5);
  // The offset estimate makes some cells miss, so the seeds were exercised.
  EXPECT_GT(std::count(one.outcome.begin(), one.outcome.end(), Reason::MissedObject), 0);
  EXPECT_GT(one.successes(), 0);
}

TEST(Sweep, ADifferentSeedChangesOnlyTheNoisyCells) {
  const WorldSpec w = testing::one_table_room();
  SweepRequest a = noisy_request(2), b = noisy_request(2);
  // Without navigation's errors only the grasp's execution noise depends on the seed.
  a.noise = b.noise = NavigationNoise::none();
  b.seed = 78;
  const SuccessMap ma = sweep_success_map(w, a), mb = sweep_success_map(w, b);
  EXPECT_NE(ma.outcome, mb.outcome);
  for (size_t i = 0; i < ma.outcome.size(); ++i) {
    if (ma.outcome[i] != mb.outcome[i]) {
      EXPECT_TRUE(ma.outcome[i] == Reason::MissedObject || mb.outcome[i] == Reason::MissedObject);
    }
  }
}

// Each cell's rate is over several episodes that each navigate from the start and stop
// somewhere else near the cell: cells at the edge of the success region get rates between 0
// and 1, and more episodes give finer rates.
TEST(Sweep, EachCellGetsTheSuccessRateOfItsEpisodes) {
  const WorldSpec w = testing::one_table_room();
  SweepRequest rq = noisy_request(2);
  rq.estimate_offset = {0, 0};
  rq.episodes = 8;
  const SuccessMap m = sweep_success_map(w, rq);
  EXPECT_EQ(m.episodes, 8);
  int partial = 0, full = 0, total = 0;
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      const double r = m.rate(ix, iy);
      ASSERT_GE(r, 0.0);
      ASSERT_LE(r, 1.0);
      partial += r > 0 && r < 1;
      full += r == 1;
      total += m.succeeded[static_cast<size_t>(iy) * m.nx + ix];
      // A cell that never failed has no failure to show.
      if (r == 1) {
        EXPECT_EQ(m.at(ix, iy), Reason::None);
      } else {
        EXPECT_NE(m.at(ix, iy), Reason::None);
      }
    }
  }
  EXPECT_GT(full, 10);
  EXPECT_GT(partial, 20);
  EXPECT_EQ(total, m.successes());
  rq.episodes = 0;
  EXPECT_THROW(sweep_success_map(w, rq), std::invalid_argument);
}

TEST(Sweep, ReportsProgressUpToTheTotal) {
  int last = -1, total = 0;
  sweep_success_map(testing::one_table_room(), noisy_request(2), [&](int done, int of) {
    EXPECT_GE(done, last);
    last = done;
    total = of;
  });
  EXPECT_EQ(last, total);
  EXPECT_EQ(total, 1600);
}

TEST(Sweep, CsvHasOneLinePerCell) {
  const SuccessMap m = sweep_success_map(testing::one_table_room(), noisy_request(2));
  const std::string csv = success_map_csv(m);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1600);
  EXPECT_EQ(csv.rfind("x,y,rate,successes,episodes,reason\n", 0), 0u);
  EXPECT_NE(csv.find(",1.0000,5,5,\n"), std::string::npos);
  EXPECT_NE(csv.find(",0.0000,0,5,blocked\n"), std::string::npos);
}

TEST(Sweep, BadRequestsAreRefused) {
  const WorldSpec w = testing::one_table_room();
  SweepRequest rq = noisy_request(1);
  rq.cell = 0;
  EXPECT_THROW(sweep_success_map(w, rq), std::invalid_argument);
  rq = noisy_request(1);
  rq.cup.x = NAN;
  EXPECT_THROW(sweep_success_map(w, rq), std::invalid_argument);
  rq = noisy_request(1);
  rq.cup_name = "teapot";
  EXPECT_THROW(sweep_success_map(w, rq), std::invalid_argument);
}

}  // namespace
}  // namespace arplan::sim
