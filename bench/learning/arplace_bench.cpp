// The online ARPLACE half's figures against issue 10's targets, each beside a peer measured in
// the same process (absolute times drift on a shared machine):
//   - one ARPLACE query (100 samples, 3 x 3 m at 2.5 cm, with the robot-pose convolution),
//     beside the same query with each boundary filled by a per-cell point-in-polygon test over
//     its bounding box; the two maps are checked equal;
//   - merging two objects' maps (both arm assignments), beside a bare loop multiplying two
//     grids of the same size.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <random>
#include <stdexcept>
#include <vector>

#include "bench/cpu_time.hpp"
#include "learning/arplace.hpp"
#include "learning/pose_convolution.hpp"
#include "polygon_reference.hpp"
#include "synthetic_gsm.hpp"

using namespace arplan::learning;

namespace {

const char* verdict(bool met) { return met ? "met" : "NOT met"; }

using arplan::bench::cpu_per_call;
using arplan::bench::median;

struct Spread {
  double median, low, high;
};
Spread spread(const std::vector<double>& xs) {
  return {median(xs), *std::min_element(xs.begin(), xs.end()),
          *std::max_element(xs.begin(), xs.end())};
}

// The query with per-cell point-in-polygon filling: the same samples as compute_arplace (the
// same generator and factor), each polygon tested at every cell of its bounding box.
ProbabilityMap reference_arplace(const Gsm& gsm, const ArplaceRequest& r,
                                 const ProbabilityMap& shape) {
  ProbabilityMap sum(shape.origin(), shape.resolution(), shape.nx(), shape.ny());
  const TableEdgeFrame frame = nearest_edge_frame(r.table, r.object.mean);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(r.object.covariance);
  const Eigen::Matrix2d factor =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
  std::mt19937_64 rng(r.seed);
  std::normal_distribution<double> normal;
  const double res = sum.resolution();
  for (int s = 0; s < r.samples; ++s) {
    const Eigen::Vector2d z(normal(rng), normal(rng));
    std::vector<Eigen::Vector2d> polygon = gsm.boundary(frame.to_local(r.object.mean + factor * z));
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (Eigen::Vector2d& p : polygon) {
      p = frame.to_world(p);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const int x0 = std::max(0, static_cast<int>((lo.x() - sum.origin().x()) / res) - 1);
    const int x1 = std::min(sum.nx() - 1, static_cast<int>((hi.x() - sum.origin().x()) / res) + 1);
    const int y0 = std::max(0, static_cast<int>((lo.y() - sum.origin().y()) / res) - 1);
    const int y1 = std::min(sum.ny() - 1, static_cast<int>((hi.y() - sum.origin().y()) / res) + 1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix)
        if (testing::covers_centre(polygon, sum.centre(ix, iy))) sum.at(ix, iy) += 1;
  }
  for (float& c : sum.cells()) c = static_cast<float>(c * (1.0 / r.samples));
  return convolve_robot_pose(sum, r.robot);
}

void arplace_query(const char* robot_name, const RobotPoseDistribution& robot) {
  const Gsm gsm = testing::circle_gsm();
  ArplaceRequest r;
  r.table = testing::kitchen_table();
  r.object.mean = {0.2, 0.25};
  r.object.covariance << 0.0009, 0.0003, 0.0003, 0.0016;  // 3 cm x 4 cm, correlated
  r.robot = robot;
  r.samples = 100;
  const Arplace fast = compute_arplace(gsm, r);
  const ProbabilityMap slow = reference_arplace(gsm, r, fast.map);
  for (size_t i = 0; i < slow.cells().size(); ++i)
    if (std::abs(slow.cells()[i] - fast.map.cells()[i]) > 1e-6f)
      throw std::logic_error("the scanline and per-cell maps differ at cell " + std::to_string(i));

  const int rounds = 7, calls = 200;
  std::vector<double> fast_s, slow_s, ratio;
  for (int round = 0; round < rounds; ++round) {
    fast_s.push_back(cpu_per_call(calls, [&] { (void)compute_arplace(gsm, r); }));
    slow_s.push_back(cpu_per_call(calls / 10, [&] { (void)reference_arplace(gsm, r, fast.map); }));
    ratio.push_back(slow_s.back() / fast_s.back());
  }
  const Spread f = spread(fast_s), s = spread(slow_s), q = spread(ratio);
  std::printf(
      "ARPLACE query, robot pose %s (%d x %d cells, 100 samples; CPU time, median of %d "
      "rounds):\n",
      robot_name, fast.map.nx(), fast.map.ny(), rounds);
  std::printf("  scanline fill: %.3f ms (%.3f-%.3f)   target <= 0.5 ms  %s\n", f.median * 1e3,
              f.low * 1e3, f.high * 1e3, verdict(f.median <= 0.5e-3));
  std::printf("  peer, per-cell point-in-polygon over each bounding box: %.3f ms (%.3f-%.3f)\n",
              s.median * 1e3, s.low * 1e3, s.high * 1e3);
  std::printf("  the peer takes %.1fx the scanline query (rounds %.1f-%.1f)\n\n", q.median, q.low,
              q.high);
}

void merging() {
  const Gsm left = testing::circle_gsm(0.3, {0.15, -0.6}, Arm::Left);
  const Gsm right = testing::circle_gsm(0.3, {-0.15, -0.6}, Arm::Right);
  ArplaceRequest r;
  r.table = testing::kitchen_table();
  r.object.covariance = 0.0004 * Eigen::Matrix2d::Identity();
  r.object.mean = {0.1, 0.2};
  const Arplace l1 = compute_arplace(left, r), r1 = compute_arplace(right, r);
  r.object.mean = {0.35, 0.25};
  const Arplace l2 = compute_arplace(left, r), r2 = compute_arplace(right, r);
  const std::vector<std::vector<const ProbabilityMap*>> objects = {{&l1.map, &r1.map},
                                                                   {&l2.map, &r2.map}};
  std::vector<float> out(l1.map.cells().size());
  auto bare = [&] {
    const float* a = l1.map.cells().data();
    const float* b = r2.map.cells().data();
    for (size_t i = 0; i < out.size(); ++i) out[i] = a[i] * b[i];
    asm volatile("" : : "r"(out.data()) : "memory");
  };
  const int rounds = 7, calls = 2000;
  std::vector<double> merge_s, product_s, bare_s, ratio;
  for (int round = 0; round < rounds; ++round) {
    merge_s.push_back(cpu_per_call(calls, [&] { (void)merge_objects(objects); }));
    product_s.push_back(cpu_per_call(calls, [&] { (void)product({&l1.map, &r2.map}); }));
    bare_s.push_back(cpu_per_call(calls, bare));
    ratio.push_back(merge_s.back() / bare_s.back());
  }
  const Spread m = spread(merge_s), p = spread(product_s), b = spread(bare_s), q = spread(ratio);
  std::printf("merging two objects' maps (%d x %d cells; CPU time, median of %d rounds):\n",
              l1.map.nx(), l1.map.ny(), rounds);
  std::printf("  merge_objects (both assignments): %.4f ms (%.4f-%.4f)   target <= 0.1 ms  %s\n",
              m.median * 1e3, m.low * 1e3, m.high * 1e3, verdict(m.median <= 0.1e-3));
  std::printf("  product of two maps: %.4f ms (%.4f-%.4f)\n", p.median * 1e3, p.low * 1e3,
              p.high * 1e3);
  std::printf("  peer, a bare loop multiplying two grids: %.4f ms (%.4f-%.4f)\n", b.median * 1e3,
              b.low * 1e3, b.high * 1e3);
  std::printf("  merge_objects takes %.1fx the bare loop (rounds %.1f-%.1f)\n", q.median, q.low,
              q.high);
}

}  // namespace

int main() {
  Eigen::Matrix2d diagonal, correlated;
  diagonal << 0.0025, 0, 0, 0.0016;  // 5 cm x 4 cm, as AMCL reports when settled
  correlated << 0.0025, 0.0008, 0.0008, 0.0016;
  std::vector<RobotPoseDistribution::Particle> particles;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 0.05);
  for (int i = 0; i < 500; ++i) particles.push_back({{1 + n(rng), 2 + n(rng)}, 1.0 + (i % 3)});
  arplace_query("Gaussian, diagonal (separable)", RobotPoseDistribution::gaussian(diagonal));
  arplace_query("Gaussian, correlated (2-D kernel)", RobotPoseDistribution::gaussian(correlated));
  arplace_query("500 particles", RobotPoseDistribution::from_particles(particles));
  merging();
  return 0;
}
