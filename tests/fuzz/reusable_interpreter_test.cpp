// A reused interpreter, reset after an input, runs the next input as a fresh one would: for
// each input A that defines or changes something, a probe B printed after A and a reset must
// print what B prints in a fresh interpreter (fuzz/reusable_interpreter.hpp).
#include "fuzz/reusable_interpreter.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fuzz/plan_layers.hpp"
#include "fuzz/sandboxed_interpreter.hpp"

namespace {

using arplan::Interpreter;
using arplan::fuzz::ReusableInterpreter;

std::string run(Interpreter& lisp, const std::string& code) {
  try {
    return lisp.print(lisp.eval(code, "<test>"));
  } catch (const arplan::Error& e) {
    return std::string("error: ") + e.condition_type();
  }
}

// Each probe reads what the inputs below change.
const char* const kProbe = R"lisp(
(list (boundp '*counter*) (fboundp 'helper) (car '(1 2)) (mapcar #'1+ '(1 2))
      (symbol-plist 'car) (get 'point 'colour) (boundp 'point-x) (fboundp 'make-point)
      (macro-function 'swap) (gensym) (symbol-name (gensym "G"))
      (handler-case (error 'my-error) (error (e) (type-of e)))
      (let ((x 1)) (declare (special *dyn*)) (boundp '*dyn*)))
)lisp";

const std::vector<std::string> kInputs = {
    "(defvar *counter* 0) (incf *counter*) (defun helper (x) x)",
    "(defun car (x) 'redefined) (setf (symbol-function 'mapcar) (lambda (&rest r) r))",
    "(setf (get 'car 'colour) 'red) (setf (get 'point 'colour) 'blue)",
    "(defstruct point x y) (make-point :x 1)",
    "(defmacro swap (a b) `(list ,b ,a)) (swap 1 2)",
    "(gensym) (gensym) (gensym \"G\")",
    "(defparameter *dyn* 3) (defvar *more* (list 1 2 3)) (setf (car *more*) 9)",
    "(define-condition my-error (error) ()) (error 'my-error)",
    "(setf car 5) (setq nil-like t) (makunbound '*counter*)",
};

TEST(ReusableInterpreter, AProbeAfterEachInputPrintsAsInAFreshInterpreter) {
  Interpreter fresh(arplan::fuzz::sandboxed_options());
  const std::string expected = run(fresh, kProbe);
  ReusableInterpreter reused(arplan::fuzz::sandboxed_options(), {});
  for (const std::string& input : kInputs) {
    run(reused.prepare(input), input);
    reused.reset();
    EXPECT_EQ(run(reused.prepare(kProbe), kProbe), expected) << "after: " << input;
    reused.reset();
  }
}

TEST(ReusableInterpreter, ADestructiveChangeToAListOfTheSetupIsUndone) {
  auto layers = arplan::fuzz::plan_layers("");
  Interpreter fresh(arplan::fuzz::sandboxed_options());
  layers.setup(fresh);
  const char* probe = "(list *task-argument-operators* *top-level-plans* (length (task-tree)))";
  const std::string expected = run(fresh, probe);
  ReusableInterpreter reused(arplan::fuzz::sandboxed_options(), arplan::fuzz::plan_layers(""));
  for (std::string input :
       {"(setf (car *task-argument-operators*) 'gone)",
        "(nconc *task-argument-operators* (list 'more))", "(def-top-level-plan p () 1) (p)",
        "(top-level (par (wait-duration 1) (pursue 1 (wait-duration 2))))"}) {
    run(reused.prepare(input), input);
    reused.reset();
    EXPECT_EQ(run(reused.prepare(probe), probe), expected) << "after: " << input;
    reused.reset();
  }
}

TEST(ReusableInterpreter, AChangedFactGroupMakesTheInterpreterAgain) {
  ReusableInterpreter reused(arplan::fuzz::sandboxed_options(), arplan::fuzz::plan_layers(""));
  const char* probe = "(lazy-car (prolog '(likes ?x ?y)))";
  Interpreter& before = reused.prepare(probe);
  const std::string expected = run(before, probe);
  reused.reset();
  EXPECT_EQ(reused.rebuilds(), 1u);
  const std::string facts = "(def-fact-group likes () (<- (likes mary wine)))";
  run(reused.prepare(facts), facts);
  reused.reset();
  EXPECT_EQ(reused.rebuilds(), 2u);
  EXPECT_EQ(run(reused.prepare(probe), probe), expected);
}

TEST(ReusableInterpreter, ANewConditionTypeMakesTheInterpreterAgainOnlyForAnInputThatUsesIt) {
  ReusableInterpreter reused(arplan::fuzz::sandboxed_options(), {});
  const std::string definition = "(define-condition my-error (error) ())";
  run(reused.prepare(definition), definition);
  reused.reset();
  EXPECT_EQ(reused.rebuilds(), 1u);
  reused.prepare("(+ 1 2)");
  EXPECT_EQ(reused.rebuilds(), 1u);
  reused.prepare("(define-condition my-error (error) ()) (error 'my-error)");
  EXPECT_EQ(reused.rebuilds(), 1u);
  Interpreter& lisp = reused.prepare("(error 'my-error)");
  EXPECT_EQ(reused.rebuilds(), 2u);
  Interpreter fresh(arplan::fuzz::sandboxed_options());
  const char* probe = "(handler-case (error 'my-error) (error (e) (type-of e)))";
  EXPECT_EQ(run(lisp, probe), run(fresh, probe));
}

}  // namespace
