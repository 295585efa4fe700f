// The plan layer's native parts, installed by install_plans (plans.cpp) before its Lisp files.
#pragma once

#include "runtime/runtime.hpp"

namespace arplan::plans {

void install_task_natives(Runtime& rt);
void install_fluent_natives(Runtime& rt);
void install_task_object_natives(Runtime& rt);

}  // namespace arplan::plans
