// The interactive REPL: line editing and history (libedit), multi-line input until the form is
// complete, Tab completion of symbols, :commands, and Ctrl-C interrupting a running evaluation.
#pragma once

#include "embedding/interpreter.hpp"

namespace arplan::cli {

int run_repl(Interpreter& lisp);

}  // namespace arplan::cli
