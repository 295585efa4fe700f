// The stages of `rpl learn` in one process, each beside its peer: collecting the episodes of
// both arms against the simulator's own sweep (the episode rate of the same scenario code),
// and fitting both GSMs against libsvm's training alone on the same data. Wall and CPU time over
// several runs: the median with the range.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "learning/episodes.hpp"
#include "learning/gsm_learning.hpp"
#include "learning/learning_report.hpp"
#include "sim/sweep.hpp"
#include "sim/world_file.hpp"

using namespace arplan;
using namespace arplan::learning;
using Clock = std::chrono::steady_clock;

namespace {

struct Spread {
  double median, min, max;
};

struct Timing {
  Spread wall, cpu;
};

Spread spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

Timing time_runs(int runs, const std::function<void()>& f) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < runs; ++i) {
    const auto w0 = Clock::now();
    const std::clock_t c0 = std::clock();
    f();
    cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double>(Clock::now() - w0).count());
  }
  return {spread(wall), spread(cpu)};
}

void print(const char* what, const Timing& t) {
  std::printf("  %-44s wall %7.3f s [%.3f, %.3f]  cpu %7.3f s [%.3f, %.3f]\n", what, t.wall.median,
              t.wall.min, t.wall.max, t.cpu.median, t.cpu.min, t.cpu.max);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const sim::WorldSpec world =
      sim::load_world_file(ARPLAN_SOURCE_DIR "/examples/worlds/kitchen.rpl");
  const TrainingSetup setup = training_setup(world);
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  std::printf(
      "learn_bench: %d cores, %d runs each, kitchen, 2 arms x %zu positions x 350 episodes\n",
      cores, runs, setup.cups.size());

  ExperienceSet sets[2];
  const Timing collect = time_runs(runs, [&] {
    for (int a = 0; a < 2; ++a) {
      EpisodeRequest rq;
      rq.arm = a == 0 ? Arm::Left : Arm::Right;
      sets[a] = collect_experience(world, setup, rq);
    }
  });
  const int episodes = static_cast<int>(sets[0].episodes.size() + sets[1].episodes.size());
  sim::SweepRequest sweep;
  sweep.cup = {-0.15, 0.2};
  long sweep_episodes = 0;
  const Timing peer_sweep = time_runs(runs, [&] {
    const sim::SuccessMap map = sim::sweep_success_map(world, sweep);
    sweep_episodes = static_cast<long>(map.nx) * map.ny * map.episodes;
  });
  print("collect both arms' episodes", collect);
  print("peer: rpl sim sweep's grid, same scenario", peer_sweep);
  const double rate = episodes / collect.wall.median,
               peer_rate = sweep_episodes / peer_sweep.wall.median;
  std::printf("  episodes/s %.0f vs the sweep's %.0f: ratio %.2f\n", rate, peer_rate,
              rate / peer_rate);

  GsmLearningOptions options;
  options.world = world.name;
  options.position_set = setup.position_set;
  options.table = setup.table;
  GsmLearning learned[2];
  const Timing fit = time_runs(runs, [&] {
    for (int a = 0; a < 2; ++a) learned[a] = learn_gsm(sets[a], options);
  });
  const Timing peer_svm = time_runs(runs, [&] {
    for (int a = 0; a < 2; ++a) {
      for (const PositionModel& m : learned[a].positions) SvmClassifier svm(m.robots, m.success);
    }
  });
  print("fit both GSMs (SVMs, contours, PDM)", fit);
  print("peer: libsvm training alone, same data", peer_svm);
  std::printf("  fitting / libsvm alone: %.2f\n", fit.wall.median / peer_svm.wall.median);
  std::printf("  rpl learn's work for both arms: %.2f s wall (target <= 10 s on 2 cores)\n",
              collect.wall.median + fit.wall.median);
  for (int a = 0; a < 2; ++a) {
    std::printf("\n%s arm:\n%s", arm_name(learned[a].gsm.arm),
                statistics_report(learned[a].gsm.stats, learned[a].gsm.kept_modes()).c_str());
  }
  return 0;
}
