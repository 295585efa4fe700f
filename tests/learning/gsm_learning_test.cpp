#include "learning/gsm_learning.hpp"

#include <gtest/gtest.h>

#include "learning/episodes.hpp"
#include "sim/world_file.hpp"

using namespace arplan::learning;
using Eigen::Vector2d;

namespace {

// Success inside a disc in front of the cup whose centre follows the cup: x with the cup's x,
// y back from the edge by the cup's depth. Every episode on a regular grid of base positions.
ExperienceSet synthetic_set() {
  ExperienceSet s;
  s.world = "synthetic";
  int position = 0;
  for (double ty : {0.1, 0.2, 0.3}) {
    for (double tx : {-0.45, -0.15, 0.15, 0.45}) {
      const Vector2d cup(tx, ty), centre(tx + 0.1, -0.3 - ty);
      for (double x = tx - 0.5; x <= tx + 0.5 + 1e-9; x += 0.04) {
        for (double y = -0.9; y <= -0.1 + 1e-9; y += 0.04) {
          const Vector2d robot(x, y);
          s.episodes.push_back({position, cup, robot, cup, robot, (robot - centre).norm() < 0.15});
        }
      }
      ++position;
    }
  }
  return s;
}

GsmLearningOptions kitchen_options() {
  GsmLearningOptions o;
  o.world = "kitchen";
  o.position_set = "fig-4";
  o.table = {"table-1", {0, 0.4}, 0, 1.6, 0.8, 0.75};
  return o;
}

}  // namespace

TEST(GsmLearning, TranslatedDiscsGiveAModelExactInTheCupPosition) {
  const GsmLearning l = learn_gsm(synthetic_set(), kitchen_options());
  ASSERT_EQ(l.positions.size(), 12u);
  for (const PositionModel& m : l.positions) {
    EXPECT_EQ(m.contours, 1);
    ASSERT_EQ(m.aligned.size(), 20u);
    Vector2d centroid = Vector2d::Zero();
    for (const Vector2d& p : m.aligned) centroid += p / 20;
    EXPECT_NEAR(centroid.x(), m.cup.x() + 0.1, 0.02);
    EXPECT_NEAR(centroid.y(), -0.3 - m.cup.y(), 0.02);
    EXPECT_LT(m.training_error, 0.02);
  }
  // The discs only translate, so two modes (x and y shifts) hold nearly all the energy, and
  // their weights are linear in T.
  const Gsm& g = l.gsm;
  EXPECT_EQ(g.kept_modes(), 2);
  EXPECT_GT(g.stats.energy_kept, 0.97);
  ASSERT_EQ(g.stats.mode_correlation.size(), 2u);
  EXPECT_GT(g.stats.mode_correlation[0], 0.99);
  EXPECT_GT(g.stats.mode_correlation[1], 0.99);
  EXPECT_EQ(g.weights.rows(), 3);
  EXPECT_EQ(g.mean.size(), 40);
  EXPECT_TRUE(g.t_min.isApprox(Vector2d(-0.45, 0.1)));
  EXPECT_TRUE(g.t_max.isApprox(Vector2d(0.45, 0.3)));
  EXPECT_EQ(g.stats.positions, 12);
  EXPECT_LT(g.stats.svm_test_error, 0.05);
  // The model's boundary for a training position lies where that position's aligned points do.
  for (const PositionModel& m : l.positions) {
    const Eigen::VectorXd b = g.weights.transpose() * Eigen::Vector3d(1, m.cup.x(), m.cup.y());
    const Eigen::VectorXd h = g.mean + g.modes * b;
    const std::vector<Vector2d> model = shape_points(h);
    for (int k = 0; k < 20; ++k) EXPECT_LT((model[k] - m.aligned[k]).norm(), 0.03);
  }
}

TEST(GsmLearning, TwoSuccessRegionsKeepTheOneWithMoreSuccessesAndSaySo) {
  ExperienceSet s = synthetic_set();
  for (Episode& e : s.episodes) {
    // A second, smaller island far to the side.
    if (e.position == 3 && (e.robot_edge - Vector2d(e.cup_edge.x() - 0.35, -0.75)).norm() < 0.07) {
      e.success = true;
    }
  }
  const GsmLearning l = learn_gsm(s, kitchen_options());
  EXPECT_EQ(l.positions[3].contours, 2);
  EXPECT_TRUE(l.positions[3].boundary.contains({0.45 + 0.1, -0.3 - 0.1}));
  ASSERT_EQ(l.gsm.stats.notes.size(), 1u);
  EXPECT_NE(l.gsm.stats.notes[0].find("position 3"), std::string::npos);
  EXPECT_NE(l.gsm.stats.notes[0].find("2 contours"), std::string::npos);
}

TEST(GsmLearning, UnlearnableSetsAreErrors) {
  ExperienceSet s = synthetic_set();
  for (Episode& e : s.episodes) {
    if (e.position == 2) e.success = false;
  }
  try {
    learn_gsm(s, kitchen_options());
    FAIL();
  } catch (const LearnError& e) {
    EXPECT_NE(std::string(e.what()).find("position 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("every episode failed"), std::string::npos) << e.what();
  }
  std::erase_if(s.episodes, [](const Episode& e) { return e.position > 1; });
  EXPECT_THROW(learn_gsm(s, kitchen_options()), LearnError);
}

TEST(GsmLearning, KitchenRunIsTheSameOnOneAndTwoThreads) {
  const arplan::sim::WorldSpec world =
      arplan::sim::load_world_file(ARPLAN_SOURCE_DIR "/examples/worlds/kitchen.rpl");
  const TrainingSetup setup = training_setup(world);
  EXPECT_EQ(setup.position_set, "fig-4");
  ASSERT_EQ(setup.cups.size(), 12u);
  EXPECT_LT(setup.frame.origin.norm(), 1e-12);
  EXPECT_TRUE(setup.frame.along.isApprox(Vector2d(1, 0)));
  EpisodeRequest rq;
  rq.arm = Arm::Left;
  rq.episodes_per_position = 60;
  rq.seed = 7;
  rq.threads = 1;
  const ExperienceSet one = collect_experience(world, setup, rq);
  rq.threads = 2;
  const ExperienceSet two = collect_experience(world, setup, rq);
  ASSERT_EQ(one.episodes.size(), 720u);
  EXPECT_EQ(experience_csv(one), experience_csv(two));
  int successes = 0;
  for (const Episode& e : one.episodes) {
    successes += e.success;
    EXPECT_LT(e.robot_edge.y(), 0);  // in front of the edge
    EXPECT_LE(std::abs(e.robot_edge.x() - e.cup_edge.x()), rq.region.half_width);
  }
  EXPECT_GT(successes, 0);
  const GsmLearning a = learn_gsm(one, kitchen_options());
  const GsmLearning b = learn_gsm(two, kitchen_options());
  EXPECT_EQ(a.gsm.mean, b.gsm.mean);
  EXPECT_EQ(a.gsm.weights, b.gsm.weights);
  EXPECT_EQ(a.gsm.stats.svm_test_error, b.gsm.stats.svm_test_error);
}

TEST(GsmLearning, WorldWithoutCupPositionsIsAnError) {
  arplan::sim::WorldSpec world =
      arplan::sim::load_world_file(ARPLAN_SOURCE_DIR "/examples/worlds/kitchen.rpl");
  world.cup_position_sets.clear();
  EXPECT_THROW(training_setup(world), LearnError);
  world = arplan::sim::load_world_file(ARPLAN_SOURCE_DIR "/examples/worlds/kitchen.rpl");
  EXPECT_THROW(training_setup(world, "nope"), LearnError);
}
