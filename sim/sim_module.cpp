#include "sim/sim_module.hpp"

#include "sim/projection.hpp"
#include "sim/sim_command.hpp"
#include "sim/world_file.hpp"

namespace {

bool install_projection_from_file(arplan::Runtime& rt, const std::string& world_file, uint64_t seed,
                                  std::string& error) {
  try {
    arplan::sim::install_projection(rt, arplan::sim::load_world_file(world_file), seed);
    return true;
  } catch (const arplan::sim::WorldFileError& e) {
    error = e.what();
  } catch (const std::invalid_argument& e) {
    error = world_file + ": " + e.what();
  }
  return false;
}

bool install_projection_in_world(arplan::Runtime& rt, const arplan::sim::WorldSpec& world,
                                 uint64_t seed, std::string& error) {
  const std::vector<arplan::sim::WorldFault> faults = arplan::sim::validate(world);
  if (!faults.empty()) {
    error = "world " + world.name + ":";
    for (const arplan::sim::WorldFault& f : faults) {
      error += " " + (f.object.empty() ? std::string() : f.object + ": ") + f.message + ";";
    }
    error.pop_back();
    return false;
  }
  try {
    arplan::sim::install_projection(rt, world, seed);
    return true;
  } catch (const std::invalid_argument& e) {
    error = "world " + world.name + ": " + e.what();
  }
  return false;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const arplan::sim::SimModule*
arplan_sim_module() {
  static const arplan::sim::SimModule module{
      arplan::sim::SimModule::kVersion, &arplan::sim::run_sim_command,
      &install_projection_from_file, &install_projection_in_world};
  return &module;
}
