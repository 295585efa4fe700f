// Perception noise: unbiased, with the spread the reported covariance claims, growing with
// distance, limited to the field of view, and the same for the same seed.
#include "sim/perception.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

struct Stats {
  double mx = 0, my = 0, cxx = 0, cxy = 0, cyy = 0;
};

// Sample mean and covariance of the estimate's error over n perceptions from `robot`.
Stats sample(const Pose2& robot, int n, Detection* last = nullptr) {
  SimWorld w(testing::one_table_room(), 42);
  EXPECT_EQ(w.place_robot(robot), Reason::None);
  const Vec3 truth = w.cup("cup")->position;
  std::vector<Vec2> err;
  for (int i = 0; i < n; ++i) {
    const PerceptionResult r = perceive(w, "cup");
    EXPECT_TRUE(r.ok());
    if (r.detections.empty()) return {};
    err.push_back({r.detections[0].position.x - truth.x, r.detections[0].position.y - truth.y});
    if (last) *last = r.detections[0];
  }
  Stats s;
  for (const Vec2& e : err) s.mx += e.x / n, s.my += e.y / n;
  for (const Vec2& e : err) {
    s.cxx += (e.x - s.mx) * (e.x - s.mx) / (n - 1);
    s.cxy += (e.x - s.mx) * (e.y - s.my) / (n - 1);
    s.cyy += (e.y - s.my) * (e.y - s.my) / (n - 1);
  }
  return s;
}

TEST(Perception, NoiseIsUnbiasedAndMatchesTheReportedCovariance) {
  const int n = 4000;
  Detection d;
  // Seen obliquely, so the covariance has an off-diagonal term.
  const Stats s = sample({-0.8, -1.0, std::atan2(1.1, 0.8)}, n, &d);
  const double sxx = std::sqrt(d.covariance[0]), syy = std::sqrt(d.covariance[2]);
  EXPECT_LT(std::abs(s.mx), 4 * sxx / std::sqrt(n));
  EXPECT_LT(std::abs(s.my), 4 * syy / std::sqrt(n));
  EXPECT_NEAR(s.cxx / d.covariance[0], 1.0, 0.1);
  EXPECT_NEAR(s.cyy / d.covariance[2], 1.0, 0.1);
  EXPECT_NEAR(s.cxy, d.covariance[1], 0.1 * std::sqrt(d.covariance[0] * d.covariance[2]));
  EXPECT_GT(std::abs(d.covariance[1]), 0.1 * std::sqrt(d.covariance[0] * d.covariance[2]));
}

TEST(Perception, ErrorsGrowWithDistance) {
  Detection near, far;
  const Stats a = sample({0, -0.4, kPi / 2}, 1500, &near);
  const Stats b = sample({0, -1.7, kPi / 2}, 1500, &far);
  EXPECT_GT(far.range, near.range + 1.0);
  EXPECT_GT(far.covariance[0], 1.5 * near.covariance[0]);
  EXPECT_GT(b.cxx + b.cyy, 1.5 * (a.cxx + a.cyy));
}

TEST(Perception, OnlyObjectsInTheFieldOfViewAreSeen) {
  SimWorld w(testing::one_table_room(), 1);
  ASSERT_EQ(w.place_robot({0, -1.0, -kPi / 2}), Reason::None);  // back to the table
  const double t0 = w.now();
  const PerceptionResult r = perceive(w, "cup");
  EXPECT_EQ(r.reason, Reason::NotVisible);
  EXPECT_GT(w.now(), t0);
  ASSERT_EQ(w.place_robot({0, -1.0, kPi / 2}), Reason::None);
  EXPECT_TRUE(perceive(w, "cup").ok());
  EXPECT_EQ(w.events().back().kind, EventKind::ObjectPerceived);
}

TEST(Perception, AnUnknownNameIsReportedAsSuch) {
  SimWorld w(testing::one_table_room(), 1);
  EXPECT_EQ(perceive(w, "teapot").reason, Reason::UnknownObject);
}

TEST(Perception, TheSameSeedGivesTheSameEstimates) {
  auto estimate = [](uint64_t seed) {
    SimWorld w(testing::one_table_room(), seed);
    return perceive(w, "cup").detections.at(0).position.x;
  };
  EXPECT_EQ(estimate(5), estimate(5));
  EXPECT_NE(estimate(5), estimate(6));
}

}  // namespace
}  // namespace arplan::sim
