// The paper's two-cup experiment (Section VII): two cups on the table's edge, 20 to 60 cm apart,
// picked up by the default plan and by the plan transformational planning makes of it, each
// projected under the same seeds. It needs the planner (layer 6), so it lives here in the cli,
// not with the learning layer's experiments.
#pragma once

#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/statistics.hpp"
#include "sim/sim_module.hpp"
#include "sim/world_spec.hpp"

namespace arplan::cli {

struct TwoCupsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TwoCupsRequest {
  sim::WorldSpec world;           // holds cup-1 and cup-2 on one table
  std::string plan_text;          // a plan file's text; its last top-level plan is the one planned
  std::string plan_source;        // the file's name, for error positions
  std::vector<double> distances;  // m between the cups; empty: 0.20 to 0.60 in 5 cm steps
  int seeds = 10;                 // seeds 1 to `seeds` for every projection
  double timeout = 60;            // s of real time the planner may take per distance
  int threads = 0;  // distances run at once, each in its own interpreter; 0: all cores
};

// One plan's projections at one distance, in seed order.
struct PlanRuns {
  std::vector<double> durations;      // simulated s
  std::vector<std::string> statuses;  // "succeeded", "failed" or "error"
  double mean() const;
  double standard_deviation() const;  // the sample's (n - 1)
  double success_rate() const;
};

struct TwoCupsRow {
  double distance = 0;
  std::string plan;        // the top-level plan planned
  sim::Vec2 cup_1, cup_2;  // where the cups stood
  PlanRuns original;       // the default plan
  PlanRuns transformed;    // the plan the planner left (the default one when nothing applied)
  bool applied = false;    // whether the planner kept a transformation
  bool flawed = false;     // whether the planner found a flaw to fix
  // When a rule's candidate was projected and turned down: the planner's reason ("it succeeds
  // less often (70% against 100%)", say; empty otherwise) and its projections.
  std::string rejected;
  PlanRuns candidate;
  std::vector<std::string> rules;  // the rules behind the kept replacements
  std::string stopped;             // why the planner stopped (:no-flaws, :no-improvement, ...)
  learning::WelchTest test;        // original against transformed durations
  int warnings = 0;                // lines the projections wrote to *error-output*
};

// `world` with cup-1 and cup-2 `distance` apart along the edge of the table cup-1 stands on,
// symmetric about the point midway between where they stand in `world`. TwoCupsError when the
// world has no such cups or they stand on different tables.
sim::WorldSpec world_with_cups_apart(const sim::WorldSpec& world, double distance);

// Runs every distance (deterministic for any thread count: each distance has its own
// interpreter and the seeds fix every projection). `progress` is called with the distances
// done, from one thread at a time. TwoCupsError when a distance cannot run (a bad world, a plan
// that does not load or cannot run at all), naming the distance.
std::vector<TwoCupsRow> run_two_cups_experiment(const TwoCupsRequest& request,
                                                const sim::SimModule& sim,
                                                const std::function<void(int, int)>& progress = {});

// `rpl experiment two-cups ...`; `args` excludes "experiment". 0 on success, 1 when the run
// failed (a bad file, an unwritable output), 2 for a usage error.
int two_cups_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace arplan::cli
