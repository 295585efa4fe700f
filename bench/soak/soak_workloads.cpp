#include "bench/soak/soak_workloads.hpp"

#include <stdexcept>

#include "learning/arplace_lisp.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "sim/projection.hpp"
#include "sim/world_file.hpp"

namespace arplan::soak {

namespace {

constexpr long kTasksPerPlan = 10;  // soak-tasks' par children

void record(SoakSeries& series, double step) { series.points.push_back({step, sample_process()}); }

}  // namespace

SoakHost::SoakHost(const std::string& source_dir) {
  install_prolog(lisp_.runtime());
  install_plans(lisp_.runtime());
  learning::install_arplace_lisp(lisp_.runtime());
  sim::install_projection(lisp_.runtime(),
                          sim::load_world_file(source_dir + "/examples/worlds/kitchen.rpl"), 1);
  lisp_.define_native(
      "soak-sample",
      [this](Interpreter& in, const Args& args) {
        if (sampling_) record(*sampling_, in.to_real(args[0]));
        return in.nil();
      },
      Arity(1, 1), "(soak-sample STEP): samples the process for the running soak.");
  lisp_.load_file(source_dir + "/examples/pick-two-cups.rpl");
  lisp_.load_file(source_dir + "/bench/soak/soak.rpl");
}

Projections SoakHost::projections(int runs, int every, bool vary_seed) {
  Projections out;
  out.series = {"projections", "runs", {}};
  record(out.series, 0);
  for (int i = 0; i < runs; ++i) {
    lisp_.call("projection-seed", {lisp_.integer(vary_seed ? i + 1 : 1)});
    try {
      lisp_.call("pick-two-cups", {});
    } catch (const Error&) {
      ++out.failures;
    }
    if ((i + 1) % every == 0) record(out.series, i + 1);
  }
  return out;
}

SoakSeries SoakHost::short_tasks(long tasks, long every) {
  if (every % kTasksPerPlan != 0 || tasks % kTasksPerPlan != 0)
    throw std::invalid_argument("soak: tasks are run ten to a plan");
  SoakSeries series{"short tasks", "tasks", {}};
  const int64_t before = lisp_.to_integer(lisp_.eval("*soak-ticks*"));
  record(series, 0);
  for (long done = 0; done < tasks;) {
    lisp_.call("soak-tasks", {});
    done += kTasksPerPlan;
    if (done % every == 0) record(series, static_cast<double>(done));
  }
  const int64_t ran = lisp_.to_integer(lisp_.eval("*soak-ticks*")) - before;
  if (ran != tasks)
    throw std::runtime_error("soak: " + std::to_string(ran) + " of " + std::to_string(tasks) +
                             " short tasks ran");
  return series;
}

SoakSeries SoakHost::tasks_in_one_run(long tasks) {
  if (tasks % kTasksPerPlan != 0) throw std::invalid_argument("soak: tasks are run ten at once");
  SoakSeries series{"tasks in one run", "runs", {}};
  record(series, 0);
  for (int run = 1; run <= 2; ++run) {
    lisp_.call("soak-tasks-in-one-run", {lisp_.integer(tasks / kTasksPerPlan)});
    record(series, run);
  }
  return series;
}

SimulatedDay SoakHost::simulated_day(double seconds, double period, int sample_every) {
  SimulatedDay out;
  out.series = {"simulated day", "simulated hours", {}};
  record(out.series, 0);
  sampling_ = &out.series;
  const long toggles = static_cast<long>(seconds / period);
  try {
    out.fired = lisp_.to_integer(lisp_.call(
        "soak-day", {lisp_.real(seconds), lisp_.real(period), lisp_.integer(sample_every)}));
  } catch (...) {
    sampling_ = nullptr;
    throw;
  }
  sampling_ = nullptr;
  out.expected = (toggles + 1) / 2;  // on at the 1st, 3rd, ... toggle
  out.trace_events = plans::PlanRuntime::of(lisp_.runtime()).live_trace().events.size();
  return out;
}

}  // namespace arplan::soak
