// The simulator as a module that `rpl` loads on demand (libarplan_sim_module.so, next to the
// program in ../lib/arplan/). Simbody, FCL and LAPACK are large shared libraries whose loading
// would triple rpl's start-up, and most runs of rpl (scripts, the REPL, trace queries) never
// touch the simulator; C++ hosts and the tests link arplan_sim statically instead.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "runtime/runtime.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

// What the module offers its loader; the loader checks `version` before using the rest.
struct SimModule {
  static constexpr int kVersion = 3;
  int version;
  // `rpl sim ...` (see sim_command.hpp).
  int (*run_command)(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
  // Projects plans in the world of `world_file` (see projection.hpp); false with `error` set
  // when the file cannot be read.
  bool (*install_projection)(Runtime& rt, const std::string& world_file, uint64_t seed,
                             std::string& error);
  // The same for a world made in memory (a host that moves its objects, as the two-cup
  // experiment does); false with `error` listing its faults when it is not a usable world.
  bool (*install_projection_in_world)(Runtime& rt, const WorldSpec& world, uint64_t seed,
                                      std::string& error);
};

}  // namespace arplan::sim

// The module's one exported entry point.
extern "C" const arplan::sim::SimModule* arplan_sim_module();
