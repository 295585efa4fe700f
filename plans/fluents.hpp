// The part of fluents the plan layer's C++ uses itself: task objects keep their status in a
// fluent, and a task waits for its ordering constraints (fluents) before it starts.
#pragma once

#include "runtime/runtime.hpp"

namespace arplan::plans {

// A leaf fluent named `name` (a symbol or nil) holding `value`, not traced.
Value make_leaf_fluent(Ctx& cx, Value name, Value value);
// Changes a leaf fluent's value and wakes its waiters, as (setf (value f) v) does.
void set_fluent_value(Ctx& cx, Value fluent, Value value);
// From a task: waits until `fluent`'s value is non-nil and returns it.
Value wait_until_true(Ctx& cx, Value fluent);

}  // namespace arplan::plans
