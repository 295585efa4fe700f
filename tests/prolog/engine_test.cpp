// The solver as a machine: lazy answers, proof depth without C recursion, the depth limit,
// memory reclaimed on backtracking, garbage collection during queries, re-entrancy.
#include <sys/resource.h>

#include "reasoning/prolog/machine.hpp"
#include "tests/prolog/prolog_fixture.hpp"

namespace arplan {
namespace {

class Engine : public PrologTest {
 protected:
  Engine() {
    lisp.eval(R"((defvar *calls* 0)
      (defun note (x) (setq *calls* (+ *calls* 1)) x)
      (def-fact-group engine-rules ()
        (<- (count-down 0))
        (<- (count-down ?n) (> ?n 0) (is ?m (- ?n 1)) (count-down ?m))
        (<- (count-down-lisp 0))
        (<- (count-down-lisp ?n) (> ?n 0) (lisp-fun - ?n 1 ?m) (count-down-lisp ?m))
        (<- (non-tail 0))
        (<- (non-tail ?n) (> ?n 0) (is ?m (- ?n 1)) (non-tail ?m) (true))
        (<- (forever) (forever))
        (<- (deep ?n) (deep (s ?n)))
        (<- (make-list 0 nil))
        (<- (make-list ?n (?n . ?t)) (> ?n 0) (is ?m (- ?n 1)) (make-list ?m ?t))))");
  }
};

TEST_F(Engine, AnswersAreComputedOnlyWhenAsked) {
  lisp.eval("(defvar *answers* (prolog '(and (member ?x (1 2 3)) (lisp-fun note ?x ?y))))");
  EXPECT_EQ(ev("*calls*"), "1");  // the first answer only
  EXPECT_EQ(ev("(lazy-car *answers*)"), "((?x . 1) (?y . 1))");
  EXPECT_EQ(ev("*calls*"), "1");
  EXPECT_EQ(ev("(lazy-car (lazy-cdr *answers*))"), "((?x . 2) (?y . 2))");
  EXPECT_EQ(ev("*calls*"), "2");
  EXPECT_EQ(ev("(lazy-car (lazy-cdr *answers*))"), "((?x . 2) (?y . 2))");  // memoised
  EXPECT_EQ(ev("*calls*"), "2");
  EXPECT_EQ(ev("(length (force-ll *answers*))"), "3");
  EXPECT_EQ(ev("*calls*"), "3");
  EXPECT_EQ(ev("(lazy-cdr (lazy-cdr (lazy-cdr *answers*)))"), "nil");
}

TEST_F(Engine, InfiniteGeneratorsAreFineLazily) {
  EXPECT_EQ(ev("(lazy-car (lazy-cdr (lazy-cdr (prolog '(between 1 inf ?x)))))"), "((?x . 3))");
}

TEST_F(Engine, NoSolutionsIsNil) {
  EXPECT_EQ(ev("(prolog '(fail))"), "nil");
  EXPECT_EQ(ev("(force-ll nil)"), "nil");
  EXPECT_EQ(ev("(lazy-car nil)"), "nil");
}

TEST_F(Engine, InterleavedQueries) {
  lisp.eval("(defvar *a* (prolog '(member ?x (1 2 3))))");
  lisp.eval("(defvar *b* (prolog '(member ?y (a b))))");
  EXPECT_EQ(ev("(list (lazy-car (lazy-cdr *a*)) (lazy-car (lazy-cdr *b*)) (force-ll *a*))"),
            "(((?x . 2)) ((?y . b)) (((?x . 1)) ((?x . 2)) ((?x . 3))))");
}

TEST_F(Engine, NestedQueriesFromLisp) {
  lisp.eval("(defun inner-count (n) (length (force-ll (prolog `(between 1 ,n ?z)))))");
  EXPECT_EQ(values("?c", "(and (member ?n (2 3)) (lisp-fun inner-count ?n ?c))"), "(2 3)");
}

TEST_F(Engine, MillionDeepRecursionSucceeds) {
  EXPECT_EQ(all("(count-down 1000000)"), "(nil)");
  EXPECT_EQ(all("(count-down-lisp 1000000)"), "(nil)");
  EXPECT_EQ(all("(non-tail 1000000)"), "(nil)");
}

TEST_F(Engine, DeepStructuresNeedNoCStack) {
  EXPECT_EQ(values("?n", "(and (make-list 200000 ?l) (length ?l ?n))"), "(200000)");
  EXPECT_TRUE(
      proves("(and (make-list 100000 ?l) (make-list 100000 ?m) (identical ?l ?m) (= ?l ?m))"));
}

TEST_F(Engine, InfiniteRecursionHitsTheDepthLimit) {
  std::string e = query_error("(forever)");
  EXPECT_NE(e.find("stack-exhausted: Prolog: proof depth limit of 3000000 exceeded in forever/0"),
            std::string::npos)
      << e;
  e = error_message("(prolog '(deep 0) :depth-limit 1000)");
  EXPECT_NE(e.find("depth limit of 1000 exceeded in deep/1"), std::string::npos) << e;
  e = error_message("(let ((*prolog-depth-limit* 500)) (prolog '(non-tail 1000)))");
  EXPECT_NE(e.find("limit of 500"), std::string::npos) << e;
  // The interpreter is fine afterwards.
  EXPECT_EQ(all("(count-down 10)"), "(nil)");
}

TEST_F(Engine, AbandonedQueryCannotBeResumed) {
  lisp.eval("(defun fail-on-2 (x) (if (= x 2) (error \"two\") x))");
  lisp.eval("(defvar *q* (prolog '(and (member ?x (1 2 3)) (lisp-fun fail-on-2 ?x ?y))))");
  EXPECT_EQ(error_message("(lazy-cdr *q*)"), "simple-error: two");
  EXPECT_NE(error_message("(lazy-cdr *q*)").find("abandoned"), std::string::npos);
}

TEST_F(Engine, ForcingAQueryFromInsideItselfIsAnError) {
  lisp.eval("(defvar *self* nil)");
  lisp.eval("(defun force-self (x) (force-ll *self*) x)");
  lisp.eval("(setq *self* (prolog '(member ?x (1 2))))");
  lisp.eval("(setq *self* (prolog '(and (member ?x (1 2 3)) (lisp-fun force-self ?x ?y))))");
  EXPECT_NE(error_message("(force-ll *self*)").find("forced from inside the same query"),
            std::string::npos);
}

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

TEST_F(Engine, MemoryStaysFlatOverAFailureDrivenLoop) {
  lisp.eval("(prolog '(and (between 1 20000 ?i) (make-list 50 ?l) (fail)))");
  long before = peak_rss_kb();
  // 100,000 iterations that each build a 50-element list: without reclaiming on
  // backtracking that is over 200 MB of cells and frames.
  lisp.eval("(prolog '(and (between 1 100000 ?i) (make-list 50 ?l) (fail)))");
  long after = peak_rss_kb();
  EXPECT_LT(after - before, 20 * 1024) << before << " -> " << after << " KB";
}

TEST_F(Engine, GarbageCollectionDuringQueriesKeepsTermsAlive) {
  // Fresh strings from Lisp live only in the solver's store while the loop allocates enough
  // to collect many times.
  lisp.eval("(defun garbage (n) (dotimes (i 2000) (make-string 100)) (format nil \"s~a\" n))");
  EXPECT_EQ(values("?l", "(findall ?s (and (between 1 300 ?i) (lisp-fun garbage ?i ?s)) ?l)"),
            ev("(list (loop for i from 1 to 300 collect (format nil \"s~a\" i)))"));
  lisp.eval("(defvar *lazy* (prolog '(and (between 1 50 ?i) (lisp-fun garbage ?i ?s))))");
  lisp.eval("(dotimes (i 20000) (make-string 200))");
  EXPECT_EQ(ev("(cdr (assoc '?s (lazy-car (lazy-cdr *lazy*))))"), "\"s2\"");
}

TEST_F(Engine, InferencesAreCounted) {
  uint64_t before = prolog::Machine::inferences;
  lisp.eval("(prolog '(count-down 100))");
  EXPECT_GE(prolog::Machine::inferences - before, 100u);
  EXPECT_EQ(ev("(integerp (prolog-inferences))"), "t");
}

}  // namespace
}  // namespace arplan
