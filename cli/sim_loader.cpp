#include "cli/sim_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace arplan::cli {

namespace {

std::string module_path() {
  if (const char* path = std::getenv("ARPLAN_SIM_MODULE"); path && *path) return path;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "libarplan_sim_module.so";
  return (exe.parent_path().parent_path() / "lib" / "arplan" / "libarplan_sim_module.so").string();
}

}  // namespace

const sim::SimModule* load_sim_module(std::string& error) {
  static const sim::SimModule* loaded = nullptr;
  if (loaded) return loaded;
  const std::string path = module_path();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    error = "cannot load the simulator module: " + std::string(dlerror()) +
            " (is this build configured with -DARPLAN_BUILD_SIM=ON?)";
    return nullptr;
  }
  using Entry = const sim::SimModule* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "arplan_sim_module"));
  const sim::SimModule* module = entry ? entry() : nullptr;
  if (!module || module->version != sim::SimModule::kVersion) {
    error = path + " is not a simulator module of this version of rpl";
    return nullptr;
  }
  loaded = module;
  return loaded;
}

}  // namespace arplan::cli
