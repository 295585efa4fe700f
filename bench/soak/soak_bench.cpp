// The soak (issue 12): in one process, as a host or the REPL would, pick-two-cups projected
// many times, a million short tasks, and a plan of a simulated day with a whenever monitor,
// each sampled for resident memory, open file descriptors and memory mappings. Prints each
// workload's verdict against the bounds (resident memory after the warm-up grows by at most
// 5 %, descriptors and mappings not at all) and its CPU time per unit, draws the curves, and
// exits 1 when a bound is not met.
//   soak_bench [--projections N] [--tasks N] [--day SECONDS] [--out DIR]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench/cpu_time.hpp"
#include "bench/soak/soak_picture.hpp"
#include "bench/soak/soak_workloads.hpp"

using namespace arplan;

namespace {

using soak::ProcessSample;

constexpr double kRssGrowth = 0.05;
constexpr double kWarmUp = 0.1;  // of the projections and the tasks; the day's is its first hour
constexpr long kTasksInOneRun = 20000;

struct Options {
  int projections = 10000;
  long tasks = 1000000;
  double day = 86400;
  std::string out = std::string(ARPLAN_SOURCE_DIR) + "/bench/soak";
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--projections") && has_value) {
      o.projections = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--tasks") && has_value) {
      o.tasks = std::atol(argv[++i]);
    } else if (!std::strcmp(argv[i], "--day") && has_value) {
      o.day = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--out") && has_value) {
      o.out = argv[++i];
    } else {
      std::fprintf(stderr,
                   "soak_bench: unknown argument %s\nusage: soak_bench [--projections N] "
                   "[--tasks N] [--day SECONDS] [--out DIR]\n",
                   argv[i]);
      std::exit(2);
    }
  }
  if (o.projections < 100 || o.tasks < 1000 || o.tasks % 1000 || o.day < 3600) {
    std::fprintf(stderr,
                 "soak_bench: at least 100 projections, 1000 tasks (a multiple of "
                 "1000) and a day of 3600 s\n");
    std::exit(2);
  }
  return o;
}

bool report(const soak::SoakSeries& s, double warmed_up, double cpu, double units,
            const char* unit) {
  const soak::SoakVerdict v = soak::check_flat(s, warmed_up, kRssGrowth);
  std::printf("%s\n  CPU %.2f s, %.1f us per %s\n", v.message.c_str(), cpu, 1e6 * cpu / units,
              unit);
  return v.ok;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  soak::SoakHost host(ARPLAN_SOURCE_DIR);
  bool ok = true;

  double t0 = bench::thread_cpu_seconds();
  const soak::Projections p = host.projections(o.projections, o.projections / 100, true);
  double cpu = bench::thread_cpu_seconds() - t0;
  std::printf("pick-two-cups projected %d times, seeds 1 to %d, %d failed\n", o.projections,
              o.projections, p.failures);
  ok &= report(p.series, kWarmUp * o.projections, cpu, o.projections, "projection");

  t0 = bench::thread_cpu_seconds();
  const soak::SoakSeries tasks = host.short_tasks(o.tasks, o.tasks / 100);
  cpu = bench::thread_cpu_seconds() - t0;
  std::printf("%ld short tasks, ten to a top-level plan\n", o.tasks);
  ok &= report(tasks, kWarmUp * o.tasks, cpu, o.tasks, "task");

  t0 = bench::thread_cpu_seconds();
  const soak::SimulatedDay day = host.simulated_day(o.day, 1, 3600);
  cpu = bench::thread_cpu_seconds() - t0;
  std::printf(
      "a plan of %.0f simulated s, the light toggled every second: the monitor fired %ld "
      "times (expected %ld); %zu trace events\n",
      o.day, day.fired, day.expected, day.trace_events);
  ok &= report(day.series, 1, cpu, o.day / 3600, "simulated hour");
  ok &= day.fired == day.expected;

  // Not a bound: what a host that never ends its top-level plan would hold per task.
  const soak::SoakSeries one = host.tasks_in_one_run(kTasksInOneRun);
  const ProcessSample &before = one.points[0].sample, &first = one.points[1].sample,
                      &second = one.points[2].sample;
  std::printf(
      "%ld short tasks inside one top-level plan, run twice: RSS %ld -> %ld -> %ld KB, "
      "%.2f KB per task held until the run ends, %+.2f %% in the second run\n",
      kTasksInOneRun, before.rss_kb, first.rss_kb, second.rss_kb,
      double(first.rss_kb - before.rss_kb) / kTasksInOneRun,
      100.0 * double(second.rss_kb - first.rss_kb) / double(first.rss_kb));

  char note[256];
  std::snprintf(note, sizeof note, "soak_bench --projections %d --tasks %ld --day %.0f",
                o.projections, o.tasks, o.day);
  soak::draw_soak({p.series, tasks, day.series}, {kWarmUp * o.projections, kWarmUp * o.tasks, 1},
                  o.out + "/soak-memory.png", o.out + "/soak-handles.png", note);
  std::printf("%s\n", ok ? "all bounds met" : "A BOUND IS NOT MET");
  return ok ? 0 : 1;
}
