// optimized-action-location over a trace: the beliefs the trace holds, the tables its header
// records, the threshold parameter, and the paper's Listing 1 query (without def-behavior-flaw).
#include <gtest/gtest.h>

#include "circle_models.hpp"
#include "plans/plan_runtime.hpp"

namespace arplan::testing {
namespace {

using plans::TraceEvent;

TraceEvent event(double t, std::string kind, std::map<std::string, plans::TraceValue> fields) {
  return {t, std::move(kind), std::move(fields)};
}

// Two pick-up tasks and the beliefs perception left, as a run of pick-two-cups records them.
plans::Trace pick_two_cups_trace(double x1, double x2) {
  plans::Trace t;
  t.header["supporting-planes"] = std::string(kKitchenTable);
  t.events = {
      event(0, "task-created",
            {{"task", int64_t{1}},
             {"parent", nullptr},
             {"path", "((top-level pick))"},
             {"name", "(top-level pick)"}}),
      event(1, "belief",
            {{"task", int64_t{1}},
             {"object", "cup-1"},
             {"position", std::vector<double>{x1 + 0.05, 0.1, 0.77}},
             {"covariance", std::vector<double>{0.01, 0, 0.01}}}),
      event(2, "belief",
            {{"task", int64_t{1}},
             {"object", "cup-2"},
             {"position", std::vector<double>{x2, 0.1, 0.77}},
             {"covariance", std::vector<double>{0, 0, 0}}}),
      // A closer look: the latest belief is the one that counts.
      event(3, "belief",
            {{"task", int64_t{1}},
             {"object", "cup-1"},
             {"position", std::vector<double>{x1, 0.1, 0.77}},
             {"covariance", std::vector<double>{0, 0, 0}}}),
  };
  for (int64_t task : {2, 3}) {
    const std::string cup = task == 2 ? "cup-1" : "cup-2";
    t.events.push_back(event(4, "task-created",
                             {{"task", task},
                              {"parent", int64_t{1}},
                              {"path", "((goal (achieve (entity-picked-up " + cup + "))))"},
                              {"name", "(goal (achieve (entity-picked-up " + cup + ")))"}}));
    t.events.push_back(event(
        4, "goal",
        {{"task", task}, {"goal", "(achieve (entity-picked-up " + cup + "))"}, {"object", cup}}));
  }
  return t;
}

class OptimizedActionLocation : public ::testing::Test {
 protected:
  CircleModels models;
  std::unique_ptr<Interpreter> lisp = arplace_interpreter(models);

  void use(plans::Trace t) {
    plans::PlanRuntime::of(lisp->runtime()).use_loaded_trace(std::move(t));
  }
  std::string answers(const std::string& query) {
    return lisp->print(lisp->eval("(force-ll (prolog '" + query + "))"));
  }
};

TEST_F(OptimizedActionLocation, BindsTheJointPlace) {
  use(pick_two_cups_trace(-0.2, 0.2));
  lisp->eval("(defvar a (force-ll (prolog '(optimized-action-location cup-1 cup-2 ?l))))");
  EXPECT_EQ(lisp->print(lisp->eval("(length a)")), "1");
  EXPECT_EQ(lisp->print(lisp->eval("(getf (cdr (assoc '?l (first a))) :arms)")),
            "((cup-1 :left) (cup-2 :right))");
  EXPECT_EQ(lisp->print(lisp->eval("(getf (cdr (assoc '?l (first a))) :probability)")), "1.0");
  const double x = lisp->to_real(lisp->eval("(first (getf (cdr (assoc '?l (first a))) :pose))"));
  EXPECT_NEAR(x, 0.0, 0.3);
}

TEST_F(OptimizedActionLocation, ObjectsRangeOverThePairs) {
  use(pick_two_cups_trace(-0.2, 0.2));
  EXPECT_EQ(answers("(optimized-action-location ?a ?b ?_)").find("?a . cup-1") != std::string::npos,
            true);
  EXPECT_EQ(
      lisp->print(lisp->eval("(length (force-ll (prolog '(optimized-action-location ?a ?b ?_))))")),
      "2");  // (cup-1 cup-2) and (cup-2 cup-1)
  EXPECT_EQ(answers("(optimized-action-location cup-1 cup-1 ?_)"), "nil");
  EXPECT_EQ(answers("(optimized-action-location cup-1 cup-9 ?_)"), "nil");
}

TEST_F(OptimizedActionLocation, FailsBelowTheThreshold) {
  use(pick_two_cups_trace(-0.4, 0.6));  // a metre apart: no place reaches both
  EXPECT_EQ(answers("(optimized-action-location cup-1 cup-2 ?_)"), "nil");
  use(pick_two_cups_trace(-0.2, 0.2));
  lisp->eval("(setq *optimized-location-threshold* 1.0)");  // nothing is more likely than 1
  EXPECT_EQ(answers("(optimized-action-location cup-1 cup-2 ?_)"), "nil");
  lisp->eval("(setq *optimized-location-threshold* 2)");
  EXPECT_THROW(answers("(optimized-action-location cup-1 cup-2 ?_)"), Error);
}

TEST_F(OptimizedActionLocation, ListingOneWithoutDefBehaviorFlaw) {
  use(pick_two_cups_trace(-0.2, 0.2));
  lisp->eval(
      "(defvar flaws (force-ll (prolog '(and (task-goal ?task-1 (achieve (entity-picked-up "
      "?object-1))) (task-goal ?task-2 (achieve (entity-picked-up ?object-2))) (thnot (== ?task-1 "
      "?task-2)) (optimized-action-location ?object-1 ?object-2 ?optimized-location)))))");
  EXPECT_EQ(lisp->print(lisp->eval("(length flaws)")), "2");
  EXPECT_EQ(lisp->print(lisp->eval("(cdr (assoc '?object-1 (first flaws)))")), "cup-1");
}

TEST_F(OptimizedActionLocation, ACupOffEveryTableIsAnError) {
  plans::Trace t = pick_two_cups_trace(-0.2, 0.2);
  t.header["supporting-planes"] =
      std::string("((:name far :centre (5.0 5.0) :yaw 0.0 :length 1.0 :width 1.0 :height 0.75))");
  use(std::move(t));
  try {
    answers("(optimized-action-location cup-1 cup-2 ?_)");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("on none of the 1 known table(s)"), std::string::npos)
        << e.message();
  }
}

}  // namespace
}  // namespace arplan::testing
