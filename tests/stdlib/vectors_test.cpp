// Vectors: make-array options, fill pointers and the push/pop protocol, bounds errors, and
// strings as character arrays.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using VectorsTest = LispTest;

TEST_F(VectorsTest, Construction) {
  EXPECT_EQ(ev("(vector 1 'a \"s\")"), "#(1 a \"s\")");
  EXPECT_EQ(ev("(make-array 3)"), "#(nil nil nil)");
  EXPECT_EQ(ev("(make-array '(2) :initial-element 0)"), "#(0 0)");
  EXPECT_EQ(ev("(make-array 3 :initial-contents '(a b c))"), "#(a b c)");
  EXPECT_EQ(ev("(make-array 2 :element-type 'character :initial-element #\\x)"), "\"xx\"");
  EXPECT_EQ(error_type("(make-array 2 :initial-contents '(1))"), "type-error");
  EXPECT_EQ(error_type("(make-array '(2 2))"), "type-error");
  EXPECT_EQ(error_type("(make-array -1)"), "type-error");
}

TEST_F(VectorsTest, ArefAndBounds) {
  EXPECT_EQ(ev("(let ((v (vector 1 2 3))) (setf (aref v 1) 'x) (list (aref v 1) (svref v 2)))"),
            "(x 3)");
  EXPECT_EQ(ev("(aref \"abc\" 0)"), "#\\a");
  EXPECT_EQ(error_type("(aref (vector 1) 1)"), "type-error");
  EXPECT_EQ(error_type("(aref '(1) 0)"), "type-error");
  EXPECT_EQ(error_type("(%aset (vector 1) 5 0)"), "type-error");
}

TEST_F(VectorsTest, FillPointers) {
  EXPECT_EQ(ev("(let ((v (make-array 2 :fill-pointer 0)))"
               " (list (vector-push 'a v) (vector-push 'b v) (vector-push 'c v) v (fill-pointer v)"
               "   (array-dimension v 0)))"),
            "(0 1 nil #(a b) 2 2)");
  EXPECT_EQ(ev("(let ((v (make-array 0 :adjustable t :fill-pointer 0)))"
               " (dotimes (i 100) (vector-push-extend i v)) (list (length v) (aref v 99)))"),
            "(100 99)");
  EXPECT_EQ(ev("(let ((v (vector 1 2))) (list (vector-pop v) v))"), "(2 #(1))");
  EXPECT_EQ(error_type("(vector-pop (vector))"), "error");
  EXPECT_EQ(ev("(let ((v (make-array 5 :fill-pointer 2))) (%set-fill-pointer v 4) (length v))"),
            "4");
  EXPECT_EQ(error_type("(%set-fill-pointer (make-array 2 :fill-pointer 0) 3)"), "type-error");
  EXPECT_EQ(ev("(let ((s (make-array 0 :element-type 'character :fill-pointer 0 :adjustable t)))"
               " (vector-push-extend #\\h s) (vector-push-extend #\\i s) s)"),
            "\"hi\"");
}

TEST_F(VectorsTest, Predicates) {
  EXPECT_EQ(ev("(list (vectorp #(1)) (vectorp \"s\") (vectorp '(1)) (arrayp \"s\")"
               " (simple-vector-p \"s\"))"),
            "(t t nil t nil)");
  EXPECT_EQ(ev("(array-dimensions (make-array 4))"), "(4)");
  EXPECT_EQ(ev("(let ((v (vector 1 2))) (adjust-array v 4 :initial-element 0))"), "#(1 2 0 0)");
}

}  // namespace
}  // namespace arplan
