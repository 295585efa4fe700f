// Hash tables: the four tests, two-valued gethash, insertion-ordered maphash that survives
// removal and collection inside the callback, and hole compaction.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using HashTablesTest = LispTest;

TEST_F(HashTablesTest, GetPutRemove) {
  EXPECT_EQ(ev("(let ((h (make-hash-table))) (setf (gethash 'a h) 1)"
               " (list (gethash 'a h) (gethash 'b h) (gethash 'b h 'none) (hash-table-count h)))"),
            "(1 nil none 1)");
  EXPECT_EQ(ev("(let ((h (make-hash-table))) (%puthash 'k h nil)"
               " (multiple-value-list (gethash 'k h)))"),
            "(nil t)");
  EXPECT_EQ(ev("(multiple-value-list (gethash 'k (make-hash-table)))"), "(nil nil)");
  EXPECT_EQ(ev("(let ((h (make-hash-table))) (setf (gethash 1 h) 2)"
               " (list (remhash 1 h) (remhash 1 h) (hash-table-count h)))"),
            "(t nil 0)");
  EXPECT_EQ(ev("(let ((h (make-hash-table))) (setf (gethash 1 h) 2) (clrhash h)"
               " (hash-table-count h))"),
            "0");
  EXPECT_EQ(error_type("(gethash 1 '(1))"), "type-error");
}

TEST_F(HashTablesTest, Tests) {
  EXPECT_EQ(ev("(let ((h (make-hash-table))) (setf (gethash \"a\" h) 1) (gethash \"a\" h))"),
            "nil");
  EXPECT_EQ(
      ev("(let ((h (make-hash-table :test #'equal))) (setf (gethash \"a\" h) 1)"
         " (setf (gethash '(1 (2)) h) 2) (list (gethash \"a\" h) (gethash (list 1 (list 2)) h)))"),
      "(1 2)");
  EXPECT_EQ(ev("(let ((h (make-hash-table :test 'equalp))) (setf (gethash \"Ab\" h) 1)"
               " (setf (gethash 1 h) 'one) (list (gethash \"aB\" h) (gethash 1.0 h)))"),
            "(1 one)");
  EXPECT_EQ(
      ev("(let ((h (make-hash-table :test 'eql))) (setf (gethash 1.5 h) 'x) (gethash 1.5 h))"),
      "x");
  EXPECT_EQ(ev("(list (hash-table-test (make-hash-table)) (hash-table-test (make-hash-table :test "
               "#'eq)))"),
            "(eql eq)");
  EXPECT_EQ(error_type("(make-hash-table :test #'car)"), "type-error");
  EXPECT_EQ(ev("(list (hash-table-p (make-hash-table)) (hash-table-p nil))"), "(t nil)");
}

TEST_F(HashTablesTest, MaphashFollowsInsertionOrder) {
  EXPECT_EQ(ev("(let ((h (make-hash-table)) (r nil))"
               " (dolist (k '(c a b)) (setf (gethash k h) (symbol-name k)))"
               " (maphash (lambda (k v) (push (list k v) r)) h) (reverse r))"),
            "((c \"c\") (a \"a\") (b \"b\"))");
}

TEST_F(HashTablesTest, MaphashSurvivesRemovalAndCollection) {
  EXPECT_EQ(ev("(let ((h (make-hash-table :test #'equal)) (r nil))"
               " (dotimes (i 10) (setf (gethash (format nil \"k~a\" i) h) (list i)))"
               " (maphash (lambda (k v) (remhash k h) (gc) (push (list k (car v)) r)) h)"
               " (list (length r) (hash-table-count h) (car r)))"),
            "(10 0 (\"k9\" 9))");
}

TEST_F(HashTablesTest, HolesAreCompactedAndLookupsStayRight) {
  EXPECT_EQ(
      ev("(let ((h (make-hash-table)))"
         " (dotimes (i 1000) (setf (gethash i h) i))"
         " (dotimes (i 990) (remhash i h))"
         " (dotimes (i 100) (setf (gethash (+ 5000 i) h) i))"
         " (let ((keys nil)) (maphash (lambda (k v) (push k keys)) h)"
         "   (list (hash-table-count h) (gethash 995 h) (gethash 5050 h) (car (last keys)))))"),
      "(110 995 50 990)");
}

TEST_F(HashTablesTest, DeepKeysHashWithoutRecursion) {
  EXPECT_EQ(ev("(let ((a nil) (b nil) (h (make-hash-table :test #'equal)))"
               " (dotimes (i 100000) (setq a (list a)) (setq b (list b)))"
               " (setf (gethash a h) 'deep) (gethash b h))"),
            "deep");
}

}  // namespace
}  // namespace arplan
