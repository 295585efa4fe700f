// A fresh interpreter with the Prolog engine per test, and helpers that run queries and
// return their answers printed, or the message of the error they signal.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <string_view>

#include "embedding/interpreter.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan {

class PrologTest : public ::testing::Test {
 protected:
  PrologTest() : lisp(options()) { install_prolog(lisp.runtime()); }
  Interpreter::Options options() {
    Interpreter::Options o;
    o.output = &out;
    o.errors = &err;
    return o;
  }

  // The value of the last form, printed readably.
  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }
  // Every answer of a query, as (force-ll (prolog 'QUERY)) prints it.
  std::string all(std::string_view query) {
    return ev("(force-ll (prolog '" + std::string(query) + "))");
  }
  // The answers' values of one variable, e.g. "(1 2 3)".
  std::string values(std::string_view var, std::string_view query) {
    return ev("(mapcar (lambda (b) (cdr (assoc '" + std::string(var) + " b))) (force-ll (prolog '" +
              std::string(query) + ")))");
  }
  bool proves(std::string_view query) {
    return ev("(prolog '" + std::string(query) + ")") != "nil";
  }
  std::string error_message(std::string_view code) {
    try {
      lisp.eval(code);
    } catch (const Error& e) {
      return e.condition_type() + ": " + e.message();
    }
    return "no error";
  }
  std::string query_error(std::string_view query) {
    return error_message("(force-ll (prolog '" + std::string(query) + "))");
  }

  std::ostringstream out, err;
  Interpreter lisp;
};

}  // namespace arplan
