// List natives: accessors and their errors, construction and sharing, the map family over
// several lists, association lists, sets and trees, and safety when callbacks collect garbage.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using ListsTest = LispTest;

TEST_F(ListsTest, Accessors) {
  EXPECT_EQ(ev("(list (car nil) (cdr nil) (car '(1 2)) (cdr '(1 2)))"), "(nil nil 1 (2))");
  EXPECT_EQ(ev("(list (cadr '(1 2 3)) (cddr '(1 2 3)) (caddr '(1 2 3)) (caar '((1) 2)))"),
            "(2 (3) 3 1)");
  EXPECT_EQ(
      ev("(list (first '(1 2)) (second '(1 2)) (third '(1 2)) (tenth '(1 2 3 4 5 6 7 8 9 10)))"),
      "(1 2 nil 10)");
  EXPECT_EQ(ev("(list (nth 0 '(a b)) (nth 5 '(a b)) (nthcdr 1 '(a b)))"), "(a nil (b))");
  EXPECT_EQ(error_type("(car 5)"), "type-error");
  EXPECT_EQ(error_type("(cadr '(1 . 2))"), "type-error");
  EXPECT_EQ(error_type("(nth -1 '(1))"), "type-error");
}

TEST_F(ListsTest, LastAndButlast) {
  EXPECT_EQ(ev("(last '(1 2 3))"), "(3)");
  EXPECT_EQ(ev("(last '(1 2 3) 2)"), "(2 3)");
  EXPECT_EQ(ev("(last '(1 2 . 3))"), "(2 . 3)");
  EXPECT_EQ(ev("(last nil)"), "nil");
  EXPECT_EQ(ev("(butlast '(1 2 3))"), "(1 2)");
  EXPECT_EQ(ev("(butlast '(1 2 3) 5)"), "nil");
}

TEST_F(ListsTest, AppendSharesTheLastArgument) {
  EXPECT_EQ(ev("(append '(1) '(2 3) nil '(4))"), "(1 2 3 4)");
  EXPECT_EQ(ev("(append)"), "nil");
  EXPECT_EQ(ev("(append '(1) 2)"), "(1 . 2)");
  EXPECT_EQ(ev("(let ((tail (list 3))) (eq (cdr (append '(1) tail)) tail))"), "t");
  EXPECT_EQ(error_type("(append '(1 . 2) '(3))"), "type-error");
  EXPECT_EQ(ev("(list* 1 2 '(3))"), "(1 2 3)");
  EXPECT_EQ(ev("(nconc (list 1) nil (list 2 3))"), "(1 2 3)");
  EXPECT_EQ(ev("(revappend '(2 1) '(3))"), "(1 2 3)");
}

TEST_F(ListsTest, CopiesAreFresh) {
  EXPECT_EQ(ev("(let* ((a (list 1 2)) (b (copy-list a))) (list (equal a b) (eq a b)))"), "(t nil)");
  EXPECT_EQ(ev("(copy-list '(1 2 . 3))"), "(1 2 . 3)");
  EXPECT_EQ(ev("(let* ((a (list (list 1))) (b (copy-tree a))) (eq (car a) (car b)))"), "nil");
  EXPECT_EQ(ev("(make-list 3 :initial-element 'x)"), "(x x x)");
  EXPECT_EQ(ev("(list-length '(1 2 3))"), "3");
  EXPECT_EQ(ev("(let ((l (list 1 2))) (setf (cdr (cdr l)) l) (list-length l))"), "nil");
}

TEST_F(ListsTest, MapFamily) {
  EXPECT_EQ(ev("(mapcar #'+ '(1 2 3) '(10 20))"), "(11 22)");
  EXPECT_EQ(ev("(mapcar #'1+ nil)"), "nil");
  EXPECT_EQ(ev("(mapcar 'car '((a) (b)))"), "(a b)");
  EXPECT_EQ(ev("(let ((s 0)) (list (mapc (lambda (x) (setq s (+ s x))) '(1 2 3)) s))"),
            "((1 2 3) 6)");
  EXPECT_EQ(ev("(mapcan (lambda (x) (if (evenp x) (list x x))) '(1 2 3 4))"), "(2 2 4 4)");
  EXPECT_EQ(ev("(maplist #'identity '(1 2 3))"), "((1 2 3) (2 3) (3))");
  EXPECT_EQ(ev("(mapcon #'copy-list '(1 2))"), "(1 2 2)");
  EXPECT_EQ(error_type("(mapcar #'1+ 5)"), "type-error");
  EXPECT_EQ(error_type("(mapcar 'no-such-function '(1))"), "undefined-function");
}

TEST_F(ListsTest, MapcarSurvivesCollectionInTheCallback) {
  EXPECT_EQ(ev("(let ((r (mapcar (lambda (x) (gc) (list x (make-string 3 :initial-element #\\a)))"
               "                 '(1 2 3))))"
               "  (gc) r)"),
            "((1 \"aaa\") (2 \"aaa\") (3 \"aaa\"))");
  // Cutting the list under mapcar must not free the conses it is still walking.
  EXPECT_EQ(ev("(let ((l (list 1 2 3 4)))"
               "  (mapcar (lambda (x) (setf (cdr l) nil) (gc) (make-list 100) (* x 10)) l))"),
            "(10 20 30 40)");
}

TEST_F(ListsTest, MemberAndAssoc) {
  EXPECT_EQ(ev("(member 2 '(1 2 3))"), "(2 3)");
  EXPECT_EQ(ev("(member \"b\" '(\"a\" \"b\"))"), "nil");
  EXPECT_EQ(ev("(member \"b\" '(\"a\" \"b\") :test #'equal)"), "(\"b\")");
  EXPECT_EQ(ev("(member \"b\" '(\"a\" \"b\") :test 'string=)"), "(\"b\")");
  EXPECT_EQ(ev("(member 3 '((1) (3)) :key #'car)"), "((3))");
  EXPECT_EQ(ev("(member 1 '(1 2) :test-not #'eql)"), "(2)");
  EXPECT_EQ(ev("(member-if #'evenp '(1 3 4 5))"), "(4 5)");
  EXPECT_EQ(ev("(assoc 'b '((a . 1) nil (b . 2)))"), "(b . 2)");
  EXPECT_EQ(ev("(assoc \"x\" '((\"x\" . 1)) :test #'string=)"), "(\"x\" . 1)");
  EXPECT_EQ(ev("(rassoc 2 '((a . 1) (b . 2)))"), "(b . 2)");
  EXPECT_EQ(ev("(assoc-if #'evenp '((1 . a) (2 . b)))"), "(2 . b)");
  EXPECT_EQ(error_type("(member 1 '(2 . 3))"), "type-error");
  EXPECT_EQ(error_type("(assoc 1 '(5))"), "type-error");
  EXPECT_EQ(error_type("(member 1 '(1) :bogus 2)"), "program-error");
  EXPECT_EQ(error_type("(member 1 '(1) :test)"), "program-error");
}

TEST_F(ListsTest, PropertyAndAssociationLists) {
  EXPECT_EQ(ev("(getf '(:a 1 :b 2) :b)"), "2");
  EXPECT_EQ(ev("(getf '(:a 1) :c 'none)"), "none");
  EXPECT_EQ(ev("(let ((p (list :a 1))) (setf (getf p :b) 2) (setf (getf p :a) 3) p)"),
            "(:b 2 :a 3)");
  EXPECT_EQ(ev("(acons 'k 'v nil)"), "((k . v))");
  EXPECT_EQ(ev("(pairlis '(a b) '(1 2))"), "((b . 2) (a . 1))");
  EXPECT_EQ(error_type("(pairlis '(a) '(1 2))"), "type-error");
}

TEST_F(ListsTest, Sets) {
  EXPECT_EQ(ev("(intersection '(1 2 3) '(2 3 4))"), "(2 3)");
  EXPECT_EQ(ev("(set-difference '(1 2 3) '(2))"), "(1 3)");
  EXPECT_EQ(ev("(union '(1 2) '(2 3))"), "(1 2 3)");
  EXPECT_EQ(ev("(list (subsetp '(1 2) '(2 1 3)) (subsetp '(1 4) '(1 2)))"), "(t nil)");
  EXPECT_EQ(ev("(adjoin 1 '(1 2))"), "(1 2)");
  EXPECT_EQ(ev("(adjoin 3 '(1 2))"), "(3 1 2)");
  EXPECT_EQ(ev("(intersection '((a 1) (b 2)) '((b 9)) :key #'car)"), "((b 2))");
}

TEST_F(ListsTest, Trees) {
  EXPECT_EQ(ev("(subst 'x 'a '(a (b a) . a))"), "(x (b x) . x)");
  EXPECT_EQ(ev("(subst '(z) '(1) '((1) 2) :test #'equal)"), "((z) 2)");
  EXPECT_EQ(ev("(subst-if 0 #'numberp '(a 1 (2 b)))"), "(a 0 (0 b))");
  EXPECT_EQ(ev("(sublis '((a . 1) (b . 2)) '(a (b c)))"), "(1 (2 c))");
  EXPECT_EQ(ev("(list (tree-equal '(1 (2)) '(1 (2))) (tree-equal '(1 (2)) '(1 (3))))"), "(t nil)");
  EXPECT_EQ(ev("(ldiff '(1 2 3) nil)"), "(1 2 3)");
  EXPECT_EQ(ev("(let ((l '(1 2 3))) (ldiff l (cdr l)))"), "(1)");
}

TEST_F(ListsTest, Updaters) {
  EXPECT_EQ(ev("(let ((c (list 1 2))) (list (%setcar c 'a) (%setcdr (cdr c) '(z)) c))"),
            "(a (z) (a 2 z))");
  EXPECT_EQ(ev("(let ((l (list 1 2 3))) (%setnth 1 l 'b) l)"), "(1 b 3)");
  EXPECT_EQ(error_type("(%setnth 5 (list 1) 'x)"), "type-error");
  EXPECT_EQ(ev("(let ((c (list 1))) (eq (rplaca c 2) c))"), "t");
  EXPECT_EQ(error_type("(rplacd nil 1)"), "type-error");
}

TEST_F(ListsTest, LongListsDoNotRecurseInC) {
  EXPECT_EQ(ev("(let ((l nil)) (dotimes (i 200000) (push i l))"
               "  (list (length (copy-tree l)) (length (subst 'x 5 l)) (car (last l))))"),
            "(200000 200000 0)");
}

}  // namespace
}  // namespace arplan
