// The evaluator's entry points for natives and hosts. Forms are analysed once into a tree of
// pre-resolved nodes (analyzer.cpp, nodes.hpp) and then run; nothing walks raw s-expressions
// at run time.
#pragma once

#include <string_view>

#include "runtime/runtime.hpp"

namespace arplan {

// Analyses and runs one form. Safe point.
Value eval_form(Ctx& cx, Value form);
// Reads and evaluates all forms of `text`; returns the last value. `file` names the source in
// error messages.
Value eval_source(Ctx& cx, std::string_view text, std::string_view file);
// The same for Lisp compiled into the program: `file` names a library's source (see
// LispLibraries), so an error raised inside it is reported at the user's form that called it.
// A deferred library's loader calls it to load the library's sources.
Value eval_library_source(Ctx& cx, std::string_view text, std::string_view file);
// Loads a file of Lisp source; signals file-error if it cannot be read.
Value load_file(Ctx& cx, const std::string& path);
// One step of macro expansion; *expanded tells whether anything happened.
Value macroexpand_1(Ctx& cx, Value form, bool* expanded);

// Installs the special forms' symbols and the evaluator's own natives (funcall, apply, eval,
// values, error, ...). Runtime's constructor calls it.
void install_evaluator(Runtime& rt);

}  // namespace arplan
