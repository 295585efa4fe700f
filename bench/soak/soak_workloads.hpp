// The soak's three workloads, run in one interpreter as `rpl`'s REPL holds it (the plan layer,
// Prolog and ARPLACE installed, the simulator linked statically, projecting in
// examples/worlds/kitchen.rpl), each sampling the process as it goes (process_probe.hpp). The
// benchmark (soak_bench.cpp) and the test (tests/soak/) run the same code at different lengths.
#pragma once

#include <cstddef>
#include <string>

#include "bench/soak/process_probe.hpp"
#include "embedding/interpreter.hpp"

namespace arplan::soak {

struct Projections {
  SoakSeries series;
  int failures = 0;  // runs whose plan failed (some seeds' perception or grasps do)
};

struct SimulatedDay {
  SoakSeries series;  // steps are simulated hours
  long fired = 0;     // the monitor's count, as the plan returned it
  long expected = 0;  // the times the light came on
  size_t trace_events = 0;
};

class SoakHost {
 public:
  // `source_dir` is the checkout, for the world, the example plan and bench/soak/soak.rpl.
  explicit SoakHost(const std::string& source_dir);

  // Projects pick-two-cups `runs` times, sampling after every `every` runs (and before the
  // first). With `vary_seed`, run i (from 0) starts from seed i + 1, else every run from seed 1.
  Projections projections(int runs, int every, bool vary_seed);
  // Runs `tasks` short tasks, ten to a top-level plan (soak-tasks), sampling after every
  // `every` tasks; throws unless every task ran.
  SoakSeries short_tasks(long tasks, long every);
  // `tasks` short tasks inside one top-level plan (soak-tasks-in-one-run), run twice: the
  // run's task tree is kept until the next run starts, so memory grows within the first and
  // is reused by the second. Samples before, after the first run and after the second.
  SoakSeries tasks_in_one_run(long tasks);
  // One top-level plan (soak-day) of `seconds` simulated seconds; the light toggles every
  // `period` seconds and the process is sampled every `sample_every` toggles.
  SimulatedDay simulated_day(double seconds, double period, int sample_every);

  Interpreter& lisp() { return lisp_; }

 private:
  Interpreter lisp_;
  SoakSeries* sampling_ = nullptr;  // where soak-sample records, during simulated_day
};

}  // namespace arplan::soak
