// The collector: memory stays flat under churn, reachable data survives, and handles root.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "embedding/interpreter.hpp"

namespace arplan {
namespace {

size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

TEST(Gc, ShortLivedConsesRunInFlatMemory) {
  Interpreter lisp;
  lisp.eval("(defun churn (n) (let ((x nil)) (dotimes (i n) (setq x (cons i i))) (car x)))");
  lisp.eval("(churn 2000000)");
  size_t before = resident_bytes();
  size_t collections_before = lisp.runtime().heap().collections();
  EXPECT_EQ(lisp.print(lisp.eval("(churn 30000000)")), "29999999");
  size_t after = resident_bytes();
  EXPECT_GT(lisp.runtime().heap().collections(), collections_before + 10);
  // 30 million conses are 720 MB; flat means the process grew by almost nothing.
  EXPECT_LT(after, before + (size_t{16} << 20)) << "grew from " << before << " to " << after;
}

TEST(Gc, ReachableStructureSurvivesCollections) {
  Interpreter lisp;
  lisp.eval("(defvar *keep* nil)");
  lisp.eval("(dotimes (i 100000) (push (list i (format nil \"~a\" i)) *keep*))");
  lisp.eval("(dotimes (i 3000000) (list i i))");  // force several collections
  EXPECT_EQ(lisp.print(lisp.eval("(length *keep*)")), "100000");
  EXPECT_EQ(lisp.print(lisp.eval("(car (last *keep*))")), "(0 \"0\")");
  EXPECT_EQ(lisp.print(lisp.eval("(reduce #'+ (mapcar #'car *keep*))")), "4999950000");
}

TEST(Gc, HandlesKeepValuesAlive) {
  Interpreter lisp;
  Handle kept = lisp.eval("(list \"alpha\" (vector 1 2 3))");
  lisp.eval("(dotimes (i 3000000) (cons i i))");
  lisp.eval("(gc)");
  EXPECT_EQ(lisp.print(kept), "(\"alpha\" #(1 2 3))");
}

TEST(Gc, ClosuresAndTheirEnvironmentsAreCollectedWhenUnreachable) {
  Interpreter lisp;
  lisp.eval("(defun make-adder (k) (lambda (x) (+ x k)))");
  lisp.eval("(gc)");
  size_t baseline = lisp.runtime().heap().live_bytes();
  lisp.eval("(dotimes (i 1000000) (funcall (make-adder i) 1))");
  lisp.eval("(gc)");
  EXPECT_LT(lisp.runtime().heap().live_bytes(), baseline + (size_t{1} << 20));
}

}  // namespace
}  // namespace arplan
