// A host's native that calls back into the embedding API (call, print, eval) while it runs
// inside a plan task: the call runs on the task's own context and stack, so it works as it does
// at top level, and a Lisp error in it comes back to the native as arplan::Error.
#include <gtest/gtest.h>

#include <string>

#include "embedding/interpreter.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::plans {
namespace {

class HostCallbackTest : public ::testing::Test {
 protected:
  HostCallbackTest() {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    lisp.define_native(
        "describe-length",
        [](Interpreter& in, const Args& a) {
          const Handle n = in.call("length", {a[0]});
          return in.string(in.print(a[0]) + " has " + in.print(n) + " elements");
        },
        1, "Describes a list through the embedding API.");
    lisp.define_native(
        "host-eval",
        [](Interpreter& in, const Args& a) {
          try {
            return in.eval(in.to_string(a[0]));
          } catch (const Error& e) {
            return in.string("caught: " + e.message());
          }
        },
        1, "Evaluates its text through the embedding API, reporting an error as a string.");
  }
  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }
  Interpreter lisp;
};

TEST_F(HostCallbackTest, TheEmbeddingApiWorksFromANativeInsideATask) {
  EXPECT_EQ(ev("(top-level (par (describe-length '(a b c)) (describe-length '(1))))"),
            "(\"(a b c) has 3 elements\" \"(1) has 1 elements\")");
  EXPECT_EQ(ev("(top-level (seq (wait-duration 1) (describe-length '(a b c))))"),
            "\"(a b c) has 3 elements\"");
}

TEST_F(HostCallbackTest, ALispErrorInTheCallbackComesBackToTheNative) {
  EXPECT_EQ(ev("(top-level (seq (host-eval \"(car 5)\")))"),
            "\"caught: type error: expected a list, got 5\"");
  EXPECT_EQ(ev("(top-level (seq (wait-duration 1) (host-eval \"(+ 1 2)\")))"), "3");
}

TEST_F(HostCallbackTest, AtTopLevelToo) {
  EXPECT_EQ(ev("(describe-length '(x y))"), "\"(x y) has 2 elements\"");
}

}  // namespace
}  // namespace arplan::plans
