// A task: one node of the task tree, running its code on its own fiber. The scheduler owns
// the tasks of a run and keeps them after it ends, for :tasks, the trace and the code tree.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runtime/fiber.hpp"

namespace arplan::plans {

enum class TaskStatus : uint8_t { Created, Running, Suspended, Succeeded, Failed, Evaporated };

const char* status_name(TaskStatus s);  // "created", "running", ...
inline bool has_ended(TaskStatus s) { return s >= TaskStatus::Succeeded; }

using TimerKey = std::pair<double, uint64_t>;  // wake-up time, then order of arming

struct Task {
  uint32_t id = 0;
  Task* parent = nullptr;
  std::vector<Task*> children;
  Value name;           // its path element, e.g. (goal (achieve (entity-picked-up cup-1)))
  Value path;           // its path: its name, then its parent's path
  Value thunk;          // the function it runs
  Value code;           // the form it was made from: its entry in the code tree
  Value replaced_code;  // when a code-tree replacement runs instead: the code it replaced
  Value result;         // when succeeded
  Value error;          // the condition, when failed
  TaskStatus status = TaskStatus::Created;
  bool evaporating = false;  // asked to evaporate and not ended yet
  bool unwinding = false;    // Fiber::Unwind has been thrown into it
  bool queued = false;       // in the ready queue
  bool timer_armed = false;
  TimerKey timer{};
  double created_at = 0, started_at = -1, ended_at = -1;
  std::map<std::string, int> child_names;  // how often each child name was used, for paths
  std::vector<Task*> ended_children;       // in the order they ended, since the current join began
  Value object;                    // the Lisp task object standing for it (with-tags), or nil
  bool suspend_requested = false;  // suspend at the next suspension point, until woken up
  Value suspend_reason;            // the reason given to suspend, or nil
  std::unique_ptr<Fiber> fiber;
};

}  // namespace arplan::plans
