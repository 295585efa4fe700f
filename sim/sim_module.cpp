#include "sim/sim_module.hpp"

#include "sim/sim_command.hpp"

extern "C" __attribute__((visibility("default"))) const arplan::sim::SimModule*
arplan_sim_module() {
  static const arplan::sim::SimModule module{arplan::sim::SimModule::kVersion,
                                             &arplan::sim::run_sim_command};
  return &module;
}
