// Unification: atoms, numbers, strings, structures, dotted lists, variables bound to
// variables, anonymous variables, and the occurs check.
#include "tests/prolog/prolog_fixture.hpp"

namespace arplan {
namespace {

using Unify = PrologTest;

TEST_F(Unify, AtomsAndNumbers) {
  EXPECT_EQ(all("(= a a)"), "(nil)");
  EXPECT_EQ(all("(= a b)"), "nil");
  EXPECT_EQ(all("(= 1 1)"), "(nil)");
  EXPECT_EQ(all("(= 1 1.0)"), "nil");
  EXPECT_EQ(all("(= 2.5 2.5)"), "(nil)");
  EXPECT_EQ(all("(= :key :key)"), "(nil)");
  EXPECT_EQ(all("(= nil ())"), "(nil)");
}

TEST_F(Unify, StringsByContent) {
  EXPECT_EQ(all("(= \"abc\" \"abc\")"), "(nil)");
  EXPECT_EQ(all("(= \"abc\" \"abd\")"), "nil");
  EXPECT_EQ(all("(= \"abc\" abc)"), "nil");
}

TEST_F(Unify, BindsVariables) {
  EXPECT_EQ(all("(= ?x 1)"), "(((?x . 1)))");
  EXPECT_EQ(all("(= (a ?x c) (a b ?y))"), "(((?x . b) (?y . c)))");
  EXPECT_EQ(all("(= (f ?x ?x) (f 1 2))"), "nil");
  EXPECT_EQ(all("(= (f ?x ?x) (f 1 1))"), "(((?x . 1)))");
}

TEST_F(Unify, NestedStructures) {
  EXPECT_EQ(all("(= (a (b (c ?x))) (a (b (c (d e)))))"), "(((?x d e)))");
  EXPECT_EQ(all("(= (a (b ?x) ?y) (a ?z (c)))"), "(((?y c) (?z b ?x)))");
}

TEST_F(Unify, DottedLists) {
  EXPECT_EQ(all("(= (?h . ?t) (1 2 3))"), "(((?h . 1) (?t 2 3)))");
  EXPECT_EQ(all("(= (1 . ?t) (1 . 2))"), "(((?t . 2)))");
  EXPECT_EQ(all("(= (?a ?b . ?c) (1 2))"), "(((?a . 1) (?b . 2) (?c)))");
  EXPECT_EQ(all("(= (?a ?b . ?c) (1))"), "nil");
  EXPECT_EQ(all("(= (1 2) (1 2 . nil))"), "(nil)");
}

TEST_F(Unify, VariablesBoundToVariablesAreDereferenced) {
  EXPECT_EQ(all("(and (= ?x ?y) (= ?y ?z) (= ?z 5))"), "(((?x . 5) (?y . 5) (?z . 5)))");
  EXPECT_EQ(all("(and (= ?x (f ?y)) (= ?y ?z) (= ?z 1))"), "(((?x f 1) (?y . 1) (?z . 1)))");
}

TEST_F(Unify, UnboundVariableInAnswerIsNamedByItsQueryVariable) {
  EXPECT_EQ(all("(= ?x ?y)"), "(((?y . ?x)))");
  EXPECT_EQ(all("(= ?x (f ?y))"), "(((?x f ?y)))");
}

TEST_F(Unify, AnonymousVariablesAreDistinct) {
  EXPECT_EQ(all("(= (?_ ?_) (1 2))"), "(nil)");
  EXPECT_EQ(all("(and (= ?_ 1) (= ?_ 2))"), "(nil)");
}

TEST_F(Unify, KeywordsAndQuestionKeywordsAreAtoms) { EXPECT_EQ(all("(= :?x 1)"), "nil"); }

TEST_F(Unify, OccursCheckIsOffByDefaultAndAvailablePerQuery) {
  EXPECT_EQ(ev("(length (force-ll (prolog '(= ?x (f ?x)) :occurs-check t)))"), "0");
  EXPECT_EQ(ev("(length (force-ll (prolog '(= ?x (f ?y)) :occurs-check t)))"), "1");
  EXPECT_EQ(ev("(let ((*prolog-occurs-check* t)) (prolog '(= (?x ?x) (?y (g ?y)))))"), "nil");
  // Off: the cyclic binding is made; it cannot become a Lisp answer, and says why.
  EXPECT_NE(error_message("(prolog '(= ?x (f ?x)))").find("cyclic term"), std::string::npos);
  EXPECT_EQ(ev("(if (prolog '(and (= ?y (f ?y)) (true) (= ?z 1)) '((?y . 0))) 'bound 'failed)"),
            "failed");
  EXPECT_EQ(all("(and (= ?_ (f ?_)) (= ?z 1))"), "(((?z . 1)))");
}

TEST_F(Unify, OccursCheckInHeadUnification) {
  lisp.eval("(def-fact-group oc () (<- (same ?y (f ?y))))");
  EXPECT_EQ(ev("(prolog '(same ?a ?a) :occurs-check t)"), "nil");
  EXPECT_NE(ev("(prolog '(same ?a ?b) :occurs-check t)"), "nil");
}

TEST_F(Unify, InitialBindings) {
  EXPECT_EQ(ev("(force-ll (prolog '(member ?x ?l) '((?l . (1 2)))))"),
            "(((?l 1 2) (?x . 1)) ((?l 1 2) (?x . 2)))");
  EXPECT_EQ(ev("(force-ll (prolog '(= ?x 2) '((?x . 1))))"), "nil");
  EXPECT_EQ(ev("(force-ll (prolog '(true) '((?x . 1))))"), "(((?x . 1)))");
}

}  // namespace
}  // namespace arplan
