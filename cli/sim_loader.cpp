#include "cli/sim_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace arplan::cli {

namespace {

constexpr const char* kSimHint = " (is this build configured with -DARPLAN_BUILD_SIM=ON?)";

std::string module_path(const char* variable, const char* file) {
  if (const char* path = std::getenv(variable); path && *path) return path;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return file;
  return (exe.parent_path().parent_path() / "lib" / "arplan" / file).string();
}

// The entry point `symbol` of the module, called; null with `error` set when it cannot be had.
template <typename Module>
const Module* open_module(const char* variable, const char* file, const char* symbol,
                          const char* what, const char* hint, std::string& error) {
  const std::string path = module_path(variable, file);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    error = std::string("cannot load the ") + what + " module: " + dlerror() + hint;
    return nullptr;
  }
  using Entry = const Module* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, symbol));
  const Module* module = entry ? entry() : nullptr;
  if (!module || module->version != Module::kVersion) {
    error = path + " is not a " + what + " module of this version of rpl";
    return nullptr;
  }
  return module;
}

}  // namespace

const sim::SimModule* load_sim_module(std::string& error) {
  static const sim::SimModule* loaded = nullptr;
  if (!loaded) {
    loaded = open_module<sim::SimModule>("ARPLAN_SIM_MODULE", "libarplan_sim_module.so",
                                         "arplan_sim_module", "simulator", kSimHint, error);
  }
  return loaded;
}

const learning::LearnModule* load_learn_module(std::string& error) {
  static const learning::LearnModule* loaded = nullptr;
  if (!loaded) {
    loaded = open_module<learning::LearnModule>("ARPLAN_LEARN_MODULE", "libarplan_learn_module.so",
                                                "arplan_learn_module", "learning", kSimHint, error);
  }
  return loaded;
}

const learning::PicturesModule* load_pictures_module(std::string& error) {
  static const learning::PicturesModule* loaded = nullptr;
  if (!loaded) {
    loaded = open_module<learning::PicturesModule>("ARPLAN_PICTURES_MODULE",
                                                   "libarplan_pictures_module.so",
                                                   "arplan_pictures_module", "pictures", "", error);
  }
  return loaded;
}

}  // namespace arplan::cli
