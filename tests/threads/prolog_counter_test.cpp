// The Prolog engine's inference counter is process state that every interpreter bumps on every
// predicate call: it is counted per thread, so that interpreters on other threads neither race
// on it nor change what one thread measures.
#include <gtest/gtest.h>

#include <thread>

#include "embedding/interpreter.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan {
namespace {

int64_t inferences(Interpreter& lisp) { return lisp.to_integer(lisp.eval("(prolog-inferences)")); }

TEST(PrologInferences, AQueryOnAnotherThreadDoesNotCountOnThisOne) {
  Interpreter here;
  install_prolog(here.runtime());
  const int64_t before = inferences(here);
  int64_t counted_there = 0;
  std::thread there([&] {
    Interpreter lisp;
    install_prolog(lisp.runtime());
    const int64_t start = inferences(lisp);
    lisp.eval("(force-ll (prolog '(and (between 1 1000 ?i) (lisp-pred integerp ?i))))");
    counted_there = inferences(lisp) - start;
  });
  there.join();
  EXPECT_GE(counted_there, 1000);
  EXPECT_EQ(inferences(here), before);
  here.eval("(force-ll (prolog '(between 1 10 ?i)))");
  EXPECT_GT(inferences(here), before);
}

}  // namespace
}  // namespace arplan
