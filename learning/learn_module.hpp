// The offline half of learning as a module that `rpl` loads on demand
// (libarplan_learn_module.so, beside the simulator's in ../lib/arplan/). It holds the simulator's
// objects, libsvm and the GSM code, so `rpl learn` needs no other module, and none of it costs
// rpl's start-up. C++ hosts and the tests link arplan_learning_offline statically instead.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace arplan::learning {

// What the module offers its loader; the loader checks `version` before using the rest.
struct LearnModule {
  static constexpr int kVersion = 2;
  int version;
  // `rpl learn ...` (see learn_command.hpp).
  int (*run_command)(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
  // `rpl experiment ...` (see experiment_command.hpp).
  int (*run_experiment)(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
};

}  // namespace arplan::learning

// The module's one exported entry point.
extern "C" const arplan::learning::LearnModule* arplan_learn_module();
