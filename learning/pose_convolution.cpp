// Kernels for the robot's pose error and their application to a map. Only the bounding box of
// the map's non-zero cells, widened by the kernel, is visited: an ARPLACE is mostly zeros.
#include "learning/pose_convolution.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace arplan::learning {

namespace {

constexpr double kKernelSigmas = 3.5;  // the kernel is cut where the Gaussian is below 0.2 %

struct Box {
  int x0, y0, x1, y1;  // inclusive; empty when x0 > x1
  bool empty() const { return x0 > x1 || y0 > y1; }
};

Box nonzero_box(const ProbabilityMap& m) {
  Box b{m.nx(), m.ny(), -1, -1};
  for (int iy = 0; iy < m.ny(); ++iy) {
    const float* row = &m.cells()[static_cast<size_t>(iy) * m.nx()];
    int first = -1, last = -1;
    for (int ix = 0; ix < m.nx(); ++ix)
      if (row[ix] != 0) {
        if (first < 0) first = ix;
        last = ix;
      }
    if (first < 0) continue;
    b.x0 = std::min(b.x0, first);
    b.x1 = std::max(b.x1, last);
    b.y0 = std::min(b.y0, iy);
    b.y1 = std::max(b.y1, iy);
  }
  return b;
}

std::vector<double> gaussian_1d(double sigma, double resolution) {
  const int r = static_cast<int>(std::ceil(kKernelSigmas * sigma / resolution));
  std::vector<double> w(2 * r + 1);
  double sum = 0;
  for (int k = -r; k <= r; ++k) {
    const double x = k * resolution / sigma;
    sum += w[k + r] = std::exp(-0.5 * x * x);
  }
  for (double& v : w) v /= sum;
  return w;
}

std::vector<KernelTap> normalised(const std::map<std::pair<int, int>, double>& weights) {
  double sum = 0;
  for (const auto& [offset, w] : weights) sum += w;
  std::vector<KernelTap> taps;
  for (const auto& [offset, w] : weights)
    if (w > 0) taps.push_back({offset.first, offset.second, static_cast<float>(w / sum)});
  return taps;
}

void splat(std::map<std::pair<int, int>, double>& weights, Eigen::Vector2d cells, double w) {
  const double fx = std::floor(cells.x()), fy = std::floor(cells.y());
  const double ax = cells.x() - fx, ay = cells.y() - fy;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  weights[{ix, iy}] += w * (1 - ax) * (1 - ay);
  weights[{ix + 1, iy}] += w * ax * (1 - ay);
  weights[{ix, iy + 1}] += w * (1 - ax) * ay;
  weights[{ix + 1, iy + 1}] += w * ax * ay;
}

}  // namespace

void check_covariance(const Eigen::Matrix2d& c, const std::string& what) {
  if (!c.allFinite()) throw ArplaceError(what + ": the covariance has a non-finite entry");
  const double scale = std::max({std::abs(c(0, 0)), std::abs(c(1, 1)), std::abs(c(0, 1)), 1e-300});
  if (std::abs(c(0, 1) - c(1, 0)) > 1e-9 * scale)
    throw ArplaceError(what + ": the covariance is not symmetric (xy " + std::to_string(c(0, 1)) +
                       " vs yx " + std::to_string(c(1, 0)) + ")");
  const Eigen::Vector2d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(c).eigenvalues();
  if (eig.minCoeff() < -1e-9 * scale)
    throw ArplaceError(what + ": the covariance is not positive semi-definite (eigenvalues " +
                       std::to_string(eig[0]) + ", " + std::to_string(eig[1]) + ")");
}

ProbabilityMap correlate(const ProbabilityMap& map, const std::vector<KernelTap>& taps) {
  ProbabilityMap out(map.origin(), map.resolution(), map.nx(), map.ny());
  out.heading = map.heading;
  const Box in = nonzero_box(map);
  if (in.empty()) return out;
  const int nx = map.nx(), ny = map.ny();
  const float* src = map.cells().data();
  float* dst = out.cells().data();
  for (const KernelTap& t : taps) {
    // Output cells c with c + offset inside the non-zero box and c on the grid.
    const int x0 = std::max(0, in.x0 - t.dx), x1 = std::min(nx - 1, in.x1 - t.dx);
    const int y0 = std::max(0, in.y0 - t.dy), y1 = std::min(ny - 1, in.y1 - t.dy);
    if (x0 > x1 || y0 > y1) continue;
    const float w = t.weight;
    for (int iy = y0; iy <= y1; ++iy) {
      const float* s = src + static_cast<size_t>(iy + t.dy) * nx + t.dx;
      float* d = dst + static_cast<size_t>(iy) * nx;
      for (int ix = x0; ix <= x1; ++ix) d[ix] += w * s[ix];
    }
  }
  return out;
}

std::vector<KernelTap> gaussian_kernel(const Eigen::Matrix2d& c, double resolution) {
  check_covariance(c, "robot pose");
  std::map<std::pair<int, int>, double> weights;
  const double xx = c(0, 0), yy = c(1, 1), xy = c(0, 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c);
  const double floor = 1e-4 * resolution * resolution;  // (1 % of a cell)^2: no spread
  if (eig.eigenvalues()[1] <= floor) return {{0, 0, 1.0f}};
  if (eig.eigenvalues()[0] <= floor) {
    // Degenerate: all the spread lies along one axis, so the kernel is a line, sampled at half
    // cells and splatted.
    const double sigma = std::sqrt(eig.eigenvalues()[1]);
    const Eigen::Vector2d axis = eig.eigenvectors().col(1);
    const std::vector<double> line = gaussian_1d(sigma, resolution / 2);
    const int r = static_cast<int>(line.size() / 2);
    for (int k = -r; k <= r; ++k) splat(weights, axis * (k * 0.5), line[k + r]);
    return normalised(weights);
  }
  if (xy == 0) {
    // Separable on the grid's axes: the outer product of two 1-D kernels.
    const std::vector<double> gx = gaussian_1d(std::sqrt(xx), resolution);
    const std::vector<double> gy = gaussian_1d(std::sqrt(yy), resolution);
    const int rx = static_cast<int>(gx.size() / 2), ry = static_cast<int>(gy.size() / 2);
    for (int dy = -ry; dy <= ry; ++dy)
      for (int dx = -rx; dx <= rx; ++dx) weights[{dx, dy}] = gx[dx + rx] * gy[dy + ry];
    return normalised(weights);
  }
  const Eigen::Matrix2d inv = c.inverse();
  const int rx = static_cast<int>(std::ceil(kKernelSigmas * std::sqrt(xx) / resolution));
  const int ry = static_cast<int>(std::ceil(kKernelSigmas * std::sqrt(yy) / resolution));
  for (int dy = -ry; dy <= ry; ++dy)
    for (int dx = -rx; dx <= rx; ++dx) {
      const Eigen::Vector2d d(dx * resolution, dy * resolution);
      const double q = d.dot(inv * d);
      if (q <= kKernelSigmas * kKernelSigmas) weights[{dx, dy}] = std::exp(-0.5 * q);
    }
  return normalised(weights);
}

std::vector<KernelTap> particle_kernel(
    const std::vector<RobotPoseDistribution::Particle>& particles, double resolution) {
  if (particles.empty()) throw ArplaceError("robot pose: the particle set is empty");
  double total = 0;
  Eigen::Vector2d mean(0, 0);
  for (size_t i = 0; i < particles.size(); ++i) {
    const auto& p = particles[i];
    if (!p.position.allFinite() || !std::isfinite(p.weight) || p.weight < 0)
      throw ArplaceError("robot pose: particle " + std::to_string(i) +
                         " has a non-finite position or a negative or non-finite weight");
    total += p.weight;
    mean += p.weight * p.position;
  }
  if (!(total > 0)) throw ArplaceError("robot pose: the particles' weights sum to zero");
  mean /= total;
  std::map<std::pair<int, int>, double> weights;
  for (const auto& p : particles)
    if (p.weight > 0) splat(weights, (p.position - mean) / resolution, p.weight / total);
  return normalised(weights);
}

ProbabilityMap convolve_robot_pose(const ProbabilityMap& map, const RobotPoseDistribution& robot) {
  using Kind = RobotPoseDistribution::Kind;
  switch (robot.kind) {
    case Kind::Exact:
      return map;
    case Kind::Gaussian: {
      const Eigen::Matrix2d& c = robot.covariance;
      check_covariance(c, "robot pose");
      if (c(0, 1) == 0 && c(0, 0) > 0 && c(1, 1) > 0) {
        // Two 1-D passes: (2r + 1) * 2 taps per cell instead of (2r + 1)^2.
        auto pass = [&](double variance, bool along_x) {
          std::vector<KernelTap> taps;
          const std::vector<double> g = gaussian_1d(std::sqrt(variance), map.resolution());
          const int r = static_cast<int>(g.size() / 2);
          for (int k = -r; k <= r; ++k)
            taps.push_back({along_x ? k : 0, along_x ? 0 : k, static_cast<float>(g[k + r])});
          return taps;
        };
        return correlate(correlate(map, pass(c(0, 0), true)), pass(c(1, 1), false));
      }
      return correlate(map, gaussian_kernel(c, map.resolution()));
    }
    case Kind::Particles:
      return correlate(map, particle_kernel(robot.particles, map.resolution()));
  }
  return map;
}

}  // namespace arplan::learning
