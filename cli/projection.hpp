// Projecting a plan file in a simulated world: what `rpl run` and `rpl test` share.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "embedding/interpreter.hpp"
#include "plans/trace.hpp"

namespace arplan::cli {

struct ProjectionRequest {
  std::string plan_file;
  std::string world_file;
  uint64_t seed = 1;
  std::string plan;  // the top-level plan to run; the file's last one when empty
  // How places to reach objects are chosen (*location-strategy*): "arplace" or "fixed".
  std::string locations = "arplace";
};

// Whether `name` is a location strategy `rpl run --locations` and golden headers accept.
bool valid_location_strategy(const std::string& name);

struct Projection {
  std::unique_ptr<Interpreter> lisp;  // kept, so the REPL can look at the run afterwards
  std::string plan;                   // the top-level plan that ran
  bool succeeded = false;
  std::string failure;  // the plan's failure, when it failed
  double duration = 0;  // simulated seconds
  const plans::Trace* trace = nullptr;
};

// Sets up an interpreter with the plan layer and the world, loads the plan file and checks that
// the top-level plan to run exists (out.plan), without running it. False, having written why to
// `err`, as for project.
bool load_plan(const ProjectionRequest& request, Projection& out, std::ostream& err);

// Sets up an interpreter with the plan layer and the world, loads the plan file and runs the
// top-level plan. Returns false, having written why to `err`, when the run could not start
// (no simulator, a bad world or plan file, no top-level plan); a plan that fails is a result.
bool project(const ProjectionRequest& request, Projection& out, std::ostream& err);

}  // namespace arplan::cli
