#include "learning/gsm_learning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "learning/fixed_offset.hpp"

namespace arplan::learning {

namespace {

std::string position_name(const PositionModel& m) {
  char text[96];
  std::snprintf(text, sizeof text, "position %d (cup at %.2f, %.2f in the edge frame)", m.position,
                m.cup.x(), m.cup.y());
  return text;
}

// The held-out indices of a seeded shuffle: the same on every standard library.
std::vector<bool> held_out(size_t n, double fraction, uint64_t seed) {
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  for (size_t i = n - 1; i > 0; --i) std::swap(order[i], order[rng() % (i + 1)]);
  std::vector<bool> test(n, false);
  const size_t tests = static_cast<size_t>(std::lround(fraction * n));
  for (size_t i = 0; i < tests; ++i) test[order[i]] = true;
  return test;
}

bool both_classes(const std::vector<bool>& labels) {
  const auto s = std::count(labels.begin(), labels.end(), true);
  return s > 0 && s < static_cast<long>(labels.size());
}

void classify(PositionModel& m, const GsmLearningOptions& o, std::vector<std::string>& notes) {
  if (m.robots.size() < 6) {
    throw LearnError(position_name(m) + ": " + std::to_string(m.robots.size()) +
                     " episodes are too few to learn from (at least 6)");
  }
  if (!both_classes(m.success)) {
    throw LearnError(position_name(m) + ": every episode " +
                     (m.success.front() ? "succeeded" : "failed") +
                     ", so there is no boundary to learn; widen the goal region or add episodes");
  }
  const std::vector<bool> test =
      held_out(m.robots.size(), o.test_fraction, o.split_seed * 1000003 + m.position);
  std::vector<Eigen::Vector2d> train_x, test_x;
  std::vector<bool> train_y, test_y;
  for (size_t i = 0; i < m.robots.size(); ++i) {
    (test[i] ? test_x : train_x).push_back(m.robots[i]);
    (test[i] ? test_y : train_y).push_back(m.success[i]);
  }
  if (both_classes(train_y)) {
    m.test_error = SvmClassifier(train_x, train_y, o.svm).error(test_x, test_y);
  } else {
    // A training split of one class predicts that class everywhere.
    const bool only = train_y.front();
    m.test_error = static_cast<double>(std::count(test_y.begin(), test_y.end(), !only)) /
                   std::max<size_t>(1, test_y.size());
    notes.push_back(position_name(m) + ": the 66 % split held one class only");
  }

  const SvmClassifier svm(m.robots, m.success, o.svm);
  m.training_error = svm.error(m.robots, m.success);
  m.support_vectors = svm.support_vectors();

  Eigen::Vector2d lo = m.robots.front(), hi = m.robots.front();
  for (const Eigen::Vector2d& p : m.robots) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.array() -= o.grid_margin;
  hi.array() += o.grid_margin;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / o.grid_cell)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / o.grid_cell)) + 1;
  if (static_cast<long>(nx) * ny > 4'000'000) {
    throw LearnError(position_name(m) + ": the episodes spread over too large a region for a " +
                     std::to_string(o.grid_cell) + " m grid");
  }
  const ScalarGrid grid = ScalarGrid::sample(
      [&](const Eigen::Vector2d& p) { return svm.decision(p); }, lo, o.grid_cell, nx, ny);
  std::vector<Contour> regions;
  for (Contour& c : zero_contours(grid)) {
    if (c.signed_area() > 0 && c.points.size() >= 3) regions.push_back(std::move(c));
  }
  m.contours = static_cast<int>(regions.size());
  if (regions.empty()) {
    throw LearnError(position_name(m) + ": the SVM predicts no success region");
  }
  auto enclosed = [&](const Contour& c) {
    int n = 0;
    for (size_t i = 0; i < m.robots.size(); ++i) n += m.success[i] && c.contains(m.robots[i]);
    return n;
  };
  size_t best = 0;
  int best_count = enclosed(regions[0]);
  for (size_t i = 1; i < regions.size(); ++i) {
    const int count = enclosed(regions[i]);
    if (count > best_count ||
        (count == best_count && regions[i].signed_area() > regions[best].signed_area())) {
      best = i;
      best_count = count;
    }
  }
  if (regions.size() > 1) {
    const int successes = static_cast<int>(std::count(m.success.begin(), m.success.end(), true));
    notes.push_back(position_name(m) + ": the success region has " +
                    std::to_string(regions.size()) + " contours; kept the one enclosing " +
                    std::to_string(best_count) + " of " + std::to_string(successes) + " successes");
  }
  m.boundary = std::move(regions[best]);
  m.points = resample_closed(m.boundary.points, kBoundaryPoints);
}

double mean_of(const std::vector<PositionModel>& ms, double PositionModel::*field) {
  double sum = 0;
  for (const PositionModel& m : ms) sum += m.*field;
  return sum / static_cast<double>(ms.size());
}

}  // namespace

GsmLearning learn_gsm(const ExperienceSet& experience, const GsmLearningOptions& o) {
  const int count = experience.positions();
  if (count < 3) {
    throw LearnError("the experience set holds " + std::to_string(count) +
                     " cup positions; the task mapping needs at least 3");
  }
  GsmLearning out;
  LearningStats& stats = out.gsm.stats;
  out.positions.resize(count);
  for (int i = 0; i < count; ++i) out.positions[i].position = i;
  std::vector<bool> cup_seen(count, false);
  for (const Episode& e : experience.episodes) {
    PositionModel& m = out.positions[e.position];
    if (cup_seen[e.position] && (m.cup - e.cup_edge).norm() > 1e-6) {
      throw LearnError("position " + std::to_string(e.position) +
                       " has episodes with different cup positions");
    }
    m.cup = e.cup_edge;
    cup_seen[e.position] = true;
    m.robots.push_back(e.robot_edge);
    m.success.push_back(e.success);
  }
  for (PositionModel& m : out.positions) {
    if (m.robots.empty())
      throw LearnError("position " + std::to_string(m.position) + " has no episodes");
    classify(m, o, stats.notes);
  }

  // Correspondence against the first boundary, then once more against the mean of them all.
  std::vector<Eigen::Vector2d> reference = out.positions.front().points;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector2d> mean(kBoundaryPoints, Eigen::Vector2d::Zero());
    for (PositionModel& m : out.positions) {
      m.aligned = apply_alignment(m.points, best_alignment(reference, m.points));
      for (int k = 0; k < kBoundaryPoints; ++k) mean[k] += m.aligned[k] / count;
    }
    reference = mean;
  }
  Eigen::MatrixXd h(count, 2 * kBoundaryPoints), t(count, 2);
  for (int i = 0; i < count; ++i) {
    h.row(i) = shape_vector(out.positions[i].aligned).transpose();
    t.row(i) = out.positions[i].cup.transpose();
  }
  out.pdm = fit_pdm(h, o.energy, o.min_modes);
  if (const PointDistributionModel by_energy = fit_pdm(h, o.energy);
      by_energy.modes.cols() < out.pdm.modes.cols()) {
    char note[200];
    std::snprintf(note, sizeof note,
                  "%d mode(s) hold %.1f %% of the energy, above the %.0f %% rule; %d kept, one per "
                  "task parameter, holding %.1f %%",
                  static_cast<int>(by_energy.modes.cols()), 100 * by_energy.energy_kept,
                  100 * o.energy, static_cast<int>(out.pdm.modes.cols()),
                  100 * out.pdm.energy_kept);
    stats.notes.push_back(note);
  }

  Gsm& g = out.gsm;
  g.robot = o.robot;
  g.arm = experience.arm;
  g.table_height = o.table.height;
  g.training_table = o.table;
  g.mean = out.pdm.mean;
  g.modes = out.pdm.modes;
  g.weights = fit_task_mapping(t, out.pdm.weights);
  std::vector<OffsetSample> offsets;
  for (const Episode& e : experience.episodes) {
    offsets.push_back({e.robot_edge - e.cup_edge, e.success});
  }
  const FixedOffset fixed = best_fixed_offset(offsets);
  g.has_fixed_offset = true;
  g.fixed_offset = fixed.offset;
  g.fixed_offset_success_rate = fixed.success_rate;
  g.t_min = t.colwise().minCoeff().transpose();
  g.t_max = t.colwise().maxCoeff().transpose();

  stats.world = o.world.empty() ? experience.world : o.world;
  stats.position_set = o.position_set;
  stats.positions = count;
  stats.episodes_per_position = static_cast<int>(experience.episodes.size()) / count;
  stats.seed = experience.seed;
  stats.svm_test_error = mean_of(out.positions, &PositionModel::test_error);
  stats.svm_training_error = mean_of(out.positions, &PositionModel::training_error);
  stats.energy_kept = out.pdm.energy_kept;
  stats.eigenvalues.assign(out.pdm.eigenvalues.data(),
                           out.pdm.eigenvalues.data() + out.pdm.eigenvalues.size());
  stats.mode_correlation = multiple_correlation(t, out.pdm.weights);
  return out;
}

}  // namespace arplan::learning
