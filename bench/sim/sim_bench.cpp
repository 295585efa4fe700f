// Times the figures issue 4 sets targets for: scenario episodes per second per core, planning a
// 10 x 10 m map at 5 cm, and a full 2.5 cm sweep on every core. Each figure is printed with the
// core count and beside a peer measured in the same run, since absolute times drift.
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <thread>

#include "sim/nav_grid.hpp"
#include "sim/navigation.hpp"
#include "sim/robot_kinematics.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_world.hpp"
#include "sim/sweep.hpp"
#include "sim/world_file.hpp"

using namespace arplan::sim;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Episodes from random base goals in front of the table, as the learning layer samples them: each
// navigates from the kitchen's start in its south-west corner, then reaches and grasps.
double episodes_per_second(const WorldSpec& world, int n, bool reachable_only, int* successes) {
  ScenarioRunner runner(world);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(reachable_only ? -0.25 : -1.0,
                                           reachable_only ? 0.0 : 0.6);
  std::uniform_real_distribution<double> y(reachable_only ? -0.6 : -1.0,
                                           reachable_only ? -0.35 : -0.27);
  *successes = 0;
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    ScenarioInput in;
    in.goal = {x(rng), y(rng), 0};
    in.cup_true = {-0.2, 0.1};
    in.cup_estimate = {-0.2 + 0.01 * (i % 3 - 1), 0.1};
    in.arm = i % 2 ? Arm::Left : Arm::Right;
    in.seed = static_cast<uint64_t>(i);
    *successes += runner.run(in).success;
  }
  return n / seconds_since(t0);
}

WorldSpec ten_metre_room() {
  WorldSpec w;
  w.name = "ten-metres";
  w.room.min = {-5, -5};
  w.room.max = {5, 5};
  w.tables.push_back({"table-1", {0, 0, 0.3}, 1.6, 0.8, 0.75});
  w.tables.push_back({"table-2", {2.5, 2.5, 0}, 1.2, 0.8, 0.75});
  for (int i = 0; i < 8; ++i) {
    w.obstacles.push_back({"box-" + std::to_string(i),
                           ObstacleKind::Box,
                           {-4.0 + i, (i % 2 ? 1.5 : -1.5), 0.2 * i},
                           {0.5, 0.5, 0.5}});
  }
  w.obstacles.push_back({"wall-piece", ObstacleKind::Box, {-2, 3, 0}, {0.2, 3.5, 1.0}});
  w.robot_start = {-4.4, -4.4, 0};
  return w;
}

}  // namespace

int main() {
  const unsigned cores = std::thread::hardware_concurrency();
  std::printf("sim benchmark on %u cores\n\n", cores);
  const WorldSpec kitchen =
      load_world_file(std::string(ARPLAN_SOURCE_DIR) + "/examples/worlds/kitchen.rpl");

  // Peer for the kinematics: forward kinematics through Simbody's realize against the chain.
  {
    RobotKinematics k;
    JointVector q{0.1, -0.5, 1.2, 0.1, 0.3, 0.0};
    const int n = 20000;
    auto t0 = Clock::now();
    double sink = 0;
    for (int i = 0; i < n; ++i) {
      q[0] = 0.0001 * i;
      sink += k.arm_frames({0, 0, 0}, Arm::Left, q)[kArmJoints].p.x();
    }
    const double simbody = seconds_since(t0) / n;
    t0 = Clock::now();
    for (int i = 0; i < n; ++i) {
      q[0] = 0.0001 * i;
      sink += k.chain(Arm::Left).tool(q).p.x();
    }
    const double chain = seconds_since(t0) / n;
    // Targets the arm can reach inside its limits: the tool poses of a posture within them.
    Frame3 target = k.chain(Arm::Left).tool({-0.2, -0.5, 1.2, 0.1, 0.3, 0.0});
    t0 = Clock::now();
    int solved = 0;
    for (int i = 0; i < 2000; ++i) {
      target.p.z() = 0.80 + 0.0002 * (i % 100);
      solved += k.chain(Arm::Left).solve(target, home_posture(k.spec(), Arm::Left)).ok;
    }
    const double ik = seconds_since(t0) / 2000;
    std::printf("forward kinematics: Simbody realize %.2f us, fast chain %.3f us (%.0fx faster)\n",
                simbody * 1e6, chain * 1e6, simbody / chain);
    std::printf(
        "damped-least-squares IK: %.1f us per solve (%d/2000 solved) = %.1f Simbody FK calls\n\n",
        ik * 1e6, solved, ik / simbody);
    if (sink == 42) std::printf(" ");
  }

  {
    int ok_all = 0, ok_reach = 0;
    const double all = episodes_per_second(kitchen, 20000, false, &ok_all);
    const double reach = episodes_per_second(kitchen, 5000, true, &ok_reach);
    std::printf("executescenario, 1 thread of %u cores:\n", cores);
    std::printf(
        "  mixed base positions:     %8.0f episodes/s (%d%% succeed)   target >= 1000  %s\n", all,
        ok_all * 100 / 20000, all >= 1000 ? "met" : "MISSED");
    std::printf(
        "  positions within reach:   %8.0f episodes/s (%d%% succeed)   target >= 1000  %s\n\n",
        reach, ok_reach * 100 / 5000, reach >= 1000 ? "met" : "MISSED");
  }

  {
    SimWorld w(ten_metre_room(), 1);
    auto t0 = Clock::now();
    const NavGrid grid = NavGrid::build(w);
    const double build = seconds_since(t0);
    const int runs = 20;
    NavPlan plan;
    // Two starts a cell apart in turn, so every plan computes its wave afresh.
    t0 = Clock::now();
    for (int i = 0; i < runs; ++i)
      plan = grid.plan({-4.4 + 0.05 * (i % 2), -4.4}, {4.4, 4.4}, true, true);
    const double each = seconds_since(t0) / runs;
    // One start, many goals, as a sweep's episodes: the wave is kept, each goal only descends it.
    grid.plan({-4.4, -4.4}, {4.4, 4.4}, true, true);
    const int goals = 2000;
    t0 = Clock::now();
    for (int i = 0; i < goals; ++i)
      plan = grid.plan({-4.4, -4.4}, {4.4 - 0.001 * i, 4.4 - 0.0005 * i}, true, true);
    const double again = seconds_since(t0) / goals;
    std::printf("10 x 10 m map at 5 cm (%d x %d cells), 1 thread of %u cores:\n", grid.width(),
                grid.height(), cores);
    std::printf("  inflated grid built with FCL once per world: %.1f ms\n", build * 1e3);
    std::printf(
        "  wavefront plan corner to corner:              %.2f ms (%s, %.2f m, %zu legs)   "
        "target <= 10 ms  %s\n",
        each * 1e3, reason_name(plan.reason), plan.length, plan.waypoints.size() - 1,
        each <= 0.010 ? "met" : "MISSED");
    std::printf("  another goal from the same start (wave kept): %.3f ms (%.0fx faster)\n\n",
                again * 1e3, each / again);
  }

  {
    SweepRequest rq;
    rq.cup = {-0.2, 0.1};
    rq.arm = Arm::Left;
    rq.threads = static_cast<int>(cores);
    const SuccessMap all = sweep_success_map(kitchen, rq);
    rq.threads = 1;
    const SuccessMap one = sweep_success_map(kitchen, rq);
    std::printf("full sweep, %d cells at 2.5 cm, %d episodes each:\n", all.nx * all.ny,
                all.episodes);
    std::printf("  %u threads: %.3f s   1 thread: %.3f s (%.2fx)   target <= 5 s on 2 cores  %s\n",
                cores, all.seconds, one.seconds, one.seconds / all.seconds,
                all.seconds <= 5 ? "met" : "MISSED");
    std::printf("  same map either way: %s\n",
                all.outcome == one.outcome && all.succeeded == one.succeeded ? "yes" : "NO");
  }
  return 0;
}
