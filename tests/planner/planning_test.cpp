// Transformational planning on the paper's two-cup task in the kitchen: Listing 1's flaw fixed
// by merge-pick-up-locations, the planning loop over 10 seeds (its result, its stopping, the
// candidates it rejects and why), the transformed plan's text projecting in a fresh interpreter
// exactly as the planner did, the JSON report, and the plan-layer and simulator parts the loop
// stands on: entity-picked-up from a given place and projection-seed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "embedding/interpreter.hpp"
#include "learning/arplace_lisp.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "plans/trace_io.hpp"
#include "reasoning/planner/planner.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "sim/projection.hpp"
#include "sim/world_file.hpp"

namespace arplan::testing {
namespace {

std::string source_file(const std::string& relative) {
  return std::string(ARPLAN_SOURCE_DIR) + "/" + relative;
}

const sim::WorldSpec& kitchen() {
  static const sim::WorldSpec world =
      sim::load_world_file(source_file("examples/worlds/kitchen.rpl"));
  return world;
}

// An interpreter as rpl sets one up after (use-world "examples/worlds/kitchen.rpl" SEED).
class Projecting {
 public:
  explicit Projecting(uint64_t seed = 1) {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    learning::install_arplace_lisp(lisp.runtime());
    planner::install_planner(lisp.runtime());
    sim::install_projection(lisp.runtime(), kitchen(), seed);
  }
  std::string eval(const std::string& code, const std::string& file = "<string>") {
    return lisp.print(lisp.eval(code, file));
  }
  double number(const std::string& code) { return lisp.to_real(lisp.eval(code)); }
  std::string error_of(const std::string& code) {
    try {
      lisp.eval(code, "user.rpl");
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
  std::string trace() {
    return plans::trace_to_jsonl(plans::PlanRuntime::of(lisp.runtime()).live_trace());
  }
  Interpreter lisp;
};

class TwoCups : public ::testing::Test {
 protected:
  Projecting p;
  void SetUp() override { p.lisp.load_file(source_file("examples/pick-two-cups.rpl")); }
  std::string eval(const std::string& code) { return p.eval(code); }
  double number(const std::string& code) { return p.number(code); }
  // Plans with OPTIONS, the report in *r*.
  void plan(const std::string& options = "") {
    eval("(defparameter *r* (plan-transformationally 'pick-two-cups " + options + "))");
  }
};

constexpr const char* kJointPlace = "(0.0 -0.475 1.5707963267948966)";

// Each grasp's object and arm, and the place its at-location resolved to (as the trace keeps it).
constexpr const char* kGraspPlaces =
    "(mapcar (lambda (a) (mapcar (lambda (v) (cdr (assoc v a))) '(?o ?arm ?s)))"
    "  (force-ll (prolog '(and (task-goal ?t (achieve (object-in-hand ?o ?arm)))"
    "                          (task-location-designator ?t ?d)"
    "                          (designator-solution ?d :location ?description ?s)))))";

TEST_F(TwoCups, MergePickUpLocationsFixesListing1sFlaw) {
  eval("(pick-two-cups)");
  eval(
      "(defparameter *outcome* (apply-transformation-rule 'merge-pick-up-locations"
      "  (first (find-flaws :live 'unoptimized-locations))))");
  EXPECT_EQ(eval("(getf *outcome* :status)"), ":applied");
  EXPECT_EQ(eval("(getf *outcome* :replacements)"),
            std::string("((:path ((goal (achieve (entity-picked-up cup-1))) (top-level "
                        "pick-two-cups)) :code (achieve `(entity-picked-up ,?cup-1 :left ,(a "
                        "location (pose '") +
                kJointPlace +
                ")))) :matching (achieve (entity-picked-up ?cup-1)) :task 4) (:path ((goal "
                "(achieve (entity-picked-up cup-2))) (top-level pick-two-cups)) :code (achieve "
                "`(entity-picked-up ,?cup-2 :right ,(a location (pose '" +
                kJointPlace + ")))) :matching (achieve (entity-picked-up ?cup-2)) :task 10))");
  const double before = number("(sim-time)");
  eval("(install-replacements (getf *outcome* :replacements)) (pick-two-cups)");
  EXPECT_EQ(eval("(force-ll (prolog '(task-outcome 1 ?s)))"), "(((?s . :succeeded)))");
  // Both grasps from the one place, each with the arm the joint place assigned.
  EXPECT_EQ(eval(kGraspPlaces),
            "((cup-1 :left (0.0 -0.475 1.570796)) (cup-2 :right (0.0 -0.475 1.570796)))");
  EXPECT_LT(number("(sim-time)"), before - 10);
}

TEST_F(TwoCups, PlanningMergesThePickUpsAndStopsWhenNothingImproves) {
  eval("(defparameter *out* (make-string-output-stream))");
  plan(":seeds 10 :rules '(merge-pick-up-locations) :stream *out*");
  const double before = number("(getf (getf *r* :original) :mean-duration)");
  const double after = number("(getf (getf *r* :best) :mean-duration)");
  EXPECT_GT(before, 48);
  EXPECT_LT(before, 54);
  EXPECT_GT(after, 32);
  EXPECT_LT(after, 38);
  EXPECT_EQ(eval("(list (getf (getf *r* :original) :success-rate) (getf (getf *r* :best) "
                 ":success-rate))"),
            "(1.0 1.0)");
  EXPECT_EQ(eval("(getf *r* :stopped)"), ":no-improvement");
  EXPECT_EQ(eval("(mapcar (lambda (i) (getf i :applied)) (getf *r* :iterations))"),
            "(merge-pick-up-locations nil)");
  EXPECT_EQ(eval("(mapcar (lambda (r) (list (getf r :rule) (getf r :task))) (getf *r* "
                 ":replacements))"),
            "((merge-pick-up-locations 4) (merge-pick-up-locations 10))");
  EXPECT_EQ(eval("(length (getf (getf *r* :best) :durations))"), "10");
  EXPECT_EQ(eval("(getf *r* :projections)"), "20");
  // The second iteration finds the flaw again (the replaced tasks still stand for their goals),
  // and the rule no longer matches the code it wrote.
  EXPECT_EQ(eval("(mapcar (lambda (c) (getf c :status)) (getf (second (getf *r* :iterations)) "
                 ":candidates))"),
            "(:not-applicable)");
  // The best plan is left in place, the seed as it was.
  EXPECT_EQ(eval("(length (%code-replacements))"), "2");
  EXPECT_EQ(eval("(projection-seed)"), "1");
  eval("(pick-two-cups)");
  EXPECT_EQ(number("(sim-time)"), number("(first (getf (getf *r* :best) :durations))"));
  const std::string printed = eval("(get-output-stream-string *out*)");
  EXPECT_NE(printed.find("pick-two-cups, 10 seeds: mean "), std::string::npos) << printed;
  EXPECT_NE(printed.find("applied merge-pick-up-locations: mean "), std::string::npos) << printed;
  EXPECT_NE(printed.find("stopped: no rule improves the plan"), std::string::npos) << printed;
}

TEST_F(TwoCups, NoIterationsAppliesNothing) {
  plan(":max-iterations 0");
  EXPECT_EQ(eval("(list (getf *r* :stopped) (getf *r* :replacements) (getf *r* :iterations) "
                 "(getf *r* :projections))"),
            "(:max-iterations nil nil 10)");
  EXPECT_EQ(eval("(%code-replacements)"), "nil");
  EXPECT_EQ(eval("(transformed-plan-text *r*)"), "\"\"");
}

// A candidate whose code cannot run is rejected with the reason, and the plan is kept as it was.
TEST_F(TwoCups, ARuleWhoseCodeFailsToRunIsRejected) {
  p.eval(
      "(def-transformation-rule call-nowhere :fixes unoptimized-locations"
      "  :input ((?task-1 (achieve (entity-picked-up ?cup))))"
      "  :output ((?task-1 (progn (no-such-function-here) (achieve `(entity-picked-up "
      ",?cup))))))",
      "user.rpl");
  plan(":rules '(call-nowhere)");
  EXPECT_EQ(eval("(list (getf *r* :stopped) (getf *r* :replacements))"), "(:no-improvement nil)");
  const std::string candidate = eval("(first (getf (first (getf *r* :iterations)) :candidates))");
  EXPECT_NE(candidate.find(":status :rejected"), std::string::npos) << candidate;
  EXPECT_NE(candidate.find("its code fails to run (seed 1): "), std::string::npos) << candidate;
  EXPECT_NE(candidate.find("no-such-function-here"), std::string::npos) << candidate;
  EXPECT_EQ(eval("(equal (getf *r* :original) (getf *r* :best))"), "t");
  EXPECT_EQ(eval("(%code-replacements)"), "nil");
}

TEST_F(TwoCups, CandidatesThatFailMoreOftenOrAreSlowerAreRejected) {
  eval(
      "(def-transformation-rule give-up :fixes unoptimized-locations"
      "  :input ((?task-1 (achieve (entity-picked-up ?cup)))) :output ((?task-1 (fail))))"
      "(def-transformation-rule dawdle :fixes unoptimized-locations"
      "  :input ((?task-1 (achieve (entity-picked-up ?cup))))"
      "  :output ((?task-1 (progn (wait-duration 5) (achieve `(entity-picked-up ,?cup))))))");
  plan(":seeds 3 :rules '(give-up dawdle)");
  EXPECT_EQ(eval("(getf *r* :stopped)"), ":no-improvement");
  EXPECT_EQ(eval("(mapcar (lambda (c) (list (getf c :rule) (getf c :status))) (getf (first "
                 "(getf *r* :iterations)) :candidates))"),
            "((give-up :rejected) (dawdle :rejected))");
  const std::string reasons = eval(
      "(mapcar (lambda (c) (getf c :reason)) (getf (first (getf *r* "
      ":iterations)) :candidates))");
  EXPECT_NE(reasons.find("it succeeds less often (0% against 100%)"), std::string::npos) << reasons;
  EXPECT_NE(reasons.find("it is not faster ("), std::string::npos) << reasons;
  EXPECT_EQ(eval("(%code-replacements)"), "nil");
}

// A rule for a parent class fixes its subclasses' flaws; its candidate is tried beside the
// shipped rule's, and the faster one is kept.
TEST_F(TwoCups, ARuleForAParentClassIsTriedOnListing1sFlaw) {
  eval(
      "(def-transformation-rule merge-late :fixes performance-flaw"
      "  :input ((?task-1 (achieve (entity-picked-up ?cup-1)))"
      "          (?task-2 (achieve (entity-picked-up ?cup-2))))"
      "  :transformation ((?place (getf ?optimized-location :pose)))"
      "  :output ((?task-1 (progn (wait-duration 1)"
      "                      (achieve `(entity-picked-up ,?cup-1 :left ,(a location (pose "
      "?place))))))"
      "           (?task-2 (achieve `(entity-picked-up ,?cup-2 :right ,(a location (pose "
      "?place)))))))");
  plan(":seeds 3 :rules '(merge-pick-up-locations merge-late)");
  EXPECT_EQ(eval("(mapcar (lambda (c) (list (getf c :rule) (getf c :status))) (getf (first "
                 "(getf *r* :iterations)) :candidates))"),
            "((merge-pick-up-locations :accepted) (merge-late :improves))");
  EXPECT_NEAR(number("(- (getf (getf (second (getf (first (getf *r* :iterations)) :candidates)) "
                     ":after) :mean-duration) (getf (getf *r* :best) :mean-duration))"),
              1.0, 1e-6);
  EXPECT_EQ(eval("(remove-duplicates (mapcar (lambda (r) (getf r :rule)) (getf *r* "
                 ":replacements)))"),
            "(merge-pick-up-locations)");
}

// A plan that cannot run under the first seed is an error, and the code tree is left as it was.
TEST_F(TwoCups, APlanThatCannotRunIsAnError) {
  eval("(def-top-level-plan broken () (no-such-step)) (replace-task-code '((top-level other)) 1)");
  const std::string message = p.error_of("(plan-transformationally 'broken)");
  EXPECT_NE(message.find("plan-transformationally: broken cannot run (seed 1): "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("no-such-step"), std::string::npos) << message;
  EXPECT_EQ(eval("(mapcar #'car (%code-replacements))"), "(\"((top-level other))\")");
  EXPECT_EQ(eval("(projection-seed)"), "1");
}

TEST_F(TwoCups, TheTimeoutEndsPlanning) {
  plan(":timeout 0.001");
  EXPECT_EQ(eval("(getf *r* :stopped)"), ":timeout");
  EXPECT_LT(number("(getf *r* :projections)"), 10);
  EXPECT_EQ(eval("(getf *r* :replacements)"), "nil");
}

TEST_F(TwoCups, BadArgumentsAreClearErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"(plan-transformationally 'pick-two-cups :seeds 0)",
       "plan-transformationally: :seeds must be a positive whole number, not 0"},
      {"(plan-transformationally 'pick-two-cups :seeds 2.5)",
       "plan-transformationally: :seeds must be a positive whole number, not 2.5"},
      {"(plan-transformationally 'pick-two-cups :timeout 0)",
       "plan-transformationally: :timeout must be a positive number of seconds, not 0"},
      {"(plan-transformationally 'pick-two-cups :timeout 'soon)",
       "plan-transformationally: :timeout must be a positive number of seconds, not soon"},
      {"(plan-transformationally 'pick-two-cups :max-iterations -1)",
       "plan-transformationally: :max-iterations must be a whole number, not -1"},
      {"(plan-transformationally 'pick-two-cups :rules '(no-such-rule))",
       "plan-transformationally: no-such-rule is not a transformation rule (the rules: "
       "merge-pick-up-locations"},
      {"(plan-transformationally 'pick-two-cups :rules 'merge-pick-up-locations)",
       "plan-transformationally: :rules must be a list of transformation rules, not "
       "merge-pick-up-locations"},
      {"(plan-transformationally 'pick-two-cups :stream 5)",
       "plan-transformationally: :stream must be nil, t or a stream, not 5"},
      {"(plan-transformationally 'pick-one-cup)",
       "plan-transformationally: pick-one-cup is not a top-level plan (the plans: "
       "pick-two-cups)"},
  };
  for (const auto& [code, expected] : cases) {
    const std::string message = p.error_of(code);
    EXPECT_NE(message.find(expected), std::string::npos) << code << "\n" << message;
  }
  EXPECT_EQ(eval("(%code-replacements)"), "nil");
}

// The text the planner hands back, appended to the plan's file and loaded in another
// interpreter, projects every seed to the very durations the report gave.
TEST_F(TwoCups, TheTransformedPlanTextProjectsAsThePlannerDid) {
  plan(":rules '(merge-pick-up-locations)");
  const std::string text = p.lisp.to_string(p.lisp.eval("(transformed-plan-text *r*)"));
  ASSERT_NE(text.find("(replace-task-code"), std::string::npos) << text;
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("transformed-" + std::to_string(::getpid()) + ".rpl");
  {
    std::ifstream original(source_file("examples/pick-two-cups.rpl"));
    std::ofstream out(file);
    out << original.rdbuf() << text;
  }
  const std::string durations =
      "(loop for seed from 1 to 10 collect (progn (projection-seed seed)"
      " (pick-two-cups) (sim-time)))";
  Projecting fresh;
  fresh.lisp.load_file(file.string());
  std::filesystem::remove(file);
  EXPECT_EQ(fresh.eval(durations), eval("(getf (getf *r* :best) :durations)"));
  EXPECT_EQ(fresh.eval("(length (%code-replacements))"), "2");
  // And the original plan, without the text, gives the original durations.
  eval("(clear-code-replacements)");
  EXPECT_EQ(eval(durations), eval("(getf (getf *r* :original) :durations)"));
}

TEST_F(TwoCups, TheReportIsJson) {
  plan(":rules '(merge-pick-up-locations)");
  const std::string text = p.lisp.to_string(p.lisp.eval("(planning-report-json *r*)"));
  const nlohmann::json report = nlohmann::json::parse(text);
  for (const char* key : {"plan", "seeds", "stopped", "original", "best", "replacements",
                          "iterations", "projections", "seconds"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_EQ(report["plan"], "pick-two-cups");
  EXPECT_EQ(report["seeds"], 10);
  EXPECT_EQ(report["stopped"], "no-improvement");
  EXPECT_EQ(report["projections"], 20);
  for (const char* evaluation : {"original", "best"}) {
    const nlohmann::json& e = report[evaluation];
    ASSERT_EQ(e["durations"].size(), 10u) << evaluation;
    ASSERT_EQ(e["statuses"].size(), 10u) << evaluation;
    EXPECT_EQ(e["statuses"][0], "succeeded");
    EXPECT_EQ(e["success-rate"], 1.0);
    EXPECT_NEAR(e["mean-duration"].get<double>(),
                p.number(std::string("(getf (getf *r* :") + evaluation + ") :mean-duration)"),
                1e-6);
  }
  ASSERT_EQ(report["replacements"].size(), 2u);
  const nlohmann::json& r = report["replacements"][0];
  EXPECT_EQ(r["rule"], "merge-pick-up-locations");
  EXPECT_EQ(r["flaw"], "unoptimized-locations");
  EXPECT_EQ(r["task"], 4);
  EXPECT_EQ(r["path"], "((goal (achieve (entity-picked-up cup-1))) (top-level pick-two-cups))");
  EXPECT_EQ(r["matching"], "(achieve (entity-picked-up ?cup-1))");
  EXPECT_EQ(r["code"], p.lisp.to_string(p.lisp.eval(
                           "(prin1-to-string (getf (first (getf *r* :replacements)) :code))")));
  ASSERT_EQ(report["iterations"].size(), 2u);
  const nlohmann::json& first = report["iterations"][0];
  EXPECT_EQ(first["iteration"], 1);
  EXPECT_EQ(first["applied"], "merge-pick-up-locations");
  const auto listing_1 = std::find_if(first["flaws"].begin(), first["flaws"].end(), [](auto& f) {
    return f["class"] == "unoptimized-locations";
  });
  ASSERT_NE(listing_1, first["flaws"].end());
  EXPECT_EQ((*listing_1)["tasks"], nlohmann::json::array({4, 10}));
  EXPECT_TRUE((*listing_1)["bindings"].is_string());
  ASSERT_EQ(first["candidates"].size(), 1u);
  EXPECT_EQ(first["candidates"][0]["status"], "accepted");
  EXPECT_EQ(first["candidates"][0]["after"]["durations"], report["best"]["durations"]);
  EXPECT_EQ(report["iterations"][1]["candidates"][0]["status"], "not-applicable");
  EXPECT_TRUE(report["iterations"][1]["candidates"][0]["reason"].is_string());
}

TEST_F(TwoCups, PickingUpFromAGivenPlace) {
  eval(
      "(def-top-level-plan pick-from-here ()"
      "  (let ((cup (perceive (an object (type cup) (name cup-1)))))"
      "    (achieve `(entity-picked-up ,cup :left ,(a location (pose '(-0.15 -0.45 "
      "1.5707963267948966)))))))"
      "(pick-from-here)");
  EXPECT_EQ(eval("(force-ll (prolog '(task-outcome 1 ?s)))"), "(((?s . :succeeded)))");
  EXPECT_EQ(eval(kGraspPlaces), "((cup-1 :left (-0.15 -0.45 1.570796)))");
  // The robot stood there, up to its navigation's error.
  EXPECT_NEAR(number("(first (value *robot-pose*))"), -0.15, 0.05);
  EXPECT_NEAR(number("(second (value *robot-pose*))"), -0.45, 0.05);
}

TEST_F(TwoCups, TheProjectionSeedIsTheTracesSeed) {
  EXPECT_EQ(eval("(projection-seed)"), "1");
  EXPECT_EQ(eval("(projection-seed 7)"), "7");
  EXPECT_EQ(eval("(projection-seed)"), "7");
  eval("(pick-two-cups)");
  const std::string seven = p.trace();
  EXPECT_NE(seven.substr(0, seven.find('\n')).find("\"seed\": 7"), std::string::npos) << seven;
  Projecting installed_with_seven(7);
  installed_with_seven.lisp.load_file(source_file("examples/pick-two-cups.rpl"));
  installed_with_seven.eval("(pick-two-cups)");
  EXPECT_EQ(seven, installed_with_seven.trace());
  eval("(projection-seed 1) (pick-two-cups)");
  EXPECT_NE(p.trace(), seven);
  EXPECT_NE(p.error_of("(projection-seed -1)").find("a seed of at least 0"), std::string::npos);
  EXPECT_NE(p.error_of("(projection-seed 'x)"), "no error");
}

}  // namespace
}  // namespace arplan::testing
