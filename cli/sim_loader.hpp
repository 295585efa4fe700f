// Finds and loads rpl's on-demand modules the first time a command needs them: the simulator
// (sim/sim_module.hpp) and offline learning (learning/learn_module.hpp), each of which carries
// Simbody and FCL, and the pictures (learning/pictures_module.hpp), which carries Cairo, so that
// no other command pays for loading them.
#pragma once

#include <string>

#include "learning/learn_module.hpp"
#include "learning/pictures_module.hpp"
#include "sim/sim_module.hpp"

namespace arplan::cli {

// The loaded module, or null with `error` saying why (not built, not found, wrong version).
// The simulator module is looked for in $ARPLAN_SIM_MODULE, else in ../lib/arplan/ beside the
// program; the learning module in $ARPLAN_LEARN_MODULE and the pictures module in
// $ARPLAN_PICTURES_MODULE, else in the same folder.
const sim::SimModule* load_sim_module(std::string& error);
const learning::LearnModule* load_learn_module(std::string& error);
const learning::PicturesModule* load_pictures_module(std::string& error);

}  // namespace arplan::cli
