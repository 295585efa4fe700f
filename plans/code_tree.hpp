// The code tree: the code each task-tree node ran, keyed by its path, and the replacements a
// transformation installs (CRAM's replace-task-code). Replacements outlive the run that made
// them: the next projection of the plan runs the replaced code at that path.
#pragma once

#include <map>
#include <string>

#include "runtime/runtime.hpp"

namespace arplan::plans {

class CodeTree {
 public:
  struct Replacement {
    Value code;   // the form, for display and for the trace
    Value thunk;  // what runs instead
  };

  // Paths are keyed by their printed form, which is stable from one run to the next.
  void clear_recorded() { recorded_.clear(); }
  void record(const std::string& path, Value code) { recorded_[path] = code; }
  const std::map<std::string, Value>& recorded() const { return recorded_; }

  void replace(const std::string& path, Value code, Value thunk) {
    replacements_[path] = {code, thunk};
  }
  const Replacement* replacement(const std::string& path) const {
    auto it = replacements_.find(path);
    return it == replacements_.end() ? nullptr : &it->second;
  }
  bool remove_replacement(const std::string& path) { return replacements_.erase(path) > 0; }
  void clear_replacements() { replacements_.clear(); }
  const std::map<std::string, Replacement>& replacements() const { return replacements_; }

  void trace(Marker& m) const {
    for (const auto& [path, code] : recorded_) m.mark(code);
    for (const auto& [path, r] : replacements_) {
      m.mark(r.code);
      m.mark(r.thunk);
    }
  }

 private:
  std::map<std::string, Value> recorded_;
  std::map<std::string, Replacement> replacements_;
};

}  // namespace arplan::plans
