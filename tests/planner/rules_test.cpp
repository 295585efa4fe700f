// Transformation rules without a simulator: def-transformation-rule's errors at the user's
// file:line:col, and a bad definition defining nothing; apply-transformation-rule on a flaw of a
// small greeting plan (applied, not applicable, failed); the plan layer's parts a rule's output
// relies on: replace-task-code :matching, a replaced goal task recording its goal, %match-code
// seeing through quotes, and (a location (pose P)).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "embedding/interpreter.hpp"
#include "learning/arplace_lisp.hpp"
#include "plans/plans.hpp"
#include "reasoning/planner/planner.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::testing {
namespace {

// A plan whose one goal greets a designator, a flaw that finds the greeting, and the log the
// goal's methods write.
constexpr const char* kGreetingPlan = R"(
(defvar *log* nil)
(def-goal (achieve (greeted ?who)) (push (list ?who) *log*))
(def-goal (achieve (greeted ?who ?how)) (push (list ?who ?how) *log*))
(def-top-level-plan greet ()
  (let ((alice (an object (name alice))))
    (achieve `(greeted ,alice))))
(def-behavior-flaw plain-greeting :specializes performance-flaw
  :flaw (task-goal ?task (achieve (greeted ?who))))
)";

class TransformationRules : public ::testing::Test {
 protected:
  Interpreter lisp;

  void SetUp() override {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    learning::install_arplace_lisp(lisp.runtime());
    planner::install_planner(lisp.runtime());
    lisp.eval(kGreetingPlan, "greet.rpl");
  }

  std::string eval(const std::string& code, const std::string& file = "<string>") {
    return lisp.print(lisp.eval(code, file));
  }
  // The message of the error CODE signals, or "no error".
  std::string error_of(const std::string& code, const std::string& file = "user.rpl") {
    try {
      lisp.eval(code, file);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
  // Runs the plan and returns the flaw it shows.
  void find_the_flaw() {
    eval("(greet)");
    eval("(defparameter *flaws* (find-flaws 'plain-greeting))");
    ASSERT_EQ(eval("(length *flaws*)"), "1");
    eval("(defparameter *flaw* (first *flaws*))");
  }
};

// A definition's text after two blank lines and two spaces, so its place is user.rpl:3:3.
std::string placed(const std::string& definition) { return "\n\n  " + definition; }

TEST_F(TransformationRules, ABadDefinitionNamesItsPlaceSaysWhatWasExpectedAndDefinesNothing) {
  const std::string fine = ":input ((?t (achieve (greeted ?x)))) :output ((?t (achieve ?x)))";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"(def-transformation-rule bad :fixes no-such-flaw " + fine + ")",
       "def-transformation-rule bad: no-such-flaw is not a behaviour flaw class (the classes: "
       "behavior-flaw detected-flaw"},
      {"(def-transformation-rule bad :fixes plain-greeting :output ((?t 1)))",
       "def-transformation-rule bad: expected :input"},
      {"(def-transformation-rule bad :fixes plain-greeting :input ((?t (achieve ?x))))",
       "def-transformation-rule bad: expected :output"},
      {"(def-transformation-rule bad :input ((?t (achieve ?x))) :output ((?t 1)))",
       "def-transformation-rule bad: expected :fixes"},
      {"(def-transformation-rule bad :fixes plain-greeting :input ((?t (achieve ?x)))"
       " :output ((?u (achieve ?x))))",
       "def-transformation-rule bad: :output names ?u, which is not a task of :input (?t)"},
      {"(def-transformation-rule bad :fixes plain-greeting :input ((?t (achieve ?x)))"
       " :output ((?t (achieve ?x)) (?t (achieve (greeted ?x)))))",
       "def-transformation-rule bad: :output gives ?t new code twice"},
      {"(def-transformation-rule bad :fixes plain-greeting :where (and (task ?t) 42) " + fine + ")",
       "def-transformation-rule bad: a malformed :where query: 42 is not a goal (PREDICATE "
       "ARGUMENT...)"},
      {"(def-transformation-rule bad :fixes plain-greeting :where nil " + fine + ")",
       "def-transformation-rule bad: a malformed :where query: nil is not a goal"},
      {"(def-transformation-rule bad :fixes plain-greeting :input nil :output ((?t 1)))",
       "def-transformation-rule bad: :input needs a list of (?TASK SCHEMA): a task variable and "
       "a code pattern, not nil"},
      {"(def-transformation-rule bad :fixes plain-greeting :input ((t (achieve ?x)))"
       " :output ((?t 1)))",
       "def-transformation-rule bad: :input: (t (achieve ?x)) is not (?TASK SCHEMA)"},
      {"(def-transformation-rule bad :fixes plain-greeting :input ((?t (achieve ?x)) . 3)"
       " :output ((?t 1)))",
       "def-transformation-rule bad: :input needs a list of (?TASK SCHEMA): a task variable and "
       "a code pattern, not ((?t (achieve ?x)) . 3)"},
      {"(def-transformation-rule bad :fixes plain-greeting :input ((?t (achieve ?x)))"
       " :output ((?t)))",
       "def-transformation-rule bad: :output: (?t) is not (?TASK CODE): a task of :input and its "
       "new code"},
      {"(def-transformation-rule bad :fixes plain-greeting :transformation ((x 1)) " + fine + ")",
       "def-transformation-rule bad: :transformation: (x 1) is not (?VARIABLE FORM)"},
      {"(def-transformation-rule bad :fixes plain-greeting :transformation 5 " + fine + ")",
       "def-transformation-rule bad: :transformation needs a list of (?VARIABLE FORM), not 5"},
      {"(def-transformation-rule bad :fix plain-greeting " + fine + ")",
       "def-transformation-rule bad: :fix is not an option (expected :fixes, :where, :input, "
       ":transformation or :output)"},
      {"(def-transformation-rule bad :fixes plain-greeting :fixes collision-flaw " + fine + ")",
       "def-transformation-rule bad: :fixes is given twice"},
      {"(def-transformation-rule bad :fixes plain-greeting " + fine + " :where)",
       "def-transformation-rule bad: :where needs a value"},
      {"(def-transformation-rule :bad :fixes plain-greeting " + fine + ")",
       "def-transformation-rule :bad: the name must be a symbol, not nil or a keyword"},
  };
  for (const auto& [definition, expected] : cases) {
    const std::string message = error_of(placed(definition));
    EXPECT_NE(message.find("user.rpl:3:3"), std::string::npos) << definition << "\n" << message;
    EXPECT_NE(message.find(expected), std::string::npos) << definition << "\n" << message;
  }
  EXPECT_EQ(eval("(member 'bad (transformation-rules))"), "nil");
}

TEST_F(TransformationRules, ABadRedefinitionKeepsTheRuleAsItWas) {
  eval(
      "(def-transformation-rule warm :fixes plain-greeting"
      "  :input ((?task (achieve (greeted ?p)))) :output ((?task (achieve `(greeted ,?p :w)))))",
      "user.rpl");
  EXPECT_EQ(eval("(transformation-rule-source 'warm)"), "\"user.rpl:1:1\"");
  EXPECT_NE(error_of("(def-transformation-rule warm :fixes collision-flaw :input ((?task x)))"),
            "no error");
  EXPECT_EQ(eval("(transformation-rule-fixes 'warm)"), "plain-greeting");
  EXPECT_EQ(eval("(list (count 'warm (transformation-rules)) (last (transformation-rules)))"),
            "(1 (warm))");
}

TEST_F(TransformationRules, AnAppliedRuleGivesReplacementsThatRunWithTheNodesDesignators) {
  eval(R"((def-transformation-rule greet-warmly
            :fixes plain-greeting
            :where (task-path ?task ?where-path)
            :input ((?task (achieve (greeted ?person))))
            :transformation ((?how (if (eq ?who 'alice) :warmly :politely))
                             (?depth (length ?where-path)))
            :output ((?task (achieve `(greeted ,?person (,?how ,?depth)))))))",
       "user.rpl");
  find_the_flaw();
  EXPECT_EQ(eval("(rules-fixing *flaw*)"), "(greet-warmly)");
  eval("(defparameter *outcome* (apply-transformation-rule 'greet-warmly *flaw*))");
  EXPECT_EQ(eval("*outcome*"),
            "(:status :applied :replacements ((:path ((goal (achieve (greeted alice))) "
            "(top-level greet)) :code (achieve `(greeted ,?person (:warmly 2))) :matching (achieve "
            "(greeted ?person)) :task 2)))");
  EXPECT_EQ(eval("(%code-replacements)"), "nil") << "applying installs nothing";
  eval("(setq *log* nil) (install-replacements (getf *outcome* :replacements)) (greet)");
  // ?person is the designator this run made, not the name the trace printed.
  EXPECT_EQ(eval("(length *log*)"), "1");
  EXPECT_EQ(eval("(designator-p (first (first *log*)))"), "t");
  EXPECT_EQ(eval("(rest (first *log*))"), "((:warmly 2))");
}

// Where the output's code is data (quoted, or in a backquote outside a comma), a computed
// ?variable stands for its value itself; where it is evaluated, for a literal of it.
TEST_F(TransformationRules, ComputedValuesInQuotedCodeAreTheValuesThemselves) {
  eval(
      "(def-transformation-rule quoted :fixes plain-greeting"
      "  :input ((?task (achieve (greeted ?person))))"
      "  :transformation ((?how 'politely) (?pair (list 1 'two)))"
      "  :output ((?task (achieve `(greeted ,?person (?how ?pair ,?how ,?pair ,@?pair))))))"
      "(def-transformation-rule plain-quote :fixes plain-greeting"
      "  :input ((?task (achieve (greeted ?person))))"
      "  :transformation ((?how 'politely))"
      "  :output ((?task (achieve '(greeted somebody ?how)))))");
  find_the_flaw();
  eval("(defparameter *quoted* (apply-transformation-rule 'quoted *flaw*))");
  EXPECT_EQ(eval("(getf (first (getf *quoted* :replacements)) :code)"),
            "(achieve `(greeted ,?person (politely (1 two) ,'politely ,'(1 two) ,@'(1 two))))");
  EXPECT_EQ(eval("(getf (first (getf (apply-transformation-rule 'plain-quote *flaw*)"
                 " :replacements)) :code)"),
            "(achieve '(greeted somebody politely))");
  eval("(setq *log* nil) (install-replacements (getf *quoted* :replacements)) (greet)");
  EXPECT_EQ(eval("(rest (first *log*))"), "((politely (1 two) politely (1 two) 1 two))");
}

TEST_F(TransformationRules, ARuleWhoseSchemaMatchesNothingIsNotApplicable) {
  eval(
      "(def-transformation-rule wave :fixes plain-greeting"
      "  :input ((?task (achieve (waved ?p)))) :output ((?task (achieve `(waved ,?p :twice)))))"
      "(def-transformation-rule elsewhere :fixes collision-flaw"
      "  :input ((?task (achieve (greeted ?p)))) :output ((?task nil)))"
      "(def-transformation-rule no-answer :fixes plain-greeting :where (task-path ?task 42)"
      "  :input ((?task (achieve (greeted ?p)))) :output ((?task nil)))"
      "(def-transformation-rule unbound :fixes plain-greeting"
      "  :input ((?other (achieve (greeted ?p)))) :output ((?other nil)))");
  find_the_flaw();
  EXPECT_EQ(eval("(apply-transformation-rule 'wave *flaw*)"),
            "(:status :not-applicable :reason \"the code of task 2, (achieve '(greeted alice)), "
            "does not match (achieve (waved ?p))\")");
  EXPECT_EQ(eval("(apply-transformation-rule 'elsewhere *flaw*)"),
            "(:status :not-applicable :reason \"it fixes collision-flaw, and the flaw is a "
            "plain-greeting\")");
  EXPECT_EQ(eval("(apply-transformation-rule 'no-answer *flaw*)"),
            "(:status :not-applicable :reason \"its :where query has no answer\")");
  EXPECT_EQ(eval("(apply-transformation-rule 'unbound *flaw*)"),
            "(:status :not-applicable :reason \"the flaw does not bind ?other\")");
  EXPECT_NE(error_of("(apply-transformation-rule 'no-such-rule *flaw*)")
                .find("apply-transformation-rule: no-such-rule is not a transformation rule"),
            std::string::npos);
}

// A node runs one replacement: a rule whose schema matches the code an earlier rule gave a node
// would replace that code and, matched against the node's own code in later runs, silently run
// the node's original goal again (or fail). It is not applicable.
TEST_F(TransformationRules, ARuleDoesNotRewriteAnEarlierRulesReplacement) {
  eval(
      "(def-transformation-rule warm :fixes plain-greeting"
      "  :input ((?task (achieve (greeted ?person))))"
      "  :output ((?task (achieve `(greeted ,?person :warmly)))))"
      "(def-transformation-rule wrap :fixes plain-greeting"
      "  :input ((?task (achieve ?goal)))"
      "  :output ((?task (progn (push :wrapped *log*) (achieve ?goal)))))");
  find_the_flaw();
  eval("(install-replacements (getf (apply-transformation-rule 'warm *flaw*) :replacements))");
  find_the_flaw();
  EXPECT_EQ(eval("(apply-transformation-rule 'wrap *flaw*)"),
            "(:status :not-applicable :reason \"task 2 runs a replacement already, which this "
            "rule's would discard: a rule rewrites a node's own code, not an earlier rule's\")");
  EXPECT_EQ(eval("(apply-transformation-rule 'warm *flaw*)"),
            "(:status :not-applicable :reason \"task 2 runs a replacement already, which does not "
            "match (achieve (greeted ?person))\")");
}

TEST_F(TransformationRules, ATransformationThatSignalsAnErrorFails) {
  eval(
      "\n(def-transformation-rule broken :fixes plain-greeting"
      "  :input ((?task (achieve (greeted ?p))))"
      "  :transformation ((?how (error \"no way to greet ~a\" ?who)))"
      "  :output ((?task (achieve `(greeted ,?p ,?how)))))",
      "user.rpl");
  find_the_flaw();
  EXPECT_EQ(eval("(apply-transformation-rule 'broken *flaw*)"),
            "(:status :failed :reason \"user.rpl:2:1: its transformation failed: no way to greet "
            "alice\")");
  eval(
      "(def-transformation-rule misspelt :fixes plain-greeting :where (task-paht ?task ?p)"
      "  :input ((?task (achieve (greeted ?person)))) :output ((?task nil)))",
      "other.rpl");
  EXPECT_EQ(eval("(apply-transformation-rule 'misspelt *flaw*)"),
            "(:status :failed :reason \"other.rpl:1:1: its :where query failed: Prolog: undefined "
            "predicate task-paht/2\")");
}

TEST_F(TransformationRules, AnOutputThatWouldCarryADesignatorFails) {
  eval(
      "(def-transformation-rule by-designator :fixes plain-greeting"
      "  :input ((?task (achieve (greeted ?p))))"
      "  :transformation ((?how (an object (name bob))))"
      "  :output ((?task (achieve `(greeted ,?p ,?how)))))",
      "user.rpl");
  find_the_flaw();
  const std::string outcome = eval("(apply-transformation-rule 'by-designator *flaw*)");
  EXPECT_EQ(outcome.rfind("(:status :failed :reason \"user.rpl:1:1: ?how in :output holds "
                          "#<designator",
                          0),
            0u)
      << outcome;
  EXPECT_NE(outcome.find("which a plan file cannot hold"), std::string::npos) << outcome;
}

TEST_F(TransformationRules, AMatchingReplacementBindsTheSchemaFromTheReplacedCode) {
  eval(
      "(replace-task-code '((goal (achieve (greeted alice))) (top-level greet))"
      "  '(achieve `(greeted ,?who :warmly)) :matching '(achieve (greeted ?who)))"
      "(greet)");
  EXPECT_EQ(eval("(designator-p (first (first *log*)))"), "t");
  EXPECT_EQ(eval("(desig-prop-value (first (first *log*)) 'name)"), "alice");
  EXPECT_EQ(eval("(rest (first *log*))"), "(:warmly)");
}

TEST_F(TransformationRules, AReplacedGoalTaskStillRecordsItsGoal) {
  eval(
      "(replace-task-code '((goal (achieve (greeted alice))) (top-level greet))"
      "  '(achieve `(greeted ,?who :warmly)) :matching '(achieve (greeted ?who)))"
      "(greet)");
  EXPECT_EQ(eval("(mapcar #'cdr (force-ll (prolog '(task-goal ?t ?g))))"),
            "(((?g achieve (greeted alice))) ((?g achieve (greeted alice :warmly))))");
  EXPECT_EQ(eval("(mapcar #'flaw-tasks (find-flaws 'plain-greeting))"), "((2))");
  // Without :matching too.
  eval(
      "(clear-code-replacements)"
      "(replace-task-code '((goal (achieve (greeted alice))) (top-level greet)) '(achieve "
      "'(greeted bob)))"
      "(greet)");
  EXPECT_EQ(eval("(force-ll (prolog '(task-goal 2 ?g)))"), "(((?g achieve (greeted alice))))");
}

TEST_F(TransformationRules, AReplacementWhoseSchemaDoesNotMatchTheCodeFailsTheTask) {
  eval(
      "(replace-task-code '((goal (achieve (greeted alice))) (top-level greet))"
      "  '(achieve `(greeted ,?who :warmly)) :matching '(achieve (greeted ?who ?how)))");
  const std::string message = error_of("(greet)");
  EXPECT_NE(message.find("the replacement at ((goal (achieve (greeted alice))) (top-level greet)) "
                         "expects code matching (achieve (greeted ?who ?how)), not (achieve "
                         "'(greeted alice))"),
            std::string::npos)
      << message;
}

TEST_F(TransformationRules, MatchingCodeSeesThroughQuotes) {
  EXPECT_EQ(eval("(%match-code '(achieve (greeted ?x)) '(achieve '(greeted 1)))"), "((?x . 1))");
  EXPECT_EQ(eval("(%match-code '(achieve (greeted ?x)) '(achieve (greeted 1)))"), "((?x . 1))");
  EXPECT_EQ(eval("(%match-code '(achieve '(greeted ?x)) '(achieve '(greeted 1)))"), "((?x . 1))");
  EXPECT_EQ(eval("(%match-code '(f ?x) '(f 'a))"), "((?x . a))");
  EXPECT_EQ(eval("(%match-code '(f ?x ?x) '(f 'a 'b))"), ":no-match");
  EXPECT_EQ(eval("(%match-code '(achieve (greeted ?x)) '(achieve '(greeted 1 2)))"), ":no-match");
  EXPECT_EQ(eval("(%match-code '(f ?x) '(f 1) :no-match)"), ":no-match");
}

TEST_F(TransformationRules, ALocationGivenAsAPoseIsThatPose) {
  EXPECT_EQ(eval("(reference (a location (pose '(1 2 3))))"), "(1 2 3)");
  EXPECT_EQ(eval("(reference (a location (pose '(0.0 -0.475 1.5707963267948966))))"),
            "(0.0 -0.475 1.5707963267948966)");
  for (const char* pose : {"'(1 2)", "5", "'(1 a 2)", "'(1 2 3 4)", "'(1 2 . 3)"}) {
    const std::string code = std::string("(handler-case (reference (a location (pose ") + pose +
                             "))) (designator-error (e) (princ-to-string e)))";
    const std::string message = eval(code);
    EXPECT_NE(message.find("is not (x y theta)"), std::string::npos) << pose << ": " << message;
  }
}

// A report's strings may hold any character an error message does, and its lists may be
// empty; the JSON stays JSON and its lists stay arrays.
TEST_F(TransformationRules, TheReportsJsonEscapesControlCharactersAndKeepsEmptyListsArrays) {
  const std::string text = lisp.to_string(lisp.eval(
      "(planning-report-json (list :plan 'greet :stopped :max-iterations :replacements nil"
      "  :iterations nil :original (list :durations nil :statuses nil)"
      "  :reason (format nil \"a~cb~cc\\\"d\" (code-char 9) (code-char 13))))"));
  const nlohmann::json report = nlohmann::json::parse(text);
  EXPECT_EQ(report["reason"], "a\tb\rc\"d");
  EXPECT_EQ(report["replacements"], nlohmann::json::array());
  EXPECT_EQ(report["iterations"], nlohmann::json::array());
  EXPECT_EQ(report["original"]["durations"], nlohmann::json::array());
  EXPECT_EQ(report["stopped"], "max-iterations");
}

TEST_F(TransformationRules, PlanningWithoutAWorldOrOnSomethingElseIsAClearError) {
  EXPECT_NE(error_of("(plan-transformationally 'no-such-plan)")
                .find("plan-transformationally: no-such-plan is not a top-level plan (the plans:"),
            std::string::npos);
  EXPECT_NE(error_of("(plan-transformationally 'greet)")
                .find("plan-transformationally: there is no world to project in; (use-world "
                      "FILE) first"),
            std::string::npos);
}

}  // namespace
}  // namespace arplan::testing
