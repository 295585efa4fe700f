// Every builtin predicate: escapes to Lisp, term tests, solution sets, lists, comparison and
// arithmetic, and the type errors they raise.
#include "tests/prolog/prolog_fixture.hpp"

namespace arplan {
namespace {

class Builtins : public PrologTest {
 protected:
  Builtins() {
    lisp.eval(R"((def-fact-group ages ()
      (<- (age peter 7)) (<- (age ann 11)) (<- (age pat 8)) (<- (age tom 5)) (<- (age mike 11))
      (<- (class a peter)) (<- (class a ann)) (<- (class b pat)) (<- (class b tom))))");
  }
};

TEST_F(Builtins, LispFun) {
  EXPECT_EQ(values("?x", "(lisp-fun + 1 2 ?x)"), "(3)");
  EXPECT_EQ(values("?x", "(lisp-fun list 1 2 3 ?x)"), "((1 2 3))");
  EXPECT_EQ(values("?x", "(lisp-fun random-state-p 1 ?x)"), "(nil)");
  EXPECT_EQ(values("?x", "(and (= ?y 4) (lisp-fun * ?y ?y ?x))"), "(16)");
  EXPECT_EQ(all("(lisp-fun + 1 2 4)"), "nil");
  EXPECT_EQ(values("?x", "(lisp-fun string-upcase \"ab\" ?x)"), "(\"AB\")");
}

TEST_F(Builtins, LispFunOfADefun) {
  lisp.eval("(defun twice (x) (* 2 x))");
  EXPECT_EQ(values("?x", "(lisp-fun twice 21 ?x)"), "(42)");
}

TEST_F(Builtins, LispErrorsPropagate) {
  EXPECT_EQ(query_error("(lisp-fun car 5 ?x)").substr(0, 10), "type-error");
  lisp.eval("(defun boom (x) (error \"boom: ~a\" x))");
  EXPECT_EQ(query_error("(lisp-fun boom 1 ?x)"), "simple-error: boom: 1");
  EXPECT_EQ(
      ev("(handler-case (prolog '(lisp-pred boom 2)) (error (c) (format nil \"caught ~a\" c)))"),
      "\"caught boom: 2\"");
  EXPECT_NE(query_error("(lisp-fun no-such-function 1 ?x)").find("is not a Lisp function"),
            std::string::npos);
}

TEST_F(Builtins, LispPred) {
  EXPECT_EQ(all("(lisp-pred evenp 4)"), "(nil)");
  EXPECT_EQ(all("(lisp-pred evenp 3)"), "nil");
  EXPECT_EQ(values("?x", "(and (member ?x (1 2 3 4)) (lisp-pred oddp ?x))"), "(1 3)");
  EXPECT_EQ(all("(lisp-pred < 1 2 3)"), "(nil)");
}

TEST_F(Builtins, BoundAndGround) {
  EXPECT_EQ(all("(bound ?x)"), "nil");
  EXPECT_EQ(all("(and (= ?x 1) (bound ?x))"), "(((?x . 1)))");
  EXPECT_EQ(all("(and (= ?x (f ?y)) (bound ?x))").substr(0, 6), "(((?x ");
  EXPECT_EQ(all("(and (= ?x (f ?y)) (ground ?x))"), "nil");
  EXPECT_EQ(all("(ground (f (g 1) \"s\"))"), "(nil)");
}

TEST_F(Builtins, IdenticalIsIsoIdentity) {
  EXPECT_EQ(all("(identical (a b) (a b))"), "(nil)");
  EXPECT_EQ(all("(identical ?x ?y)"), "nil");
  EXPECT_EQ(all("(identical ?x ?x)"), "(nil)");
  EXPECT_EQ(all("(identical 1 1.0)"), "nil");
  EXPECT_EQ(all("(identical \"a\" \"a\")"), "(nil)");
  EXPECT_EQ(all("(and (= ?x ?y) (identical ?x ?y))"), "(((?y . ?x)))");
}

TEST_F(Builtins, Equal) {
  EXPECT_EQ(all("(equal (1 \"x\" (a)) (1 \"x\" (a)))"), "(nil)");
  EXPECT_EQ(all("(equal a b)"), "nil");
  EXPECT_EQ(all("(equal ?x ?x)"), "(nil)");
}

TEST_F(Builtins, Comparisons) {
  EXPECT_EQ(all("(< 1 2)"), "(nil)");
  EXPECT_EQ(all("(< 2 1)"), "nil");
  EXPECT_EQ(all("(> 2.5 2)"), "(nil)");
  EXPECT_EQ(all("(<= 2 2)"), "(nil)");
  EXPECT_EQ(all("(>= 1 2)"), "nil");
  EXPECT_EQ(all("(/= 1 2)"), "(nil)");
  EXPECT_EQ(all("(< (+ 1 1) (* 2 2))"), "(nil)");
  EXPECT_EQ(values("?n", "(and (age ?n ?a) (> ?a 8))"), "(ann mike)");
}

TEST_F(Builtins, TypeErrorInComparisonNamesTheGoal) {
  std::string e = query_error("(and (= ?x foo) (< ?x 3))");
  EXPECT_EQ(e, "type-error: Prolog goal (< foo 3): expected a number, got foo");
  EXPECT_NE(query_error("(< ?x 3)").find("Prolog goal (< "), std::string::npos);
}

TEST_F(Builtins, Is) {
  EXPECT_EQ(values("?x", "(is ?x (+ 1 (* 2 3)))"), "(7)");
  EXPECT_EQ(values("?x", "(is ?x (- 10))"), "(-10)");
  EXPECT_EQ(values("?x", "(is ?x (/ 6 3))"), "(2)");
  EXPECT_EQ(values("?x", "(is ?x (max 3 9 4))"), "(9)");
  EXPECT_EQ(values("?x", "(is ?x (* 3 (+ 1 1.5)))"), "(7.5)");
  EXPECT_EQ(all("(is 3 (+ 1 2))"), "(nil)");
  EXPECT_NE(query_error("(is ?x (+ ?y 1))").find("unbound"), std::string::npos);
}

TEST_F(Builtins, Findall) {
  EXPECT_EQ(values("?l", "(findall ?n (age ?n ?_) ?l)"), "((peter ann pat tom mike))");
  EXPECT_EQ(values("?l", "(findall (?n . ?a) (and (age ?n ?a) (< ?a 7)) ?l)"), "(((tom . 5)))");
  EXPECT_EQ(values("?l", "(findall ?x (fail) ?l)"), "(nil)");
  EXPECT_EQ(values("?l", "(findall ?x (member ?x (1 2 1)) ?l)"), "((1 2 1))");
}

TEST_F(Builtins, FindallCopiesFreshVariables) {
  EXPECT_EQ(all("(and (findall (?a ?a) (member ?_ (1 2)) ((?p ?q) (?r ?s))) (identical ?p ?q) "
                "(thnot (identical ?p ?r)))")
                .substr(0, 2),
            "((");
}

TEST_F(Builtins, Bagof) {
  EXPECT_EQ(values("?l", "(bagof ?n (class a ?n) ?l)"), "((peter ann))");
  EXPECT_EQ(all("(bagof ?n (class c ?n) ?l)"), "nil");
  // Free variables group the solutions.
  EXPECT_EQ(all("(bagof ?n (class ?c ?n) ?l)"),
            "(((?c . a) (?l peter ann)) ((?c . b) (?l pat tom)))");
  // ^ quantifies a variable away.
  EXPECT_EQ(values("?l", "(bagof ?n (^ ?c (class ?c ?n)) ?l)"), "((peter ann pat tom))");
}

TEST_F(Builtins, Setof) {
  EXPECT_EQ(values("?l", "(setof ?a (^ ?p (age ?p ?a)) ?l)"), "((5 7 8 11))");
  // A free variable groups the answers, one set per binding, in order.
  EXPECT_EQ(values("?l", "(setof ?p (age ?p ?a) ?l)"), "((tom) (peter) (pat) (ann mike))");
  EXPECT_EQ(values("?l", "(setof ?x (member ?x (c a b a)) ?l)"), "((a b c))");
  EXPECT_EQ(all("(setof ?x (fail) ?l)"), "nil");
}

TEST_F(Builtins, Forall) {
  EXPECT_EQ(all("(forall (age ?_ ?a) (> ?a 4))"), "(nil)");
  EXPECT_EQ(all("(forall (age ?_ ?a) (> ?a 5))"), "nil");
  EXPECT_EQ(all("(forall (fail) (fail))"), "(nil)");
}

TEST_F(Builtins, Member) {
  EXPECT_EQ(values("?x", "(member ?x (a (b) \"c\"))"), "(a (b) \"c\")");
  EXPECT_EQ(all("(member 2 (1 2 3))"), "(nil)");
  EXPECT_EQ(all("(member 4 (1 2 3))"), "nil");
  EXPECT_EQ(all("(member ?x nil)"), "nil");
  EXPECT_EQ(values("?y", "(member (a ?y) ((b 1) (a 2) (a 3)))"), "(2 3)");
}

TEST_F(Builtins, Append) {
  EXPECT_EQ(values("?z", "(append (1 2) (3) ?z)"), "((1 2 3))");
  EXPECT_EQ(values("?x", "(append ?x (3) (1 2 3))"), "((1 2))");
  EXPECT_EQ(ev("(length (force-ll (prolog '(append ?x ?y (1 2 3)))))"), "4");
  EXPECT_EQ(all("(append (1) (2) (1 3))"), "nil");
}

TEST_F(Builtins, Length) {
  EXPECT_EQ(values("?n", "(length (a b c) ?n)"), "(3)");
  EXPECT_EQ(values("?n", "(length nil ?n)"), "(0)");
  EXPECT_EQ(all("(length (a b) 3)"), "nil");
  EXPECT_EQ(values("?n", "(and (length ?l 2) (= ?l (a . ?t)) (length ?t ?n))"), "(1)");
  EXPECT_EQ(values("?n", "(and (length (1 . ?t) 3) (length ?t ?n))"), "(2)");
}

TEST_F(Builtins, Nth) {
  EXPECT_EQ(values("?e", "(nth 1 (a b c) ?e)"), "(b)");
  EXPECT_EQ(all("(nth 5 (a b c) ?e)"), "nil");
  EXPECT_EQ(all("(nth ?i (a b a) a)"), "(((?i . 0)) ((?i . 2)))");
}

TEST_F(Builtins, Sort) {
  EXPECT_EQ(values("?s", "(sort (3 1 2 1) ?s)"), "((1 2 3))");
  EXPECT_EQ(values("?s", "(sort (b 2 \"s\" (x) a 1.5) ?s)"), "((1.5 2 a b \"s\" (x)))");
  EXPECT_EQ(values("?s", "(sort (3 1 2 1) > ?s)"), "((3 2 1 1))");
}

TEST_F(Builtins, MaxMin) {
  EXPECT_EQ(values("?m", "(max (3 9 2) ?m)"), "(9)");
  EXPECT_EQ(values("?m", "(min (3 9 2.5) ?m)"), "(2.5)");
  EXPECT_EQ(all("(max nil ?m)"), "nil");
  EXPECT_NE(query_error("(max (1 a) ?m)").find("expected a number, got a"), std::string::npos);
}

TEST_F(Builtins, Between) {
  EXPECT_EQ(values("?x", "(between 1 4 ?x)"), "(1 2 3 4)");
  EXPECT_EQ(all("(between 1 4 3)"), "(nil)");
  EXPECT_EQ(all("(between 1 4 5)"), "nil");
  EXPECT_EQ(all("(between 3 2 ?x)"), "nil");
  EXPECT_EQ(values("?x", "(and (between 1 inf ?x) (> ?x 2) (cut))"), "(3)");
  EXPECT_EQ(query_error("(between a 2 ?x)").substr(0, 10), "type-error");
}

TEST_F(Builtins, Format) {
  EXPECT_EQ(all("(and (member ?x (1 2)) (format \"x=~a;\" ?x))"), "(((?x . 1)) ((?x . 2)))");
  EXPECT_EQ(out.str(), "x=1;x=2;");
}

TEST_F(Builtins, LispType) {
  EXPECT_EQ(values("?t", "(lisp-type 1 ?t)"), ev("(list (type-of 1))"));
  EXPECT_EQ(values("?t", "(lisp-type \"s\" ?t)"), ev("(list (type-of \"s\"))"));
  EXPECT_EQ(all("(lisp-type a symbol)"), "(nil)");
}

}  // namespace
}  // namespace arplan
