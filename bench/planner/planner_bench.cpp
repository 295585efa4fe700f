// Transformational planning against issue 11's target: planning the two-cup task in the kitchen,
// every projection included, 10 seeds per evaluation, <= 0.2 s on one core. Beside it, measured
// in the same process, the projections alone: the same number of projections of the same plans
// under the same seeds (the original plan's and the transformed plan's), without the flaw search,
// the rules or the loop's bookkeeping. CPU time, alternating rounds, the median with the range;
// each round's ratio gives the ratio's spread.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "bench/cpu_time.hpp"
#include "embedding/interpreter.hpp"
#include "learning/arplace_lisp.hpp"
#include "plans/plans.hpp"
#include "reasoning/planner/planner.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "sim/projection.hpp"
#include "sim/world_file.hpp"

using namespace arplan;
using arplan::bench::median;
using arplan::bench::thread_cpu_seconds;

namespace {

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double min_of(const std::vector<double>& xs) { return *std::min_element(xs.begin(), xs.end()); }
double max_of(const std::vector<double>& xs) { return *std::max_element(xs.begin(), xs.end()); }

// Planning from the plan as written: the planner leaves its best plan in place, so each run
// starts by clearing it.
constexpr const char* kPlanning =
    "(progn (clear-code-replacements)"
    "       (setq *report* (plan-transformationally 'pick-two-cups :seeds 10)) nil)";

// The peer: each seed's projection of the original plan, then of the plan the planner found
// (its replacements, taken from a report made before timing), nothing else.
constexpr const char* kProjectionsAlone =
    "(progn (clear-code-replacements)"
    "       (dotimes (i 10) (projection-seed (+ i 1)) (pick-two-cups))"
    "       (install-replacements (getf *report* :replacements))"
    "       (dotimes (i 10) (projection-seed (+ i 1)) (pick-two-cups))"
    "       (clear-code-replacements) (projection-seed 1) nil)";

// Where the rest goes: the same projections, each followed by the flaw search the planner makes
// on its trace.
constexpr const char* kProjectionsAndFlawSearch =
    "(progn (clear-code-replacements)"
    "       (dotimes (i 10) (projection-seed (+ i 1)) (pick-two-cups) (find-flaws :live))"
    "       (install-replacements (getf *report* :replacements))"
    "       (dotimes (i 10) (projection-seed (+ i 1)) (pick-two-cups) (find-flaws :live))"
    "       (clear-code-replacements) (projection-seed 1) nil)";

// The peer's durations, to check that it projects what the planner projected.
constexpr const char* kPeerDurations =
    "(progn (clear-code-replacements)"
    "       (prog1 (append (loop for i from 1 to 10 collect"
    "                        (progn (projection-seed i) (pick-two-cups) (sim-time)))"
    "                      (progn (install-replacements (getf *report* :replacements))"
    "                             (loop for i from 1 to 10 collect"
    "                               (progn (projection-seed i) (pick-two-cups) (sim-time)))))"
    "              (clear-code-replacements) (projection-seed 1)))";

}  // namespace

int main() {
  std::printf("transformational planning benchmark on %u cores (CPU time of one thread)\n\n",
              std::thread::hardware_concurrency());
  Interpreter lisp;
  install_prolog(lisp.runtime());
  install_plans(lisp.runtime());
  learning::install_arplace_lisp(lisp.runtime());
  planner::install_planner(lisp.runtime());
  sim::install_projection(
      lisp.runtime(),
      sim::load_world_file(std::string(ARPLAN_SOURCE_DIR) + "/examples/worlds/kitchen.rpl"), 1);
  lisp.load_file(std::string(ARPLAN_SOURCE_DIR) + "/examples/pick-two-cups.rpl");
  lisp.eval("(defvar *report* nil)");

  // Warm-up, untimed: the planner's Lisp loads on first need, the navigation grid is built on
  // the first navigation, the library's functions are analysed on their first call.
  lisp.eval(kPlanning);
  lisp.eval(kProjectionsAlone);
  lisp.eval(kProjectionsAndFlawSearch);

  const int64_t projections = lisp.to_integer(lisp.eval("(getf *report* :projections)"));
  const std::string stopped = lisp.print(lisp.eval("(getf *report* :stopped)"));
  const std::string planned =
      lisp.print(lisp.eval("(append (getf (getf *report* :original) :durations)"
                           "        (getf (getf *report* :best) :durations))"));
  if (projections != 20 || planned != lisp.print(lisp.eval(kPeerDurations))) {
    std::fprintf(stderr,
                 "planner_bench: the peer does not project what the planner did (%lld "
                 "projections, stopped %s)\n",
                 static_cast<long long>(projections), stopped.c_str());
    return 1;
  }
  const double before = lisp.to_real(lisp.eval("(getf (getf *report* :original) :mean-duration)"));
  const double after = lisp.to_real(lisp.eval("(getf (getf *report* :best) :mean-duration)"));

  const int rounds = 9, calls = 5;
  std::vector<double> planning, alone, searching, ratio, process_share;
  for (int r = 0; r < rounds; ++r) {
    double p0 = process_cpu_seconds(), t0 = thread_cpu_seconds();
    for (int i = 0; i < calls; ++i) lisp.eval(kPlanning);
    const double thread_s = thread_cpu_seconds() - t0;
    process_share.push_back((process_cpu_seconds() - p0) / thread_s);
    planning.push_back(thread_s / calls);
    t0 = thread_cpu_seconds();
    for (int i = 0; i < calls; ++i) lisp.eval(kProjectionsAlone);
    alone.push_back((thread_cpu_seconds() - t0) / calls);
    ratio.push_back(planning.back() / alone.back());
    t0 = thread_cpu_seconds();
    for (int i = 0; i < calls; ++i) lisp.eval(kProjectionsAndFlawSearch);
    searching.push_back((thread_cpu_seconds() - t0) / calls);
  }
  const double plan_s = median(planning);
  std::printf(
      "planning pick-two-cups, 10 seeds per evaluation (%lld projections, stopped %s;\n"
      "mean %.2f s -> %.2f s simulated), median of %d alternating rounds of %d runs:\n",
      static_cast<long long>(projections), stopped.c_str(), before, after, rounds, calls);
  std::printf("  planning          %.1f ms (%.1f-%.1f)   target <= 200 ms  %s\n", plan_s * 1e3,
              min_of(planning) * 1e3, max_of(planning) * 1e3, plan_s <= 0.2 ? "met" : "NOT met");
  std::printf("  projections alone %.1f ms (%.1f-%.1f)\n", median(alone) * 1e3, min_of(alone) * 1e3,
              max_of(alone) * 1e3);
  std::printf(
      "  planning costs %.2fx the projections alone (rounds %.2f-%.2f): flaw search, "
      "rules and the loop %.1f ms\n",
      median(ratio), min_of(ratio), max_of(ratio), (plan_s - median(alone)) * 1e3);
  std::printf(
      "  of that, the flaw search: projections with find-flaws after each %.1f ms "
      "(%.1f-%.1f), %.1f ms more than the projections alone\n",
      median(searching) * 1e3, min_of(searching) * 1e3, max_of(searching) * 1e3,
      (median(searching) - median(alone)) * 1e3);
  // One flaw search on one run's trace, and the ARPLACE query Listing 1 makes per answer.
  lisp.eval("(clear-code-replacements) (projection-seed 1) (pick-two-cups)");
  const char* search = "(find-flaws :live)";
  const char* joint_place = "(force-ll (prolog '(optimized-action-location cup-1 cup-2 ?l)))";
  lisp.eval(search);
  const double search_s = arplan::bench::cpu_per_call(100, [&] { lisp.eval(search); });
  const double joint_s = arplan::bench::cpu_per_call(100, [&] { lisp.eval(joint_place); });
  std::printf(
      "  one find-flaws on a run's trace %.2f ms; Listing 1's optimized-action-location, "
      "which it calls once per answer (2), %.2f ms\n",
      search_s * 1e3, joint_s * 1e3);
  std::printf("  process CPU / this thread's CPU while planning: %.3f (one core)\n",
              max_of(process_share));
  return EXIT_SUCCESS;
}
