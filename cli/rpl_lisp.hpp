// What every interpreter the rpl program makes can call: Prolog, the plan layer and rpl's own
// natives (use-world). One function, so that tests/sandbox probes exactly the natives rpl runs.
#pragma once

#include "embedding/interpreter.hpp"

namespace arplan::cli {

void install_rpl_lisp(Interpreter& lisp);

// (use-world FILE &optional (SEED 1)) for the REPL and scripts: later top-level plans are
// projected in the world of FILE. It declares file access, so the sandbox refuses it.
void define_use_world(Interpreter& lisp);

}  // namespace arplan::cli
