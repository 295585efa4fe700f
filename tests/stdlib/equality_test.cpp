// eq, eql, equal and equalp, including structures too deep for the C stack.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using EqualityTest = LispTest;

TEST_F(EqualityTest, Eql) {
  EXPECT_EQ(ev("(list (eq 'a 'a) (eq 1 1) (eql 1.5 1.5) (eq \"a\" \"a\") (eql 1 1.0)"
               " (eql #\\a #\\a) (eql 0.0 -0.0))"),
            "(t t t nil nil t nil)");
}

TEST_F(EqualityTest, Equal) {
  EXPECT_EQ(ev("(list (equal '(1 (2 \"x\")) (list 1 (list 2 \"x\"))) (equal \"a\" \"A\")"
               " (equal #(1) #(1)) (equal 1 1.0) (equal '(1 . 2) '(1 . 2)))"),
            "(t nil nil nil t)");
}

TEST_F(EqualityTest, Equalp) {
  EXPECT_EQ(ev("(list (equalp \"Ab\" \"aB\") (equalp 1 1.0) (equalp #(1 \"x\") (vector 1.0 \"X\"))"
               " (equalp #\\a #\\A) (equalp \"ab\" #(#\\a #\\b)) (equalp '(1) '(2)))"),
            "(t t t t t nil)");
  EXPECT_EQ(ev("(let ((a (make-hash-table)) (b (make-hash-table)))"
               " (setf (gethash 1 a) \"x\") (setf (gethash 1 b) \"X\") (equalp a b))"),
            "t");
}

TEST_F(EqualityTest, DeepStructuresCompareWithoutOverflow) {
  EXPECT_EQ(ev("(let ((a nil) (b nil)) (dotimes (i 1000000) (setq a (list a)) (setq b (list b)))"
               " (list (equal a b) (equalp a b) (equal a (list b))))"),
            "(t t nil)");
}

}  // namespace
}  // namespace arplan
