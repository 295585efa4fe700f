// Behaviour flaws over traces built here: find-flaws on the trace the predicates answer over
// and on a saved file, symmetric answers as one flaw, and call-with-trace putting back the trace
// it replaced however its thunk ends.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "embedding/interpreter.hpp"
#include "learning/arplace_lisp.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "plans/trace_io.hpp"
#include "reasoning/planner/planner.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::testing {
namespace {

using plans::TraceEvent;

// A root task and one pick-up goal per cup, as a run of pick-two-cups records them.
plans::Trace pick_ups(std::initializer_list<const char*> cups) {
  plans::Trace t;
  t.events.push_back({0,
                      "task-created",
                      {{"task", int64_t{1}},
                       {"parent", nullptr},
                       {"path", "((top-level pick))"},
                       {"name", "(top-level pick)"}}});
  int64_t id = 2;
  for (const char* cup : cups) {
    const std::string goal = std::string("(achieve (entity-picked-up ") + cup + "))";
    t.events.push_back({1,
                        "task-created",
                        {{"task", id},
                         {"parent", int64_t{1}},
                         {"path", "((goal " + goal + ") (top-level pick))"},
                         {"name", "(goal " + goal + ")"}}});
    t.events.push_back({1, "goal", {{"task", id}, {"goal", goal}, {"object", std::string(cup)}}});
    ++id;
  }
  return t;
}

class BehaviorFlaws : public ::testing::Test {
 protected:
  Interpreter lisp;
  plans::PlanRuntime* plans = nullptr;
  std::filesystem::path dir;

  void SetUp() override {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    learning::install_arplace_lisp(lisp.runtime());  // the shipped Listing 1 flaw queries it
    planner::install_planner(lisp.runtime());
    plans = &plans::PlanRuntime::of(lisp.runtime());
    dir = std::filesystem::temp_directory_path() /
          ("planner-tests-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    lisp.eval(
        "(def-behavior-flaw paired-pick-ups :specializes performance-flaw"
        "  :flaw (and (task-goal ?t1 (achieve (entity-picked-up ?o1)))"
        "             (task-goal ?t2 (achieve (entity-picked-up ?o2)))"
        "             (thnot (== ?t1 ?t2))))",
        "user.rpl");
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  std::string eval(const std::string& code) { return lisp.print(lisp.eval(code)); }
  std::string save(const plans::Trace& t, const std::string& name) {
    const std::string path = (dir / name).string();
    plans::save_trace_file(t, path);
    return path;
  }
};

TEST_F(BehaviorFlaws, SymmetricAnswersAreOneFlaw) {
  plans->use_loaded_trace(pick_ups({"cup-1", "cup-2"}));
  EXPECT_EQ(eval("(length (force-ll (prolog (flaw-class-query 'paired-pick-ups))))"), "2");
  EXPECT_EQ(eval("(mapcar #'flaw-tasks (find-flaws 'paired-pick-ups))"), "((2 3))");
  EXPECT_EQ(eval("(flaw-binding (first (find-flaws 'paired-pick-ups)) '?o1)"), "cup-1");
}

TEST_F(BehaviorFlaws, ThreePickUpsAreThreePairs) {
  plans->use_loaded_trace(pick_ups({"cup-1", "cup-2", "cup-3"}));
  EXPECT_EQ(eval("(mapcar #'flaw-tasks (find-flaws 'paired-pick-ups))"), "((2 3) (2 4) (3 4))");
}

TEST_F(BehaviorFlaws, ASavedTraceFileAndTheTraceBeforeIt) {
  const std::string file = save(pick_ups({"cup-1", "cup-2"}), "two.jsonl");
  plans->use_loaded_trace(pick_ups({"cup-1"}));
  EXPECT_EQ(eval("(find-flaws 'paired-pick-ups)"), "nil");
  EXPECT_EQ(eval("(mapcar #'flaw-tasks (find-flaws \"" + file + "\" 'paired-pick-ups))"),
            "((2 3))");
  // The one-cup trace is back.
  ASSERT_NE(plans->current_trace(), &plans->live_trace());
  EXPECT_EQ(plans->current_trace()->events.size(), 3u);
  EXPECT_EQ(eval("(find-flaws :live)"), "nil");
  EXPECT_NE(plans->current_trace(), &plans->live_trace());
}

TEST_F(BehaviorFlaws, TheLiveTraceIsBackAfterAFile) {
  const std::string file = save(pick_ups({"cup-1", "cup-2"}), "two.jsonl");
  EXPECT_EQ(eval("(length (find-flaws \"" + file + "\"))"), "1");
  EXPECT_EQ(plans->current_trace(), &plans->live_trace());
}

TEST_F(BehaviorFlaws, AnErrorInTheThunkPutsTheTraceBack) {
  const std::string file = save(pick_ups({"cup-1", "cup-2"}), "two.jsonl");
  EXPECT_THROW(lisp.eval("(call-with-trace \"" + file + "\" (lambda () (error \"stop\")))"), Error);
  EXPECT_EQ(plans->current_trace(), &plans->live_trace());
  EXPECT_EQ(eval("(call-with-trace \"" + file +
                 "\" (lambda () (length (force-ll (prolog '(task ?t))))))"),
            "3");
}

TEST_F(BehaviorFlaws, ABadTraceFileNamesItsLine) {
  const std::string path = (dir / "bad.jsonl").string();
  std::ofstream(path) << "{\"arplan-trace\": 1}\noops\n";
  try {
    lisp.eval("(find-flaws \"" + path + "\")");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("call-with-trace: " + path + ":2"), std::string::npos)
        << e.what();
  }
}

TEST_F(BehaviorFlaws, ADefinitionRemembersWhereItWasWritten) {
  EXPECT_EQ(eval("(flaw-class-source 'paired-pick-ups)"), "\"user.rpl:1:1\"");
  EXPECT_EQ(eval("(%form-source (list 1 2))"), "nil");
}

TEST_F(BehaviorFlaws, AMalformedQueryIsAnErrorAtItsDefinition) {
  try {
    lisp.eval("\n(def-behavior-flaw broken :specializes collision-flaw :flaw (or (task ?t) \"x\"))",
              "user.rpl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("user.rpl:2:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"x\" is not a goal"), std::string::npos) << e.what();
  }
  EXPECT_EQ(eval("(behavior-flaw-class-p 'broken)"), "nil");
}

}  // namespace
}  // namespace arplan::testing
