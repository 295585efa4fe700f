// Joint places: products over the cells aligned grids share, and arm assignments.
#include <gtest/gtest.h>

#include "learning/arplace.hpp"
#include "synthetic_gsm.hpp"

namespace arplan::learning {
namespace {

ProbabilityMap filled(Eigen::Vector2d origin, int nx, int ny, float value, double res = 0.1) {
  ProbabilityMap m(origin, res, nx, ny);
  std::fill(m.cells().begin(), m.cells().end(), value);
  return m;
}

TEST(Product, MultipliesTheCellsAlignedGridsShare) {
  ProbabilityMap a = filled({0, 0}, 4, 3, 0.5f);
  a.at(3, 2) = 0.9f;
  ProbabilityMap b = filled({0.2, 0.1}, 5, 5, 0.8f);
  b.at(1, 1) = 0.5f;  // at (0.3, 0.2), a's (3, 2)
  const ProbabilityMap p = product({&a, &b});
  EXPECT_NEAR(p.origin().x(), 0.2, 1e-12);
  EXPECT_NEAR(p.origin().y(), 0.1, 1e-12);
  EXPECT_EQ(p.nx(), 2);
  EXPECT_EQ(p.ny(), 2);
  EXPECT_FLOAT_EQ(p.at(0, 0), 0.4f);
  EXPECT_FLOAT_EQ(p.at(1, 1), 0.45f);
  EXPECT_FLOAT_EQ(p.probability({0.3, 0.2}), 0.45f);
}

TEST(Product, RefusesMisalignedDisjointAndMixedResolutionGrids) {
  const ProbabilityMap a = filled({0, 0}, 4, 4, 1);
  const ProbabilityMap shifted = filled({0.05, 0}, 4, 4, 1);
  const ProbabilityMap far = filled({10, 10}, 4, 4, 1);
  const ProbabilityMap fine = filled({0, 0}, 4, 4, 1, 0.05);
  EXPECT_THROW(product({&a, &shifted}), ArplaceError);
  EXPECT_THROW(product({&a, &far}), ArplaceError);
  EXPECT_THROW(product({&a, &fine}), ArplaceError);
  EXPECT_THROW(product({}), ArplaceError);
}

TEST(Product, MapsForTwoCupsAlignWithoutResampling) {
  ArplaceRequest r;
  r.table = testing::kitchen_table();
  r.object.mean = {0.113, 0.21};
  const Arplace one = compute_arplace(testing::circle_gsm(), r);
  r.object.mean = {0.417, 0.19};
  const Arplace two = compute_arplace(testing::circle_gsm(), r);
  const ProbabilityMap joint = product({&one.map, &two.map});
  // Two circles of 0.3 m whose centres are 0.3 m apart share a lens where both are 1.
  EXPECT_FLOAT_EQ(joint.max(), 1.0f);
  const Eigen::Vector2d best = joint.argmax().position;
  EXPECT_EQ(one.map.probability(best) * two.map.probability(best), 1.0);
}

TEST(MergeObjects, ChoosesTheAssignmentWithTheLargerMaximum) {
  // L1 * R2 peaks at 0.3, R1 * L2 at 0.72.
  const ProbabilityMap l1 = filled({0, 0}, 3, 3, 0.5f), r1 = filled({0, 0}, 3, 3, 0.9f);
  const ProbabilityMap l2 = filled({0, 0}, 3, 3, 0.8f), r2 = filled({0, 0}, 3, 3, 0.6f);
  const JointPlace j = merge_objects({{&l1, &r1}, {&l2, &r2}});
  EXPECT_EQ(j.arms, (std::vector<Arm>{Arm::Right, Arm::Left}));
  EXPECT_FLOAT_EQ(j.map.max(), 0.72f);
  // Reversed strengths: the other assignment.
  const JointPlace k = merge_objects({{&r1, &l1}, {&r2, &l2}});
  EXPECT_EQ(k.arms, (std::vector<Arm>{Arm::Left, Arm::Right}));
  // One object: its better arm; a tie goes to the left.
  EXPECT_EQ(merge_objects({{&l1, &r1}}).arms, std::vector<Arm>{Arm::Right});
  EXPECT_EQ(merge_objects({{&l1, &l1}}).arms, std::vector<Arm>{Arm::Left});
  // An arm without a map (nullptr) is never assigned.
  EXPECT_EQ(merge_objects({{&l1, nullptr}, {&l2, &r2}}).arms,
            (std::vector<Arm>{Arm::Left, Arm::Right}));
}

TEST(MergeObjects, MoreObjectsThanArmsOrMissingMapsAreErrors) {
  const ProbabilityMap m = filled({0, 0}, 3, 3, 0.5f);
  EXPECT_THROW(merge_objects({{&m, &m}, {&m, &m}, {&m, &m}}), ArplaceError);
  EXPECT_THROW(merge_objects({}), ArplaceError);
  EXPECT_THROW(merge_objects({{&m}}), ArplaceError);
  EXPECT_THROW(merge_objects({{&m, nullptr}, {&m, nullptr}}), ArplaceError);
}

}  // namespace
}  // namespace arplan::learning
