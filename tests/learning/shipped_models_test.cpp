// The models shipped in learning/models/ are what this pipeline learns from the fixed seed:
// re-learned here, they must give the same boundaries within 2 mm at every training position
// (bit-identical on the machine that made them; the tolerance covers other compilers' and
// libsvm builds' rounding).
#include <gtest/gtest.h>

#include "learning/episodes.hpp"
#include "learning/gsm.hpp"
#include "learning/gsm_learning.hpp"
#include "sim/world_file.hpp"

using namespace arplan::learning;

namespace {

constexpr double kBoundaryTolerance = 0.002;  // metres

Gsm relearn(Arm arm) {
  const arplan::sim::WorldSpec world =
      arplan::sim::load_world_file(ARPLAN_SOURCE_DIR "/examples/worlds/kitchen.rpl");
  const TrainingSetup setup = training_setup(world);
  EpisodeRequest rq;  // the defaults: 350 episodes per position, seed 1, as rpl learn's
  rq.arm = arm;
  GsmLearningOptions o;
  o.world = world.name;
  o.position_set = setup.position_set;
  o.table = setup.table;
  const ExperienceSet experience = collect_experience(world, setup, rq);
  o.split_seed = experience.seed;
  return learn_gsm(experience, o).gsm;
}

void expect_same_model(const Gsm& shipped, const Gsm& learned) {
  EXPECT_EQ(shipped.arm, learned.arm);
  ASSERT_EQ(shipped.kept_modes(), learned.kept_modes());
  EXPECT_NEAR(shipped.stats.svm_test_error, learned.stats.svm_test_error, 0.005);
  EXPECT_NEAR(shipped.stats.svm_training_error, learned.stats.svm_training_error, 0.005);
  EXPECT_NEAR(shipped.stats.energy_kept, learned.stats.energy_kept, 0.005);
  for (double tx : {-0.45, -0.15, 0.15, 0.45}) {
    for (double ty : {0.1, 0.2, 0.3}) {
      const std::vector<Eigen::Vector2d> a = shipped.boundary({tx, ty});
      const std::vector<Eigen::Vector2d> b = learned.boundary({tx, ty});
      ASSERT_EQ(a.size(), b.size());
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_LT((a[k] - b[k]).norm(), kBoundaryTolerance) << "cup at " << tx << ", " << ty;
      }
    }
  }
}

}  // namespace

TEST(ShippedModels, AreTheKitchensModelsForEachArm) {
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const Gsm& g = shipped_gsm(arm);
    EXPECT_EQ(g.arm, arm);
    EXPECT_EQ(g.robot, "b21r");
    EXPECT_DOUBLE_EQ(g.table_height, 0.75);
    EXPECT_EQ(g.stats.world, "kitchen");
    EXPECT_EQ(g.stats.positions, 12);
    EXPECT_EQ(g.stats.episodes_per_position, 350);
    EXPECT_EQ(g.stats.seed, 1u);
    EXPECT_TRUE(g.in_training_range({0, 0.2}));
  }
}

TEST(ShippedModels, LeftIsWhatThePipelineLearnsFromTheFixedSeed) {
  expect_same_model(shipped_gsm(Arm::Left), relearn(Arm::Left));
}

TEST(ShippedModels, RightIsWhatThePipelineLearnsFromTheFixedSeed) {
  expect_same_model(shipped_gsm(Arm::Right), relearn(Arm::Right));
}
