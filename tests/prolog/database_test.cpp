// The clause store: fact groups (reloading, extension, errors), predicates keyed by name and
// arity, assert/retract on dynamic predicates, undefined predicates, and argument indexing.
#include "tests/prolog/prolog_fixture.hpp"

namespace arplan {
namespace {

using Database = PrologTest;

TEST_F(Database, FactGroupDefinesClausesInOrder) {
  lisp.eval("(def-fact-group colours () (<- (colour red)) (<- (colour green)) (<- (colour blue)))");
  EXPECT_EQ(values("?c", "(colour ?c)"), "(red green blue)");
}

TEST_F(Database, ReloadingAGroupReplacesItsClauses) {
  lisp.eval("(def-fact-group g () (<- (f 1)) (<- (f 2)) (<- (h 1)))");
  lisp.eval("(def-fact-group g () (<- (f 3)))");
  EXPECT_EQ(values("?x", "(f ?x)"), "(3)");
  // h is no longer defined by any group.
  EXPECT_NE(query_error("(h ?x)").find("undefined predicate h/1"), std::string::npos);
}

TEST_F(Database, ExtendingWithoutDeclarationIsAnError) {
  lisp.eval("(def-fact-group first-group () (<- (holds a)))");
  std::string e = error_message("(def-fact-group second-group () (<- (holds b)))");
  EXPECT_NE(e.find("holds/1 is already defined in fact group first-group"), std::string::npos);
  EXPECT_NE(e.find("second-group must list holds among its extendable predicates"),
            std::string::npos);
  // The failed definition changed nothing.
  EXPECT_EQ(values("?x", "(holds ?x)"), "(a)");
}

TEST_F(Database, ExtendablePredicatesCollectClausesFromSeveralGroups) {
  lisp.eval("(def-fact-group first-group () (<- (holds a)))");
  lisp.eval("(def-fact-group second-group (holds) (<- (holds b)))");
  lisp.eval("(def-fact-group third-group (holds) (<- (holds c)))");
  EXPECT_EQ(values("?x", "(holds ?x)"), "(a b c)");
  lisp.eval("(def-fact-group second-group (holds) (<- (holds b2)) (<- (holds b3)))");
  EXPECT_EQ(values("?x", "(holds ?x)"), "(a b2 b3 c)");
}

TEST_F(Database, PredicatesAreKeyedByNameAndArity) {
  lisp.eval("(def-fact-group one () (<- (k 1)))");
  lisp.eval("(def-fact-group two () (<- (k 1 2)))");
  EXPECT_EQ(values("?x", "(k ?x)"), "(1)");
  EXPECT_EQ(values("?y", "(k ?x ?y)"), "(2)");
  EXPECT_NE(query_error("(k 1 2 3)").find("undefined predicate k/3"), std::string::npos);
}

TEST_F(Database, UndefinedPredicateNamesItAndItsArity) {
  EXPECT_EQ(query_error("(no-such ?x 2)"),
            "undefined-function: Prolog: undefined predicate no-such/2");
}

TEST_F(Database, ZeroArityPredicates) {
  lisp.eval("(def-fact-group z () (<- (sunny)) (<- (go) (sunny)))");
  EXPECT_EQ(all("(go)"), "(nil)");
  EXPECT_EQ(all("go"), "(nil)");
}

TEST_F(Database, BuiltinsCannotBeRedefined) {
  EXPECT_NE(error_message("(def-fact-group bad () (<- (== ?x ?x)))").find("built in"),
            std::string::npos);
  EXPECT_NE(error_message("(def-fact-group bad () (<- (member ?x ?y)))")
                .find("already defined in fact group prolog-library"),
            std::string::npos);
}

TEST_F(Database, ClauseSyntaxErrors) {
  EXPECT_NE(error_message("(def-fact-group bad () (foo))").find("(<- (HEAD ...) BODY...)"),
            std::string::npos);
  EXPECT_NE(error_message("(def-fact-group bad () (<- (?x 1)))").find("clause head"),
            std::string::npos);
  EXPECT_NE(error_message("(<- (foo 1))").find("inside def-fact-group"), std::string::npos);
}

TEST_F(Database, RecursiveRules) {
  lisp.eval(R"((def-fact-group family ()
    (<- (parent tom bob)) (<- (parent bob ann)) (<- (parent ann joe))
    (<- (ancestor ?x ?y) (parent ?x ?y))
    (<- (ancestor ?x ?y) (parent ?x ?z) (ancestor ?z ?y))))");
  EXPECT_EQ(values("?y", "(ancestor tom ?y)"), "(bob ann joe)");
  EXPECT_EQ(values("?x", "(ancestor ?x joe)"), "(ann tom bob)");
}

TEST_F(Database, AssertAndRetract) {
  EXPECT_EQ(all("(assert (on cup table))"), "(nil)");
  EXPECT_EQ(all("(assert (on plate table))"), "(nil)");
  EXPECT_EQ(values("?x", "(on ?x table)"), "(cup plate)");
  EXPECT_EQ(all("(asserta (on fork table))"), "(nil)");
  EXPECT_EQ(values("?x", "(on ?x table)"), "(fork cup plate)");
  EXPECT_EQ(values("?x", "(retract (on ?x table))"), "(fork)");
  EXPECT_EQ(values("?x", "(on ?x table)"), "(cup plate)");
  EXPECT_EQ(all("(retract (on spoon table))"), "nil");
  EXPECT_EQ(all("(retractall (on ?_ table))"), "(nil)");
  // A dynamic predicate without clauses fails instead of being undefined.
  EXPECT_EQ(all("(on ?x ?y)"), "nil");
}

TEST_F(Database, AssertRules) {
  EXPECT_EQ(all("(assert (<- (double ?x ?y) (is ?y (* 2 ?x))))"), "(nil)");
  EXPECT_EQ(values("?y", "(double 4 ?y)"), "(8)");
}

TEST_F(Database, AssertedClausesHaveFreshVariables) {
  EXPECT_EQ(all("(assert (same ?x ?x))"), "(nil)");
  EXPECT_EQ(all("(same 1 1)"), "(nil)");
  EXPECT_EQ(all("(same 1 2)"), "nil");
}

TEST_F(Database, LogicalUpdateView) {
  // Clauses asserted while a predicate runs are not seen by that call.
  EXPECT_EQ(all("(assert (counter 1))"), "(nil)");
  EXPECT_EQ(values("?x", "(and (counter ?x) (is ?y (+ ?x 1)) (assert (counter ?y)))"), "(1)");
  EXPECT_EQ(values("?x", "(counter ?x)"), "(1 2)");
  // Retracting during iteration does not disturb the running call.
  EXPECT_EQ(values("?x", "(and (counter ?x) (retract (counter ?_)))"), "(1 2)");
  EXPECT_EQ(all("(counter ?x)"), "nil");
}

TEST_F(Database, FactGroupPredicatesAreNotDynamic) {
  lisp.eval("(def-fact-group static-facts () (<- (fixed 1)))");
  EXPECT_NE(query_error("(assert (fixed 2))").find("defined by fact group static-facts"),
            std::string::npos);
  EXPECT_NE(query_error("(retract (fixed 1))").find("only dynamic predicates"), std::string::npos);
  lisp.eval("(prolog '(assert (dyn 1)))");
  EXPECT_NE(error_message("(def-fact-group g () (<- (dyn 2)))").find("dynamic predicate"),
            std::string::npos);
}

TEST_F(Database, IndexingOnAnyOfTheFirstArguments) {
  lisp.eval(R"((prolog '(and (between 1 2000 ?i) (is ?t (floor ?i 2))
                              (assert (ev ?i ?t)) (fail))))");
  EXPECT_EQ(values("?i", "(ev ?i 500)"), "(1000 1001)");
  EXPECT_EQ(values("?t", "(ev 777 ?t)"), "(388)");
  EXPECT_EQ(all("(ev 5000 ?t)"), "nil");
  // Later clauses join the index; clauses with a variable key are in every bucket, in order.
  lisp.eval("(prolog '(assert (ev ?any 500)))");
  EXPECT_EQ(ev("(length (force-ll (prolog '(ev ?i 500))))"), "3");
  EXPECT_EQ(ev("(length (force-ll (prolog '(ev 3 ?t))))"), "2");
}

TEST_F(Database, StringAndFloatKeys) {
  lisp.eval(R"((prolog '(and (between 1 20 ?i) (lisp-fun princ-to-string ?i ?s)
                              (lisp-fun float ?i ?f) (assert (named ?s ?f)) (fail))))");
  EXPECT_EQ(values("?f", "(named \"7\" ?f)"), "(7.0)");
  EXPECT_EQ(values("?s", "(named ?s 12.0)"), "(\"12\")");
}

}  // namespace
}  // namespace arplan
