// A fresh interpreter per test, with helpers that evaluate code and return what it printed
// as, or the type of the condition it signalled.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <string_view>

#include "embedding/interpreter.hpp"

namespace arplan {

class LispTest : public ::testing::Test {
 protected:
  LispTest() : lisp(options()) {}
  Interpreter::Options options() {
    Interpreter::Options o;
    o.output = &out;
    o.errors = &err;
    return o;
  }

  // The value of the last form, printed readably.
  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }
  // The condition type the code signals, or "no error".
  std::string error_type(std::string_view code) {
    try {
      lisp.eval(code);
    } catch (const Error& e) {
      return e.condition_type();
    }
    return "no error";
  }
  std::string error_message(std::string_view code) {
    try {
      lisp.eval(code);
    } catch (const Error& e) {
      return e.message();
    }
    return "no error";
  }

  std::ostringstream out, err;
  Interpreter lisp;
};

}  // namespace arplan
