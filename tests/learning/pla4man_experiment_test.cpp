// The PLA4MAN-versus-FIXED experiment on the kitchen with the shipped models: deterministic for
// any number of threads, and refusing requests it cannot run.
#include "learning/pla4man_experiment.hpp"

#include <gtest/gtest.h>

#include "learning/sim_geometry.hpp"
#include "sim/world_file.hpp"

namespace arplan::learning {
namespace {

sim::WorldSpec kitchen() {
  return sim::load_world_file(std::string(ARPLAN_SOURCE_DIR) + "/examples/worlds/kitchen.rpl");
}

Pla4manRequest small_request(int threads) {
  const Gsm& gsm = shipped_gsm(Arm::Left);
  Pla4manRequest rq;
  rq.cups = {{-0.15, 0.15}, {0.0, 0.2}};
  rq.sigmas = {0.0, 0.06};
  rq.episodes = 24;
  rq.fixed_offset = gsm.fixed_offset;
  rq.robot = RobotPoseDistribution::gaussian(Eigen::Matrix2d::Identity() * 0.0009);
  rq.samples = 30;
  rq.seed = 11;
  rq.threads = threads;
  return rq;
}

TEST(Pla4manVsFixed, IsTheSameOnOneAndTwoThreads) {
  const sim::WorldSpec world = kitchen();
  const auto one = pla4man_vs_fixed(world, shipped_gsm(Arm::Left), small_request(1));
  const auto two = pla4man_vs_fixed(world, shipped_gsm(Arm::Left), small_request(2));
  ASSERT_EQ(one.size(), 2u);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].pla4man_successes, two[i].pla4man_successes);
    EXPECT_EQ(one[i].fixed_successes, two[i].fixed_successes);
    EXPECT_EQ(one[i].episodes, 24);
    EXPECT_GE(one[i].p_value, 0);
    EXPECT_LE(one[i].p_value, 1);
  }
  EXPECT_DOUBLE_EQ(one[1].sigma, 0.06);
}

TEST(Pla4manVsFixed, WithoutUncertaintyBothMethodsMostlySucceed) {
  Pla4manRequest rq = small_request(0);
  rq.sigmas = {0.0};
  const auto levels = pla4man_vs_fixed(kitchen(), shipped_gsm(Arm::Left), rq);
  EXPECT_GE(levels[0].pla4man_rate(), 0.75);
  EXPECT_GE(levels[0].fixed_rate(), 0.6);
}

TEST(Pla4manVsFixed, RefusesRequestsItCannotRun) {
  const sim::WorldSpec world = kitchen();
  const Gsm& gsm = shipped_gsm(Arm::Left);
  Pla4manRequest rq = small_request(1);
  rq.cups = {};
  EXPECT_THROW(pla4man_vs_fixed(world, gsm, rq), std::invalid_argument);
  rq = small_request(1);
  rq.cups = {{2.5, -2.0}};  // on the floor, off every table
  EXPECT_THROW(pla4man_vs_fixed(world, gsm, rq), std::invalid_argument);
  rq = small_request(1);
  rq.sigmas = {-0.01};
  EXPECT_THROW(pla4man_vs_fixed(world, gsm, rq), std::invalid_argument);
  rq = small_request(1);
  rq.episodes = 0;
  EXPECT_THROW(pla4man_vs_fixed(world, gsm, rq), std::invalid_argument);
}

TEST(ShippedModels, CarryFixedsOffsetLearnedFromTheSameExperience) {
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const Gsm& g = shipped_gsm(arm);
    ASSERT_TRUE(g.has_fixed_offset);
    EXPECT_LT(g.fixed_offset.y(), -0.3);  // in front of the edge, clear of the table
    EXPECT_GT(g.fixed_offset_success_rate, 0.7);
  }
  // Each arm stands beside its cup on its own side.
  EXPECT_GT(shipped_gsm(Arm::Left).fixed_offset.x(), shipped_gsm(Arm::Right).fixed_offset.x());
}

}  // namespace
}  // namespace arplan::learning
