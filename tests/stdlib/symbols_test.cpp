// Symbols and types: values and dynamic bindings, property lists, gensym, intern, and the
// type predicates, typep and type-of.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using SymbolsTest = LispTest;

TEST_F(SymbolsTest, ValuesAndBinding) {
  EXPECT_EQ(ev("(symbol-name 'abc)"), "\"abc\"");
  EXPECT_EQ(ev("(symbol-name :key)"), "\"key\"");
  EXPECT_EQ(ev("(symbol-name nil)"), "\"nil\"");
  EXPECT_EQ(ev("(defvar *v* 1) (list (symbol-value '*v*) (let ((*v* 2)) (symbol-value '*v*)))"),
            "(1 2)");
  EXPECT_EQ(ev("(defvar *w* 1) (let ((*w* 2)) (set '*w* 3) (symbol-value '*w*))"), "3");
  EXPECT_EQ(ev("(list (boundp 'no-such-var) (boundp 't) (boundp nil))"), "(nil t t)");
  EXPECT_EQ(error_type("(symbol-value 'no-such-var)"), "unbound-variable");
  EXPECT_EQ(ev("(defvar *u* 1) (makunbound '*u*) (boundp '*u*)"), "nil");
  EXPECT_EQ(error_type("(set t 1)"), "error");
  EXPECT_EQ(ev("(list (fboundp 'car) (fboundp 'when) (fboundp 'if) (fboundp 'no-such-fn))"),
            "(t t t nil)");
  EXPECT_EQ(ev("(funcall (symbol-function 'car) '(1))"), "1");
}

TEST_F(SymbolsTest, PropertyLists) {
  EXPECT_EQ(ev("(setf (get 'p1 'color) 'red) (list (get 'p1 'color) (get 'p1 'size 0))"),
            "(red 0)");
  EXPECT_EQ(ev("(%put 'p2 'a 1) (%put 'p2 'a 2) (symbol-plist 'p2)"), "(a 2)");
  EXPECT_EQ(ev("(%put 'p3 'a 1) (list (remprop 'p3 'a) (remprop 'p3 'a) (get 'p3 'a))"),
            "(t nil nil)");
  EXPECT_EQ(error_type("(get 1 'a)"), "type-error");
}

TEST_F(SymbolsTest, GensymAndIntern) {
  EXPECT_EQ(ev("(let ((a (gensym)) (b (gensym))) (list (eq a b) (symbolp a)"
               " (eq a (intern (symbol-name a)))))"),
            "(nil t nil)");
  EXPECT_EQ(ev("(string= (symbol-name (gensym \"foo\")) \"foo\" :end1 3)"), "t");
  EXPECT_EQ(ev("(symbol-name (gensym 7))"), "\"g7\"");
  EXPECT_EQ(ev("(eq (intern \"car\") 'car)"), "t");
  EXPECT_EQ(ev("(multiple-value-list (intern \"car\"))"), "(car :internal)");
  EXPECT_EQ(ev("(eq (intern \"k\" \"keyword\") :k)"), "t");
  EXPECT_EQ(ev("(find-symbol \"surely-not-interned-yet\")"), "nil");
  EXPECT_EQ(ev("(eq (make-symbol \"m\") (make-symbol \"m\"))"), "nil");
  EXPECT_EQ(ev("(list (keywordp :a) (keywordp 'a) (symbolp nil) (symbolp \"a\"))"),
            "(t nil t nil)");
}

TEST_F(SymbolsTest, TypePredicates) {
  EXPECT_EQ(ev("(list (consp '(1)) (consp nil) (listp nil) (atom 1) (atom '(1)) (null nil)"
               " (not 1))"),
            "(t nil t t nil t nil)");
  EXPECT_EQ(ev("(list (numberp 1) (integerp 1.0) (floatp 1.0) (realp 1) (stringp \"\")"
               " (characterp #\\a) (functionp #'car) (functionp 'car))"),
            "(t nil t t t t t nil)");
}

TEST_F(SymbolsTest, TypeOf) {
  EXPECT_EQ(ev("(mapcar #'type-of (list 1 1.5 \"s\" #\\c 'a :k nil '(1) (vector) #'car"
               " (make-hash-table)))"),
            "(integer double-float string character symbol keyword null cons vector function "
            "hash-table)");
}

}  // namespace
}  // namespace arplan
