// The embedding API: evaluation, natives with state, calls into Lisp, conversions, and errors
// that carry the Lisp message, position and backtrace.
#include <gtest/gtest.h>

#include <sstream>

#include "embedding/interpreter.hpp"

namespace arplan {
namespace {

TEST(Embedding, EvalReturnsTheLastValue) {
  Interpreter lisp;
  EXPECT_EQ(lisp.to_integer(lisp.eval("(+ 1 2) (* 6 7)")), 42);
}

TEST(Embedding, NativesSeeTheirArgumentsAndKeepHostState) {
  Interpreter lisp;
  int calls = 0;
  lisp.define_native(
      "host-add",
      [&calls](Interpreter& in, const Args& a) {
        ++calls;
        return in.integer(in.to_integer(a[0]) + in.to_integer(a[1]));
      },
      2, "Adds two integers on the host side.");
  EXPECT_EQ(lisp.to_integer(lisp.eval("(host-add 40 2)")), 42);
  EXPECT_EQ(lisp.to_integer(lisp.eval("(reduce #'host-add '(1 2 3 4))")), 10);
  EXPECT_EQ(calls, 4);
}

TEST(Embedding, NativeArityIsChecked) {
  Interpreter lisp;
  lisp.define_native(
      "one-arg", [](Interpreter& in, const Args&) { return in.nil(); }, 1, "Takes one argument.");
  try {
    lisp.eval("(one-arg 1 2)", "host.rpl");
    FAIL() << "expected an arity error";
  } catch (const Error& e) {
    EXPECT_EQ(e.condition_type(), "program-error");
    EXPECT_NE(e.message().find("wrong number of arguments to one-arg"), std::string::npos);
  }
}

TEST(Embedding, HostConversionErrorsBecomeLispErrors) {
  Interpreter lisp;
  lisp.define_native(
      "needs-int", [](Interpreter& in, const Args& a) { return in.integer(in.to_integer(a[0])); },
      1, "Wants an integer.");
  EXPECT_EQ(lisp.print(lisp.eval("(handler-case (needs-int \"x\") (error () :caught))")),
            ":caught");
}

TEST(Embedding, CallsLispFunctionsByNameAndByHandle) {
  Interpreter lisp;
  lisp.eval("(defun greet (name) (format nil \"hello, ~a\" name))");
  EXPECT_EQ(lisp.to_string(lisp.call("greet", {lisp.string("robot")})), "hello, robot");
  Handle square = lisp.eval("(lambda (x) (* x x))");
  EXPECT_EQ(lisp.to_integer(lisp.call(square, {lisp.integer(9)})), 81);
}

TEST(Embedding, ErrorsCarryPositionMessageAndBacktrace) {
  Interpreter lisp;
  lisp.eval("(defun inner (x) (car x))\n(defun outer (x) (inner x))", "plan.rpl");
  try {
    lisp.eval("\n  (outer 5)", "call.rpl");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.condition_type(), "type-error");
    EXPECT_EQ(
        std::string(e.what()).rfind("plan.rpl:1:18: error: type error: expected a list, got 5", 0),
        0u)
        << e.what();
    ASSERT_GE(e.backtrace().size(), 3u);
    EXPECT_EQ(e.backtrace()[0], "car (plan.rpl:1:18)");
    EXPECT_EQ(e.backtrace()[1], "inner (plan.rpl:2:18)");
    EXPECT_EQ(e.backtrace()[2], "outer (call.rpl:2:3)");
  }
}

TEST(Embedding, UnboundVariableAndUndefinedFunctionAreNamed) {
  Interpreter lisp;
  try {
    lisp.eval("(+ 1 nowhere)", "u.rpl");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("u.rpl:1:1: error: unbound variable: nowhere", 0), 0u)
        << e.what();
  }
  try {
    lisp.eval("(frobnicate 1)", "f.rpl");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.rpl:1:1: error: undefined function: frobnicate", 0),
              0u)
        << e.what();
  }
}

TEST(Embedding, OutputGoesToTheConfiguredStream) {
  std::ostringstream out;
  Interpreter::Options options;
  options.output = &out;
  Interpreter lisp(options);
  lisp.eval("(format t \"~a-~a~%\" 1 2) (princ \"x\")");
  EXPECT_EQ(out.str(), "1-2\nx");
}

TEST(Embedding, SandboxForbidsLoad) {
  Interpreter::Options options;
  options.sandboxed = true;
  Interpreter lisp(options);
  EXPECT_EQ(lisp.print(lisp.eval("(handler-case (load \"/etc/passwd\") (file-error () :denied))")),
            ":denied");
}

TEST(Embedding, ANativeDeclaredToTouchFilesRunsOnlyOutsideTheSandbox) {
  for (bool sandboxed : {false, true}) {
    Interpreter::Options options;
    options.sandboxed = sandboxed;
    Interpreter lisp(options);
    int runs = 0;
    lisp.define_native(
        "read-map",
        [&runs](Interpreter& in, const Args&) {
          ++runs;
          return in.symbol("t");
        },
        1, "Reads a map file.", NativeAccess::FileSystem);
    EXPECT_EQ(lisp.print(lisp.eval("(%file-system-natives)")), "(load read-map)");
    if (!sandboxed) {
      EXPECT_EQ(lisp.print(lisp.eval("(read-map \"kitchen.map\")")), "t");
      EXPECT_EQ(runs, 1);
      continue;
    }
    try {
      lisp.eval("(read-map \"kitchen.map\")", "host.rpl");
      ADD_FAILURE() << "read-map ran in the sandbox";
    } catch (const Error& e) {
      EXPECT_EQ(e.condition_type(), "file-error");
      EXPECT_EQ(e.message(), "read-map: file access is disabled in the sandbox");
      EXPECT_EQ(std::string(e.what()).rfind("host.rpl:1:1: ", 0), 0u) << e.what();
    }
    EXPECT_EQ(runs, 0);
  }
}

TEST(Embedding, CompletionListsDefinedSymbols) {
  Interpreter lisp;
  lisp.eval("(defun pick-up-cup () t)");
  auto matches = lisp.complete("pick-u");
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0], "pick-up-cup");
  EXPECT_TRUE(lisp.incomplete("(defun f (x)\n  (+ x"));
  EXPECT_FALSE(lisp.incomplete("(defun f (x) x)"));
}

}  // namespace
}  // namespace arplan
