// The scenario as a sequence of process-module calls on a reset world, so learning data comes
// from exactly the code that projection uses.
#include "sim/scenario.hpp"

#include <stdexcept>

#include "sim/manipulation.hpp"
#include "sim/sim_world.hpp"

namespace arplan::sim {

namespace {

WorldSpec with_one_cup(WorldSpec w, std::string& cup) {
  if (cup.empty()) {
    if (w.cups.empty()) throw std::invalid_argument("the world has no cup to grasp");
    cup = w.cups.front().name;
  }
  std::erase_if(w.cups, [&](const Cup& c) { return c.name != cup; });
  if (w.cups.empty()) throw std::invalid_argument("the world has no cup named '" + cup + "'");
  return w;
}

}  // namespace

ScenarioRunner::ScenarioRunner(const WorldSpec& world, const std::string& cup) : cup_(cup) {
  world_ = std::make_unique<SimWorld>(with_one_cup(world, cup_), 0);
}

ScenarioRunner::~ScenarioRunner() = default;

ScenarioOutcome ScenarioRunner::run(const ScenarioInput& in) {
  SimWorld& w = *world_;
  w.reset(in.seed);
  ScenarioOutcome out;
  auto fail = [&](Reason r) {
    out.reason = r;
    out.duration = w.now();
    return out;
  };
  if (!finite(in.goal) || !std::isfinite(in.cup_true.x) || !std::isfinite(in.cup_true.y) ||
      !std::isfinite(in.cup_estimate.x) || !std::isfinite(in.cup_estimate.y)) {
    return fail(Reason::InvalidInput);
  }
  if (const Reason r = w.place_cup(cup_, in.cup_true); r != Reason::None) return fail(r);
  Pose2 pose = in.goal;
  if (in.face_table) {
    if (const Table* t = nearest_table(w.spec(), {pose.x, pose.y})) {
      pose.theta = heading_facing_table(*t, {pose.x, pose.y});
    }
  }
  out.robot = pose;
  if (const Reason r = w.place_robot(pose); r != Reason::None) {
    if (r == Reason::Blocked) out.collided_with = w.scene().name(*w.base_collision(pose));
    return fail(r);
  }
  const CupState& cup = *w.cup(cup_);
  const Vec3 estimate{in.cup_estimate.x, in.cup_estimate.y, cup.position.z};
  const ManipulationResult g = reach_and_grasp(w, in.arm, cup_, estimate);
  if (!g.ok()) {
    out.collided_with = g.collided_with;
    return fail(g.reason);
  }
  const ManipulationResult l = lift(w, in.arm);
  if (!l.ok()) {
    out.collided_with = l.collided_with;
    return fail(l.reason);
  }
  out.success = true;
  out.duration = w.now();
  return out;
}

ScenarioOutcome execute_scenario(const WorldSpec& world, const ScenarioInput& in,
                                 const std::string& cup) {
  ScenarioRunner runner(world, cup);
  return runner.run(in);
}

}  // namespace arplan::sim
