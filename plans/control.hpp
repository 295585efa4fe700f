// The control forms' common core: run child tasks under one of CRAM's combinators and decide
// the parent's outcome from theirs.
#pragma once

#include <vector>

#include "plans/task.hpp"
#include "runtime/runtime.hpp"

namespace arplan::plans {

enum class ChildMode {
  Seq,         // one after another; the first failure fails the parent
  Par,         // all at once; the first failure evaporates the rest and fails the parent
  Pursue,      // all at once; the first to end (succeeding or failing) decides, the rest evaporate
  TryAll,      // all at once; the first success decides; all failing is a composite failure
  TryInOrder,  // one after another until one succeeds; all failing is a composite failure
};

struct ChildSpec {
  Value name;    // its path element
  Value thunk;   // what it runs
  Value code;    // the form, for the code tree
  Value object;  // the task object standing for it (a with-tags tag), or nil
};

// Signals a failed task's failure as those outside it see it: plan failures cross task
// boundaries as they are; any other Lisp error becomes a task-error (a plan failure) that
// keeps it and names the failed task.
[[noreturn]] void signal_failure_of(Ctx& cx, Task* task);

// The failure of a run's root as the caller of the top-level plan sees it: as in CRAM, a plan
// failure as it is, and a Lisp error as the original error, also when it reached the root
// from a child as a task-error.
[[noreturn]] void signal_top_level_failure(Ctx& cx, Task* root);

// Runs `children` as sub-tasks of the current task and returns the parent's value: the last
// child's (Seq), the list of all children's (Par), or the deciding child's (the others).
// A child with a task object starts once the object's ordering constraints hold. No child
// outlives the call, whatever ends it.
Value run_children(Ctx& cx, ChildMode mode, const std::vector<ChildSpec>& children);

}  // namespace arplan::plans
