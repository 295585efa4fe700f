// Interpreters on several threads at once, as a host with one interpreter per simulated robot
// runs them: each projects golden plans in the kitchen world, and each trace, saved as JSON
// Lines, must be the text the same projection saves when it runs alone. Under `./dev tsan` the
// same runs must also report no data race.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <latch>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/rpl_lisp.hpp"
#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/trace_io.hpp"
#include "sim/projection.hpp"
#include "sim/world_file.hpp"

namespace arplan {
namespace {

namespace fs = std::filesystem;

struct GoldenPlan {
  const char* name;  // tests/golden/NAME.rpl, whose last top-level plan is run
  uint64_t seed;     // as the file's header gives it
};

// Plans that perceive, navigate, grasp, fail and recover, run par, pursue and whenever.
const GoldenPlan kPlans[] = {{"pick-two-cups", 1},    {"failed-grasp", 1},
                             {"par-perceive", 2},     {"pursue-deadline", 4},
                             {"fluent-whenever", 13}, {"try-in-order-recovery", 5}};

std::string source(const std::string& relative) {
  return std::string(ARPLAN_SOURCE_DIR) + "/" + relative;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// What one projection leaves: the text of its saved trace, and the answers of a Prolog query
// over that trace (as `rpl trace` and hosts ask them), printed.
struct Projected {
  std::string trace;
  std::string answers;
  bool operator==(const Projected&) const = default;
};

std::ostream& operator<<(std::ostream& out, const Projected& run) {
  return out << run.trace << "answers: " << run.answers;
}

// A fresh interpreter set up as `rpl test` sets one up, the plan projected, its trace saved to
// `out` and queried; what went wrong, instead, as the trace.
Projected project_and_save(const GoldenPlan& plan, const fs::path& out) {
  try {
    Interpreter lisp;
    cli::install_rpl_lisp(lisp);
    sim::install_projection(lisp.runtime(),
                            sim::load_world_file(source("examples/worlds/kitchen.rpl")), plan.seed);
    lisp.call("set", {lisp.symbol("*location-strategy*"), lisp.eval(":arplace")});
    lisp.load_file(source(std::string("tests/golden/") + plan.name + ".rpl"));
    const std::string top = lisp.print(lisp.eval("(car (last *top-level-plans*))"), false);
    plans::PlanRuntime& plans = plans::PlanRuntime::of(lisp.runtime());
    plans.run_header()["plan"] = top;
    try {
      lisp.call(top, {});
    } catch (const Error&) {
      // A plan that fails is a result: its trace records the failure.
    }
    plans::save_trace_file(plans.live_trace(), out.string());
    const Handle answers =
        lisp.eval("(force-ll (prolog '(and (task-path ?t ?path) (task-ended-at ?t ?end))))");
    return {read_text(out), lisp.print(answers)};
  } catch (const std::exception& e) {
    return {std::string("error: ") + e.what(), ""};
  }
}

class Threads : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ =
        new fs::path(fs::temp_directory_path() / ("arplan-threads-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    alone_ = new std::vector<Projected>;
    for (const GoldenPlan& plan : kPlans)
      alone_->push_back(project_and_save(plan, *dir_ / (std::string(plan.name) + ".alone.jsonl")));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete alone_;
  }

  // Runs `jobs[t]` (indices into kPlans) on thread t, every thread released at the same time;
  // returns each run's saved trace, thread by thread.
  static std::vector<std::vector<Projected>> at_once(const std::vector<std::vector<int>>& jobs) {
    std::vector<std::vector<Projected>> saved(jobs.size());
    std::latch start(static_cast<std::ptrdiff_t>(jobs.size()));
    std::vector<std::thread> threads;
    for (size_t t = 0; t < jobs.size(); ++t) {
      threads.emplace_back([&, t] {
        start.arrive_and_wait();
        for (int i : jobs[t]) {
          const fs::path out =
              *dir_ / (std::string(kPlans[i].name) + ".thread-" + std::to_string(t) + ".jsonl");
          saved[t].push_back(project_and_save(kPlans[i], out));
        }
      });
    }
    for (std::thread& th : threads) th.join();
    return saved;
  }

  static void expect_as_alone(const std::vector<std::vector<int>>& jobs,
                              const std::vector<std::vector<Projected>>& saved) {
    for (size_t t = 0; t < jobs.size(); ++t) {
      for (size_t k = 0; k < jobs[t].size(); ++k) {
        const int i = jobs[t][k];
        EXPECT_EQ(saved[t][k], (*alone_)[i])
            << kPlans[i].name << " on thread " << t << " differs from its run alone";
      }
    }
  }

  static fs::path* dir_;
  static std::vector<Projected>* alone_;
};

fs::path* Threads::dir_ = nullptr;
std::vector<Projected>* Threads::alone_ = nullptr;

// Alone, each run is the one `rpl test` checks: its golden trace, byte for byte.
TEST_F(Threads, EveryPlanProjectedAloneSavesItsGoldenTraceAndAnswersTheQuery) {
  for (size_t i = 0; i < std::size(kPlans); ++i) {
    const Projected& run = (*alone_)[i];
    const std::string golden = std::string("tests/golden/") + kPlans[i].name + ".trace.jsonl";
    EXPECT_EQ(run.trace, read_text(source(golden))) << kPlans[i].name;
    EXPECT_GT(std::count(run.answers.begin(), run.answers.end(), '?'), 4) << kPlans[i].name;
  }
}

TEST_F(Threads, TwoInterpretersProjectingTheSamePlanAtOnceGiveTheTraceAndAnswersOfItsRunAlone) {
  const std::vector<std::vector<int>> jobs = {{0}, {0}};
  expect_as_alone(jobs, at_once(jobs));
}

TEST_F(Threads,
       FourInterpretersProjectingSixPlansEachAtOnceGiveTheTracesAndAnswersOfTheirRunsAlone) {
  // Every thread projects every plan, each starting at a different one.
  std::vector<std::vector<int>> jobs(4);
  for (int t = 0; t < 4; ++t)
    for (int k = 0; k < static_cast<int>(std::size(kPlans)); ++k)
      jobs[t].push_back((t + k) % static_cast<int>(std::size(kPlans)));
  expect_as_alone(jobs, at_once(jobs));
}

}  // namespace
}  // namespace arplan
