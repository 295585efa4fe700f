// CRAM's meaning of == and equal (unification, not ISO identity; identical, ISO's ==, is
// tested with the term tests in builtins_test), and the CRAM builtins over lists, strings and Lisp
// data: subset, take, every, filter-bindings, reduce, string-concat, generate-values, symbol-value,
// set-symbol-value, slot-value, get-slot-value, instance-of, assert-type.
#include "tests/prolog/prolog_fixture.hpp"

namespace arplan {
namespace {

using CramBuiltins = PrologTest;

TEST_F(CramBuiltins, DoubleEqualUnifies) {
  EXPECT_EQ(all("(or (== ?x 1) (== ?x 2))"), "(((?x . 1)) ((?x . 2)))");
  EXPECT_EQ(all("(and (member ?x (1 2)) (== ?y ?x))"), "(((?x . 1) (?y . 1)) ((?x . 2) (?y . 2)))");
  EXPECT_EQ(all("(-> (member ?x (1 2)) (== ?y ?x) (fail))"), "(((?x . 1) (?y . 1)))");
  EXPECT_EQ(values("?y", "(forall (member ?x (1 2)) (== ?y ?x))"), "(nil)");
  EXPECT_EQ(all("(== (a ?x) (?y 1))"), "(((?x . 1) (?y . a)))");
  EXPECT_EQ(all("(== (a b) (a c))"), "nil");
  // Negated over bound terms it still says "different".
  EXPECT_EQ(values("?x", "(and (member ?x (1 2 3)) (thnot (== ?x 2)))"), "(1 3)");
}

TEST_F(CramBuiltins, DoubleEqualHonoursTheOccursCheck) {
  EXPECT_EQ(ev("(prolog '(== ?x (f ?x)) :occurs-check t)"), "nil");
}

TEST_F(CramBuiltins, EqualIsLispEqualOnGroundTermsAndUnificationOtherwise) {
  EXPECT_EQ(all("(equal (a ?x) (a 1))"), "(((?x . 1)))");
  EXPECT_EQ(all("(equal ?x (f ?y))").substr(0, 9), "(((?x f ?");
  EXPECT_EQ(all("(equal \"ab\" \"ab\")"), "(nil)");
  EXPECT_EQ(all("(equal 1 1.0)"), "nil");  // Lisp's equal: eql on numbers
  EXPECT_EQ(all("(equal (a ?x) (b 1))"), "nil");
}

TEST_F(CramBuiltins, Subset) {
  EXPECT_EQ(all("(subset (1 3) (1 2 3))"), "(nil)");
  EXPECT_EQ(all("(subset (1 4) (1 2 3))"), "nil");
  EXPECT_EQ(all("(subset nil (1))"), "(nil)");
}

TEST_F(CramBuiltins, Take) {
  EXPECT_EQ(values("?o", "(take 2 (a b c) ?o)"), "((a b))");
  EXPECT_EQ(values("?o", "(take 5 (a b) ?o)"), "((a b))");
  EXPECT_EQ(values("?o", "(take 0 (a b) ?o)"), "(nil)");
  EXPECT_EQ(all("(take 1 (a b) (b))"), "nil");
  EXPECT_NE(query_error("(take x (a) ?o)").find("the count is not an integer"), std::string::npos);
}

TEST_F(CramBuiltins, EveryKeepsTheFreeVariablesOfThePatternConstant) {
  EXPECT_EQ(all("(every (member ?x (1 2 3)) (< ?x 4))"), "(nil)");
  EXPECT_EQ(all("(every (member ?x (1 5)) (< ?x 4))"), "nil");
  EXPECT_EQ(all("(every (member ?x (1 2)) (== ?y 5))"), "(((?y . 5)))");
  EXPECT_EQ(all("(every (member ?x (1 2)) (== ?y ?x))"), "nil");  // forall would succeed
  // ?y = 1 holds for ?x = 1 only; ?y = 2 for both, and twice for ?x = 2 (as in CRAM).
  EXPECT_EQ(values("?y", "(every (member ?x (1 2)) (member ?y (?x 2)))"), "(2 2)");
  EXPECT_EQ(all("(every (fail) (fail))"), "(nil)");
}

TEST_F(CramBuiltins, FilterBindingsKeepsOnlyTheNamedVariables) {
  EXPECT_EQ(all("(filter-bindings ?x (member (?x ?y) ((1 a) (2 b))))"), "(((?x . 1)) ((?x . 2)))");
  EXPECT_EQ(all("(filter-bindings (?x) (= ?x ?y) (= ?y 3))"), "(((?x . 3)))");
  EXPECT_EQ(all("(and (filter-bindings ?x (= ?y 1)) (= ?y 2))"), "(((?y . 2)))");
  // CRAM's own open case (its version fails): the goals ran on a copy, so ?y is free again.
  EXPECT_EQ(all("(and (filter-bindings ?x (== ?x ?y)) (== ?y 23) (== ?x 42))"),
            "(((?x . 42) (?y . 23)))");
}

TEST_F(CramBuiltins, Reduce) {
  EXPECT_EQ(values("?r", "(reduce + (1 2 3) ?r)"), "(6)");
  EXPECT_EQ(values("?r", "(reduce max (3 9 2) ?r)"), "(9)");
  EXPECT_EQ(values("?r", "(reduce + nil ?r)"), "(0)");
  EXPECT_EQ(all("(reduce + ?l ?r)"), "nil");  // CRAM's reduce needs the list
}

TEST_F(CramBuiltins, StringConcat) {
  EXPECT_EQ(values("?s", "(string-concat \"ab\" \"cd\" ?s)"), "(\"abcd\")");
  EXPECT_EQ(all("(string-concat \"a\" \"b\" \"ab\")"), "(nil)");
  EXPECT_NE(query_error("(string-concat ?a \"b\" \"ab\")").find("both strings must be bound"),
            std::string::npos);
}

TEST_F(CramBuiltins, GenerateValuesBindsTheGeneratorsResult) {
  lisp.eval("(defun poses-near (x) (list (- x 1) x (+ x 1)))");
  EXPECT_EQ(values("?ps", "(and (= ?n 5) (generate-values ?ps (poses-near ?n)))"), "((4 5 6))");
  EXPECT_EQ(values("?p", "(and (generate-values ?ps (poses-near 1)) (member ?p ?ps))"), "(0 1 2)");
  EXPECT_NE(
      query_error("(generate-values ?v (no-such-generator 1))").find("is not a Lisp function"),
      std::string::npos);
}

TEST_F(CramBuiltins, SymbolValueAndSetSymbolValue) {
  lisp.eval("(defparameter *speed* 3)");
  EXPECT_EQ(values("?v", "(symbol-value *speed* ?v)"), "(3)");
  EXPECT_EQ(all("(set-symbol-value *speed* 7)"), "(nil)");
  EXPECT_EQ(ev("*speed*"), "7");
  EXPECT_EQ(query_error("(symbol-value *no-such-variable* ?v)").substr(0, 14), "unbound-variab");
}

TEST_F(CramBuiltins, SlotValueOfAStructure) {
  lisp.eval("(defstruct point (x 1) (y 2)) (defparameter *p* (make-point))");
  EXPECT_EQ(values("?v", "(and (symbol-value *p* ?p) (slot-value ?p y ?v))"), "(2)");
  // A bound value is written into the slot; get-slot-value only compares.
  EXPECT_EQ(all("(and (symbol-value *p* ?p) (slot-value ?p x 5))").substr(0, 6), "(((?p ");
  EXPECT_EQ(ev("(point-x *p*)"), "5");
  EXPECT_EQ(values("?v", "(and (symbol-value *p* ?p) (get-slot-value ?p x ?v))"), "(5)");
  EXPECT_EQ(all("(and (symbol-value *p* ?p) (get-slot-value ?p x 6))"), "nil");
  EXPECT_EQ(ev("(point-x *p*)"), "5");
  EXPECT_NE(query_error("(and (symbol-value *p* ?p) (get-slot-value ?p z ?v))")
                .find("point has no slot z"),
            std::string::npos);
  EXPECT_NE(query_error("(get-slot-value 3 x ?v)").find("3 has no slots"), std::string::npos);
}

TEST_F(CramBuiltins, SlotValueOfACondition) {
  lisp.eval("(define-condition grasp-failed (error) ((object :initarg :object)))");
  lisp.eval("(defparameter *c* (make-condition 'grasp-failed :object 'cup))");
  EXPECT_EQ(values("?o", "(and (symbol-value *c* ?c) (get-slot-value ?c object ?o))"), "(cup)");
  EXPECT_NE(
      query_error("(and (symbol-value *c* ?c) (slot-value ?c object plate))").find("read-only"),
      std::string::npos);
}

TEST_F(CramBuiltins, InstanceOf) {
  lisp.eval("(defstruct point (x 1) (y 2))");
  lisp.eval("(define-condition grasp-failed (error) ((object :initarg :object)))");
  EXPECT_EQ(values("?x", "(and (instance-of point ?p) (get-slot-value ?p x ?x))"), "(1)");
  EXPECT_EQ(values("?t", "(and (instance-of grasp-failed ?c) (lisp-type ?c ?t))"),
            "(grasp-failed)");
  EXPECT_EQ(all("(and (instance-of point ?p) (instance-of point ?p))").substr(0, 6), "(((?p ");
  EXPECT_EQ(values("?t", "(and (instance-of point ?p) (instance-of ?t ?p))"), "(point)");
  EXPECT_EQ(all("(instance-of integer 3)"), "(nil)");
  EXPECT_EQ(all("(instance-of string 3)"), "nil");
  // Both bound: Lisp's typep, so a condition is an instance of its parents too.
  EXPECT_EQ(all("(and (instance-of grasp-failed ?c) (instance-of error ?c))").substr(0, 6),
            "(((?c ");
  EXPECT_NE(query_error("(instance-of no-such-type ?x)").find("no structure or condition type"),
            std::string::npos);
}

TEST_F(CramBuiltins, LispTypeWithABoundTypeIsTypep) {
  EXPECT_EQ(all("(lisp-type 3 number)"), "(nil)");
  EXPECT_EQ(all("(lisp-type 3 string)"), "nil");
  EXPECT_EQ(all("(lisp-type ?x symbol)"), "nil");  // an unbound variable has no type
}

TEST_F(CramBuiltins, AssertType) {
  EXPECT_EQ(all("(assert-type 3 integer my-rule)"), "(nil)");
  EXPECT_EQ(all("(assert-type \"s\" (or integer string) my-rule)"), "(nil)");
  EXPECT_EQ(query_error("(assert-type a integer my-rule)"),
            "type-error: [my-rule]: a had to be of type integer");
}

}  // namespace
}  // namespace arplan
