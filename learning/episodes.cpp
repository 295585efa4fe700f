// The episodes run on all cores (sim/parallel_episodes.hpp); each writes only its own row.
#include "learning/episodes.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "learning/sim_geometry.hpp"
#include "sim/parallel_episodes.hpp"
#include "sim/scenario.hpp"
#include "sim/sweep.hpp"

namespace arplan::learning {

namespace {

bool same_frame(const TableEdgeFrame& a, const TableEdgeFrame& b) {
  return (a.origin - b.origin).norm() < 1e-9 && (a.along - b.along).norm() < 1e-9;
}

// A double in [0, 1) from 53 random bits: the same on every standard library.
double unit(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

TrainingSetup training_setup(const sim::WorldSpec& world, const std::string& name) {
  if (world.cup_position_sets.empty()) {
    throw LearnError("world '" + world.name + "' has no cup-positions set to learn from");
  }
  const sim::CupPositionSet* set = &world.cup_position_sets.front();
  if (!name.empty()) {
    const auto it = std::find_if(world.cup_position_sets.begin(), world.cup_position_sets.end(),
                                 [&](const sim::CupPositionSet& s) { return s.name == name; });
    if (it == world.cup_position_sets.end()) {
      throw LearnError("world '" + world.name + "' has no cup-positions set named '" + name + "'");
    }
    set = &*it;
  }
  const sim::Table* table = world.find_table(set->on);
  if (!table) {
    throw LearnError("cup-positions " + set->name + " stands on '" + set->on +
                     "', which is not a table");
  }
  if (set->positions.size() < 3) {
    throw LearnError("cup-positions " + set->name + " needs at least 3 positions to learn from");
  }
  if (world.cups.empty()) throw LearnError("world '" + world.name + "' has no cup to grasp");
  TrainingSetup s;
  s.world = world.name;
  s.position_set = set->name;
  s.table = table_geometry(*table);
  for (const sim::Vec2& p : set->positions) s.cups.emplace_back(p.x, p.y);
  s.frame = nearest_edge_frame(s.table, s.cups.front());
  for (size_t i = 1; i < s.cups.size(); ++i) {
    if (!same_frame(s.frame, nearest_edge_frame(s.table, s.cups[i]))) {
      throw LearnError("cup-positions " + set->name + ": position " + std::to_string(i) +
                       " lies nearest to another edge of " + table->name +
                       " than position 0; one GSM is learned for one edge");
    }
  }
  return s;
}

ExperienceSet collect_experience(const sim::WorldSpec& world, const TrainingSetup& setup,
                                 const EpisodeRequest& rq, const EpisodeProgress& progress) {
  if (rq.episodes_per_position < 2 || rq.episodes_per_position > 1'000'000) {
    throw LearnError("episodes per position must be from 2 to 1000000");
  }
  const GoalRegion& g = rq.region;
  if (!(g.half_width > 0) || !(g.near >= 0) || !(g.far > g.near)) {
    throw LearnError("the goal region needs a positive width and far > near >= 0");
  }
  const int per = rq.episodes_per_position;
  const int total = per * static_cast<int>(setup.cups.size());
  ExperienceSet set;
  set.world = setup.world;
  set.arm = rq.arm;
  set.seed = rq.seed;
  set.episodes.resize(total);

  const int threads = sim::episode_threads(rq.threads, total);
  std::vector<std::unique_ptr<sim::ScenarioRunner>> runners;
  try {
    for (int t = 0; t < threads; ++t)
      runners.push_back(std::make_unique<sim::ScenarioRunner>(world));
  } catch (const std::invalid_argument& e) {
    throw LearnError("world '" + world.name + "': " + e.what());
  }
  const sim::Arm arm = rq.arm == Arm::Left ? sim::Arm::Left : sim::Arm::Right;
  const double heading = setup.frame.facing_heading();
  auto episode = [&](sim::ScenarioRunner& runner, int i) {
    Episode& e = set.episodes[i];
    e.position = i / per;
    e.cup_world = setup.cups[e.position];
    e.cup_edge = setup.frame.to_local(e.cup_world);
    // Two streams per episode: one draws the goal, the other is the scenario's own noise.
    const uint64_t draw = sim::cell_seed(rq.seed ^ 0xA5A5'5A5A'C3C3'3C3Cull, i);
    e.robot_edge = {e.cup_edge.x() + g.half_width * (2 * unit(draw) - 1),
                    -g.far + (g.far - g.near) * unit(sim::cell_seed(draw, 1))};
    e.robot_world = setup.frame.to_world(e.robot_edge);
    sim::ScenarioInput in;
    in.goal = {e.robot_world.x(), e.robot_world.y(), heading};
    in.cup_true = {e.cup_world.x(), e.cup_world.y()};
    in.cup_estimate = in.cup_true;
    in.arm = arm;
    in.seed = sim::cell_seed(rq.seed, i);
    e.success = runner.run(in).success;
  };
  sim::run_episodes(runners, total, episode, progress);
  return set;
}

}  // namespace arplan::learning
