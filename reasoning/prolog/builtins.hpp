// The deterministic builtin predicates (C++ functions over store terms) and the helpers they
// share. Nondeterministic library predicates (member, append, ...) are Prolog clauses in
// prolog.lisp, and between is a native predicate.
#pragma once

#include <string>
#include <vector>

#include "reasoning/prolog/machine.hpp"

namespace arplan::prolog {

void install_builtins(Database& db);
void install_arithmetic(Database& db);
void install_native_library(Database& db);  // between

// Errors that name the goal being run: "Prolog goal (< foo 3): expected a number, got foo".
[[noreturn]] void goal_error(Machine& m, Symbol* type, const std::string& what);
// The elements of a proper list; false for a partial or improper one.
bool list_elements(Machine& m, Cell list, std::vector<Cell>* out);
Cell make_list(Machine& m, const std::vector<Cell>& items);
// A number (fixnum or float Value) from an arithmetic expression: numbers, and (op args...)
// where op is + - * / or any Lisp function of numbers.
Value evaluate(Machine& m, Cell expr);

}  // namespace arplan::prolog
