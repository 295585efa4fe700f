// The plan layer's entry point for hosts: installs tasks, fluents, failures, designators,
// goals and the trace predicates into a runtime that already has the Prolog engine.
//
//   arplan::Interpreter lisp;
//   arplan::install_prolog(lisp.runtime());
//   arplan::install_plans(lisp.runtime());
#pragma once

#include "runtime/runtime.hpp"

namespace arplan {

void install_plans(Runtime& rt);

}  // namespace arplan
