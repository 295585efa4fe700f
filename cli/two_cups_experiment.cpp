// Running the two-cup experiment: a world per distance, an interpreter per world, and the
// planner's report read back into plain numbers.
#include "cli/two_cups_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli/rpl_lisp.hpp"
#include "embedding/interpreter.hpp"

namespace arplan::cli {

double PlanRuns::mean() const {
  double s = 0;
  for (double d : durations) s += d;
  return durations.empty() ? 0 : s / static_cast<double>(durations.size());
}

double PlanRuns::standard_deviation() const {
  if (durations.size() < 2) return 0;
  const double m = mean();
  double s = 0;
  for (double d : durations) s += (d - m) * (d - m);
  return std::sqrt(s / static_cast<double>(durations.size() - 1));
}

double PlanRuns::success_rate() const {
  if (statuses.empty()) return 0;
  double n = 0;
  for (const std::string& s : statuses) n += s == "succeeded";
  return n / static_cast<double>(statuses.size());
}

namespace {

sim::Cup* cup_named(sim::WorldSpec& world, const std::string& name) {
  for (sim::Cup& c : world.cups) {
    if (c.name == name) return &c;
  }
  throw TwoCupsError("world " + world.name + " has no cup named " + name +
                     " (the experiment moves cup-1 and cup-2)");
}

std::string distance_name(double distance) {
  std::ostringstream s;
  s << distance * 100 << " cm";
  return s.str();
}

// The summary plist the planner reports for one evaluation (:durations :statuses ...).
PlanRuns plan_runs(Interpreter& lisp, const Handle& summary) {
  PlanRuns runs;
  const Handle durations = lisp.call("getf", {summary, lisp.eval(":durations")});
  const Handle statuses = lisp.call("getf", {summary, lisp.eval(":statuses")});
  const int64_t n = lisp.to_integer(lisp.call("length", {durations}));
  for (int64_t i = 0; i < n; ++i) {
    runs.durations.push_back(lisp.to_real(lisp.call("nth", {lisp.integer(i), durations})));
    runs.statuses.push_back(lisp.to_string(lisp.call("nth", {lisp.integer(i), statuses})));
  }
  return runs;
}

int warning_lines(const std::string& log) {
  int n = 0;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

TwoCupsRow run_distance(const TwoCupsRequest& rq, const sim::SimModule& sim, double distance) {
  TwoCupsRow row;
  row.distance = distance;
  const sim::WorldSpec world = world_with_cups_apart(rq.world, distance);
  row.cup_1 = world.find_cup("cup-1")->position;
  row.cup_2 = world.find_cup("cup-2")->position;

  // The plan's own output and the projections' warnings (ARPLACE extrapolations, say) are kept
  // out of the table; the warnings are counted.
  std::ostringstream output, log;
  Interpreter::Options options;
  options.output = &output;
  options.errors = &log;
  Interpreter lisp(options);
  install_rpl_lisp(lisp);
  std::string error;
  if (!sim.install_projection_in_world(lisp.runtime(), world, 1, error)) throw TwoCupsError(error);
  lisp.eval(rq.plan_text, rq.plan_source);
  const std::string plan = lisp.print(lisp.eval("(car (last *top-level-plans*))"), false);
  if (plan == "nil") throw TwoCupsError(rq.plan_source + ": no def-top-level-plan to plan");
  row.plan = plan;
  std::ostringstream call;
  call << "(plan-transformationally '" << plan << " :seeds " << rq.seeds << " :timeout "
       << rq.timeout << ")";
  const Handle report = lisp.eval(call.str(), "rpl experiment two-cups");
  auto get = [&](const Handle& plist, const char* key) {
    return lisp.call("getf", {plist, lisp.eval(key)});
  };
  row.original = plan_runs(lisp, get(report, ":original"));
  row.transformed = plan_runs(lisp, get(report, ":best"));
  const Handle replacements = get(report, ":replacements");
  row.applied = lisp.truthy(replacements);
  const Handle rules =
      lisp.call("remove-duplicates",
                {lisp.call("mapcar", {lisp.eval("(lambda (r) (getf r :rule))"), replacements})});
  const int64_t n = lisp.to_integer(lisp.call("length", {rules}));
  for (int64_t i = 0; i < n; ++i) {
    row.rules.push_back(lisp.print(lisp.call("nth", {lisp.integer(i), rules}), false));
  }
  row.stopped = lisp.print(lisp.call("symbol-name", {get(report, ":stopped")}), false);
  row.flawed = lisp.truthy(get(report, ":iterations"));
  if (!row.applied) {
    // The first candidate the planner projected (an entry with :after) and turned down.
    const Handle tried = lisp.call(
        lisp.eval("(lambda (iterations) (block found (dolist (i iterations) (dolist (c (getf i "
                  ":candidates)) (when (getf c :after) (return-from found c))))))"),
        {get(report, ":iterations")});
    if (lisp.truthy(tried)) {
      row.rejected = lisp.to_string(get(tried, ":reason"));
      row.candidate = plan_runs(lisp, get(tried, ":after"));
    }
  }
  row.test = learning::welch_t_test(row.original.durations, row.transformed.durations);
  row.warnings = warning_lines(log.str());
  return row;
}

}  // namespace

sim::WorldSpec world_with_cups_apart(const sim::WorldSpec& world, double distance) {
  sim::WorldSpec moved = world;
  sim::Cup* one = cup_named(moved, "cup-1");
  sim::Cup* two = cup_named(moved, "cup-2");
  if (one->on != two->on) {
    throw TwoCupsError("world " + world.name + ": cup-1 stands on " + one->on + " and cup-2 on " +
                       two->on + "; the experiment needs both on one table");
  }
  const sim::Table* table = moved.find_table(one->on);
  if (!table) {
    throw TwoCupsError("world " + world.name + ": cup-1 stands on " + one->on +
                       ", which is not a table");
  }
  // Along the table's own x axis, which runs along its front edge; cup-1 on the lower side.
  const double ex = std::cos(table->pose.theta), ey = std::sin(table->pose.theta);
  const sim::Vec2 centre{(one->position.x + two->position.x) / 2,
                         (one->position.y + two->position.y) / 2};
  one->position = {centre.x - ex * distance / 2, centre.y - ey * distance / 2};
  two->position = {centre.x + ex * distance / 2, centre.y + ey * distance / 2};
  return moved;
}

std::vector<TwoCupsRow> run_two_cups_experiment(const TwoCupsRequest& request,
                                                const sim::SimModule& sim,
                                                const std::function<void(int, int)>& progress) {
  TwoCupsRequest rq = request;
  if (rq.distances.empty()) {
    for (int cm = 20; cm <= 60; cm += 5) rq.distances.push_back(cm / 100.0);
  }
  const int total = static_cast<int>(rq.distances.size());
  int threads = rq.threads > 0 ? rq.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, total));

  std::vector<TwoCupsRow> rows(rq.distances.size());
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex lock;  // guards done, first_error and the progress callback
  int done = 0;
  std::exception_ptr first_error;
  std::string failed_at;
  auto work = [&] {
    for (int i = next++; i < total && !failed; i = next++) {
      try {
        rows[i] = run_distance(rq, sim, rq.distances[i]);
      } catch (...) {
        const std::lock_guard<std::mutex> hold(lock);
        if (!first_error) {
          first_error = std::current_exception();
          failed_at = distance_name(rq.distances[i]);
        }
        failed = true;
        return;
      }
      const std::lock_guard<std::mutex> hold(lock);
      ++done;
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work);
  work();
  for (std::thread& w : workers) w.join();
  if (first_error) {
    try {
      std::rethrow_exception(first_error);
    } catch (const std::exception& e) {
      throw TwoCupsError("at " + failed_at + ": " + e.what());
    }
  }
  return rows;
}

}  // namespace arplan::cli
