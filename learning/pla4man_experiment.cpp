// Episodes are handed out through an atomic counter to workers that each own a ScenarioRunner,
// and every episode's noise comes from its own seed, so the table is the same for any number
// of threads.
#include "learning/pla4man_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <thread>

#include "learning/sim_geometry.hpp"
#include "learning/statistics.hpp"
#include "sim/scenario.hpp"
#include "sim/sweep.hpp"

namespace arplan::learning {

namespace {

struct EpisodeResult {
  bool pla4man = false, fixed = false;
};

// The cup as the closer look from `goal` sees it: the perception model's noise, tangential and
// (larger) radial, at the range from the base to the cup.
Eigen::Vector2d closer_look(const sim::PerceptionModel& m, const Eigen::Vector2d& goal,
                            const Eigen::Vector2d& truth, std::mt19937_64& rng) {
  const Eigen::Vector2d ray = truth - goal;
  const double range = ray.norm();
  const Eigen::Vector2d radial =
      range > 1e-9 ? Eigen::Vector2d(ray / range) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d tangential(-radial.y(), radial.x());
  const double sigma = m.sigma_at_zero + m.sigma_per_metre * range;
  std::normal_distribution<double> normal;
  return truth + sigma * normal(rng) * tangential + m.radial_factor * sigma * normal(rng) * radial;
}

sim::ScenarioInput scenario_input(const Eigen::Vector2d& goal, double heading,
                                  const Eigen::Vector2d& truth, const Eigen::Vector2d& estimate,
                                  Arm arm, uint64_t seed) {
  sim::ScenarioInput in;
  in.goal = {goal.x(), goal.y(), heading};
  in.face_table = false;
  in.cup_true = {truth.x(), truth.y()};
  in.cup_estimate = {estimate.x(), estimate.y()};
  in.arm = arm == Arm::Left ? sim::Arm::Left : sim::Arm::Right;
  in.seed = seed;
  return in;
}

}  // namespace

std::vector<Pla4manLevel> pla4man_vs_fixed(const sim::WorldSpec& world, const Gsm& gsm,
                                           const Pla4manRequest& rq,
                                           const Pla4manProgress& progress) {
  if (rq.cups.empty())
    throw std::invalid_argument("the experiment needs at least one cup position");
  if (rq.sigmas.empty())
    throw std::invalid_argument("the experiment needs at least one uncertainty level");
  if (rq.episodes <= 0)
    throw std::invalid_argument("the experiment needs at least one episode per level");
  for (double s : rq.sigmas) {
    if (!(s >= 0) || !std::isfinite(s)) {
      throw std::invalid_argument("a cup-pose standard deviation must be finite and not negative");
    }
  }
  const std::vector<TableGeometry> tables = table_geometries(world);
  std::vector<TableGeometry> table_of_cup;
  for (const Eigen::Vector2d& c : rq.cups) {
    auto t = supporting_table(tables, c);
    if (!t) {
      throw std::invalid_argument("the cup position (" + std::to_string(c.x()) + ", " +
                                  std::to_string(c.y()) + ") is on no table of the world");
    }
    table_of_cup.push_back(*t);
  }

  const int levels = static_cast<int>(rq.sigmas.size());
  const int total = levels * rq.episodes;
  std::vector<EpisodeResult> results(total);
  int threads = rq.threads > 0 ? rq.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, 256);
  std::vector<std::unique_ptr<sim::ScenarioRunner>> runners;
  for (int t = 0; t < threads; ++t) runners.push_back(std::make_unique<sim::ScenarioRunner>(world));

  std::atomic<int> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  auto work = [&](sim::ScenarioRunner& runner) {
    try {
      for (int i = next.fetch_add(1); i < total && !failed; i = next.fetch_add(1)) {
        const int level = i / rq.episodes, k = i % rq.episodes;
        const double sigma = rq.sigmas[level];
        const uint64_t seed = sim::cell_seed(rq.seed, static_cast<uint64_t>(i));
        const size_t c = static_cast<size_t>(k) % rq.cups.size();
        const Eigen::Vector2d truth = rq.cups[c];
        std::mt19937_64 rng(seed);
        std::normal_distribution<double> normal;
        const Eigen::Vector2d observed = truth + sigma * Eigen::Vector2d(normal(rng), normal(rng));
        const TableGeometry& table = table_of_cup[c];

        ArplaceRequest a;
        a.object.mean = observed;
        a.object.covariance = Eigen::Matrix2d::Identity() * sigma * sigma;
        a.table = table;
        a.robot = rq.robot;
        a.samples = rq.samples;
        a.seed = seed;
        a.allow_extrapolation = true;  // a noisy observation may fall just outside the range
        const Arplace place = compute_arplace(gsm, a);
        const MapCell best = place.map.argmax();

        const TableEdgeFrame edge = nearest_edge_frame(table, observed);
        const Eigen::Vector2d fixed_goal = edge.to_world(edge.to_local(observed) + rq.fixed_offset);

        // Each method's closer look comes from a stream of its own, seeded alike.
        std::mt19937_64 look_pla4man(seed ^ 0x5eed), look_fixed(seed ^ 0x5eed);
        const Eigen::Vector2d seen_pla4man =
            closer_look(rq.perception, best.position, truth, look_pla4man);
        const Eigen::Vector2d seen_fixed =
            closer_look(rq.perception, fixed_goal, truth, look_fixed);
        EpisodeResult& r = results[i];
        r.pla4man = runner
                        .run(scenario_input(best.position, place.map.heading, truth, seen_pla4man,
                                            rq.arm, seed))
                        .success;
        r.fixed = runner
                      .run(scenario_input(fixed_goal, edge.facing_heading(), truth, seen_fixed,
                                          rq.arm, seed))
                      .success;
        done.fetch_add(1);
      }
    } catch (...) {
      if (!failed.exchange(true)) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work, std::ref(*runners[t]));
  if (progress) {
    while (done.load() < total && !failed) {
      progress(done.load(), total);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(total, total);

  std::vector<Pla4manLevel> table(levels);
  for (int level = 0; level < levels; ++level) {
    Pla4manLevel& l = table[level];
    l.sigma = rq.sigmas[level];
    l.episodes = rq.episodes;
    for (int k = 0; k < rq.episodes; ++k) {
      const EpisodeResult& r = results[level * rq.episodes + k];
      l.pla4man_successes += r.pla4man;
      l.fixed_successes += r.fixed;
    }
    const ChiSquare x =
        chi_square_2x2(l.pla4man_successes, l.episodes, l.fixed_successes, l.episodes);
    l.chi_square = x.statistic;
    l.p_value = x.p_value;
  }
  return table;
}

}  // namespace arplan::learning
