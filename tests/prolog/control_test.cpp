// Control constructs: and, or, not/thnot, ->, *->, once, ignore, call, true, fail, and cut
// inside rules, disjunctions, conditionals and negations.
#include "tests/prolog/prolog_fixture.hpp"

namespace arplan {
namespace {

class Control : public PrologTest {
 protected:
  Control() {
    lisp.eval(R"((def-fact-group control-facts ()
      (<- (p 1)) (<- (p 2)) (<- (p 3))
      (<- (q 2)) (<- (q 3))
      (<- (first-p ?x) (p ?x) (cut))
      (<- (cut-then-more ?x ?y) (p ?x) (cut) (p ?y))
      (<- (max-of ?x ?y ?x) (>= ?x ?y) (cut))
      (<- (max-of ?_ ?y ?y))
      (<- (cut-in-or ?x) (or (and (p ?x) (cut)) (= ?x 99)))
      (<- (cut-in-or ?x) (= ?x 100))
      (<- (cut-in-then ?x) (-> (true) (and (p ?x) (cut))))
      (<- (cut-in-then ?x) (= ?x 100))
      (<- (cut-in-not ?x) (p ?x) (thnot (and (q ?y) (cut) (== ?y 3))))
      (<- (cut-in-call ?x) (call (and (p ?x) (cut))))
      (<- (cut-in-call ?x) (= ?x 100))
      (<- (cut-in-once ?x) (once (and (p ?x) (cut) (fail))))
      (<- (cut-in-once 50))
      (<- (classify ?x small) (< ?x 2) (cut))
      (<- (classify ?x big))))");
  }
};

TEST_F(Control, And) {
  EXPECT_EQ(values("?x", "(and (p ?x) (q ?x))"), "(2 3)");
  EXPECT_EQ(all("(and)"), "(nil)");
}

TEST_F(Control, Or) {
  EXPECT_EQ(values("?x", "(or (= ?x 1) (= ?x 2) (= ?x 3))"), "(1 2 3)");
  EXPECT_EQ(values("?x", "(or (q ?x) (p ?x))"), "(2 3 1 2 3)");
  EXPECT_EQ(all("(or)"), "nil");
}

TEST_F(Control, ThnotIsNegationAsFailure) {
  EXPECT_EQ(values("?x", "(and (member ?x (1 2 3)) (thnot (== ?x 2)))"), "(1 3)");
  EXPECT_EQ(values("?x", "(and (p ?x) (thnot (q ?x)))"), "(1)");
  EXPECT_EQ(all("(thnot (p 5))"), "(nil)");
  EXPECT_EQ(all("(thnot (p 1))"), "nil");
}

TEST_F(Control, ThnotBindsNothing) {
  EXPECT_EQ(all("(thnot (thnot (= ?x 1)))"), "(nil)");
  EXPECT_EQ(all("(not (= ?x 1))"), "nil");
}

TEST_F(Control, IfThenElse) {
  EXPECT_EQ(values("?r", "(-> (p 1) (= ?r yes) (= ?r no))"), "(yes)");
  EXPECT_EQ(values("?r", "(-> (p 7) (= ?r yes) (= ?r no))"), "(no)");
  EXPECT_EQ(all("(-> (p 7) (true))"), "nil");
  // The condition is committed to its first solution.
  EXPECT_EQ(values("?x", "(-> (p ?x) (true) (fail))"), "(1)");
  // The branches keep their own alternatives.
  EXPECT_EQ(values("?y", "(-> (true) (p ?y) (fail))"), "(1 2 3)");
}

TEST_F(Control, SoftCutKeepsAllSolutionsOfTheCondition) {
  EXPECT_EQ(values("?x", "(*-> (p ?x) (true) (= ?x none))"), "(1 2 3)");
  EXPECT_EQ(values("?x", "(*-> (p 9) (true) (= ?x none))"), "(none)");
  EXPECT_EQ(all("(*-> (fail) (true))"), "nil");
}

TEST_F(Control, Once) {
  EXPECT_EQ(values("?x", "(once (p ?x))"), "(1)");
  EXPECT_EQ(all("(once (fail))"), "nil");
}

TEST_F(Control, Ignore) {
  EXPECT_EQ(values("?x", "(ignore (p ?x))"), "(1)");
  EXPECT_EQ(all("(ignore (fail))"), "(nil)");
}

TEST_F(Control, CallWithExtraArguments) {
  EXPECT_EQ(values("?x", "(call (p ?x))"), "(1 2 3)");
  EXPECT_EQ(values("?x", "(call (p) ?x)"), "(1 2 3)");
  EXPECT_EQ(values("?x", "(and (= ?g (member ?x)) (call ?g (a b)))"), "(a b)");
  EXPECT_EQ(values("?x", "(and (= ?g (p ?x)) (call ?g))"), "(1 2 3)");
  EXPECT_EQ(values("?x", "(and (= ?g (p ?x)) ?g)"), "(1 2 3)");
}

TEST_F(Control, TrueFail) {
  EXPECT_EQ(all("(true)"), "(nil)");
  EXPECT_EQ(all("(fail)"), "nil");
  EXPECT_EQ(all("(false)"), "nil");
  EXPECT_EQ(all("true"), "(nil)");
}

TEST_F(Control, CutInRuleCommitsToClauseAndEarlierGoals) {
  EXPECT_EQ(values("?x", "(first-p ?x)"), "(1)");
  EXPECT_EQ(values("?y", "(cut-then-more ?x ?y)"), "(1 2 3)");
  EXPECT_EQ(values("?m", "(max-of 5 3 ?m)"), "(5)");
  EXPECT_EQ(values("?m", "(max-of 2 3 ?m)"), "(3)");
  EXPECT_EQ(values("?c", "(classify 1 ?c)"), "(small)");
  EXPECT_EQ(values("?c", "(classify 5 ?c)"), "(big)");
}

TEST_F(Control, CutIsLocalToTheCallingRule) {
  // first-p cuts its own alternatives, not those of the caller's p.
  EXPECT_EQ(values("?y", "(and (p ?y) (first-p ?x))"), "(1 2 3)");
}

TEST_F(Control, CutInsideOrCutsTheClause) { EXPECT_EQ(values("?x", "(cut-in-or ?x)"), "(1)"); }

TEST_F(Control, CutInsideThenCutsTheClause) { EXPECT_EQ(values("?x", "(cut-in-then ?x)"), "(1)"); }

TEST_F(Control, CutInsideThnotIsLocal) {
  // The cut commits q to 2, so (== 2 3) fails and the thnot holds for every p.
  EXPECT_EQ(values("?x", "(cut-in-not ?x)"), "(1 2 3)");
}

TEST_F(Control, CutInsideCallAndOnceIsLocal) {
  EXPECT_EQ(values("?x", "(cut-in-call ?x)"), "(1 100)");
  EXPECT_EQ(values("?x", "(cut-in-once ?x)"), "(50)");
}

TEST_F(Control, CutInQueryIsLocalToTheQuery) {
  EXPECT_EQ(values("?x", "(and (p ?x) (cut))"), "(1)");
  EXPECT_EQ(values("?x", "(or (and (p ?x) (cut)) (= ?x 9))"), "(1)");
  EXPECT_EQ(all("cut"), "(nil)");
}

TEST_F(Control, BadGoalsAreErrors) {
  EXPECT_NE(query_error("(and 42)").find("42 is not a callable goal"), std::string::npos);
  EXPECT_NE(query_error("(call ?g)").find("unbound variable"), std::string::npos);
}

}  // namespace
}  // namespace arplan
