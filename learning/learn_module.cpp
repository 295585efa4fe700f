#include "learning/learn_module.hpp"

#include "learning/experiment_command.hpp"
#include "learning/learn_command.hpp"

extern "C" __attribute__((visibility("default"))) const arplan::learning::LearnModule*
arplan_learn_module() {
  static const arplan::learning::LearnModule module{arplan::learning::LearnModule::kVersion,
                                                    &arplan::learning::run_learn_command,
                                                    &arplan::learning::run_experiment_command};
  return &module;
}
