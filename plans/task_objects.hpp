// Task objects: the Lisp view of a task, as CRAM's plans hold them. with-tags binds one per
// tag before the tag's task exists, so partial-order can constrain it and other tasks can
// suspend and wake it up. An object names its task by run and id, never by pointer, so one
// kept past its run is harmless.
#pragma once

#include <vector>

#include "plans/task.hpp"
#include "runtime/runtime.hpp"

namespace arplan::plans {

// Makes `object` stand for t (of run `run`), its status fluent :created again.
void bind_task_object(Ctx& cx, Value object, uint64_t run, Task* t);
// Shows a status change of the task in its object's status fluent.
void show_task_status(Ctx& cx, Value object, TaskStatus s);
// The fluents that must all be true before the object's task starts (partial-order).
const std::vector<Value>& task_object_constraints(Value object);

}  // namespace arplan::plans
