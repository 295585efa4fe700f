// Finds and loads the simulator module (sim/sim_module.hpp) the first time rpl needs it.
#pragma once

#include <string>

#include "sim/sim_module.hpp"

namespace arplan::cli {

// The loaded module, or null with `error` saying why (not built, not found, wrong version).
// The module is looked for in $ARPLAN_SIM_MODULE, else in ../lib/arplan/ beside the program.
const sim::SimModule* load_sim_module(std::string& error);

}  // namespace arplan::cli
