// The Prolog engine's entry point for hosts: installs (prolog ...), the lazy-list functions,
// def-fact-group and the builtin predicates into a runtime. C++ predicates are registered
// through reasoning/prolog/native_predicates.hpp.
#pragma once

#include "reasoning/prolog/native_predicates.hpp"
#include "runtime/runtime.hpp"

namespace arplan {

// Call once per runtime, after construction: `arplan::install_prolog(lisp.runtime());`.
void install_prolog(Runtime& rt);

}  // namespace arplan
