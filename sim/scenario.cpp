// The scenario as a sequence of process-module calls on a reset world, so learning data comes
// from exactly the code that projection uses. Every episode from one start shares the
// navigation wave of the runner's grid, so only the descent from each goal is planned anew.
#include "sim/scenario.hpp"

#include <stdexcept>

#include "sim/manipulation.hpp"
#include "sim/navigation.hpp"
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

ScenarioRunner::ScenarioRunner(const WorldSpec& world, const std::string& cup,
                               const NavigationNoise& noise)
    : cup_(cup) {
  world_ = std::make_unique<SimWorld>(with_one_cup(world, cup_), 0, RobotSpec{}, TimeModel{},
                                      PerceptionModel{}, noise);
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
  if (in.start) {
    if (const Reason r = w.place_robot(*in.start); r != Reason::None) return fail(r);
  }
  Pose2 goal = in.goal;
  if (in.face_table) {
    if (const Table* t = nearest_table(w.spec(), {goal.x, goal.y})) {
      goal.theta = heading_facing_table(*t, {goal.x, goal.y});
    }
  }
  out.goal = goal;
  const NavigationResult nav = navigate(w, goal);
  out.reached = nav.reached;
  out.belief = nav.belief;
  if (!nav.ok()) {
    out.collided_with = nav.blocked_by;
    return fail(nav.reason);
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
