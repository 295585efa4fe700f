// Projection end to end: the plan library's pick-two-cups against the simulator's process
// modules. The same seed gives the same trace byte for byte, across runs and interpreters,
// for 20 seeds; different seeds give different perception noise; the plan succeeds and takes
// about the paper's 48 s; failures come back as plan failures with the sim's reason.
#include "sim/projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "plans/trace_io.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "sim/navigation_noise.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

// The paper's default plan, as shipped.
std::string pick_two_cups_file() {
  return std::string(ARPLAN_SOURCE_DIR) + "/examples/pick-two-cups.rpl";
}

class Projector {
 public:
  explicit Projector(uint64_t seed) {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    install_projection(lisp.runtime(), testing::kitchen(), seed);
    lisp.load_file(pick_two_cups_file());
  }
  // Runs the plan and returns its trace as JSON Lines.
  std::string run(const std::string& plan = "(pick-two-cups)") {
    lisp.eval(plan);
    return plans::trace_to_jsonl(plans::PlanRuntime::of(lisp.runtime()).live_trace());
  }
  double duration() { return plans::PlanRuntime::of(lisp.runtime()).scheduler().now(); }
  Interpreter lisp;
};

TEST(Projection, TheSameSeedGivesTheSameTraceByteForByteForTwentySeeds) {
  std::set<std::string> distinct;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Projector a(seed), b(seed);
    const std::string first = a.run();
    EXPECT_EQ(first, a.run()) << "seed " << seed << ": a second run in the same interpreter";
    EXPECT_EQ(first, b.run()) << "seed " << seed << ": a run in another interpreter";
    distinct.insert(first.substr(first.find('\n')));  // the events, without the header's seed
  }
  EXPECT_EQ(distinct.size(), 20u) << "perception noise should differ from seed to seed";
}

TEST(Projection, PickTwoCupsSucceedsInAboutTheTimeThePaperReports) {
  int succeeded = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    Projector p(seed);
    try {
      p.run();
      ++succeeded;
      EXPECT_NEAR(p.duration(), 48.0, 4.0) << "seed " << seed;
    } catch (const Error& e) {
      ADD_FAILURE() << "seed " << seed << ": " << e.what();
    }
  }
  EXPECT_EQ(succeeded, 10);
}

TEST(Projection, TheTraceRecordsGoalsBeliefsLocationsAndWorldEvents) {
  Projector p(1);
  p.run();
  auto count = [&](const std::string& query) {
    return p.lisp.to_integer(p.lisp.eval("(length (force-ll (prolog '" + query + ")))"));
  };
  EXPECT_EQ(count("(task-goal ?t (achieve (entity-picked-up ?o)))"), 2);
  EXPECT_EQ(
      count("(and (task-goal ?t (achieve (entity-picked-up ?o))) (task-outcome ?t :succeeded))"),
      2);
  EXPECT_EQ(count("(occurs (grasp-succeeded ?o ?arm) ?t)"), 2);
  EXPECT_EQ(count("(occurs (grasp-succeeded cup-1 left) ?t)"), 1);
  EXPECT_EQ(count("(occurs (grasp-succeeded cup-2 right) ?t)"), 1);
  EXPECT_EQ(count("(belief cup-1 ?p ?c)"), 1);
  EXPECT_GE(count("(occurs (location-changed ?who ?pose) ?t)"), 2);
  EXPECT_EQ(count("(and (task-name ?t (at-location ?l)) (task-location ?t ?pose))"), 2);
  // Each pick-up goal ran at its own place; the whole plan, at two, has no single location.
  EXPECT_EQ(count("(and (task-goal ?t (achieve (entity-picked-up ?o))) (task-location ?t ?p))"), 2);
  EXPECT_EQ(count("(task-location 1 ?p)"), 0);
  EXPECT_EQ(count("(designator-solution ?d :location ?desc ?pose)"), 2);
  // Each grasp records where its cup really stood, the world file's place (kitchen: cup 1 at
  // (-0.2, 0.1), cup 2 at (0.2, 0.1), on the 0.75 m table).
  EXPECT_EQ(p.lisp.print(p.lisp.eval("(mapcar (lambda (b) (list (cdr (assoc '?o b)) (cdr (assoc "
                                     "'?p b)))) (force-ll (prolog '(object-truth ?o ?p ?t))))")),
            "((cup-1 (-0.2 0.1 0.75)) (cup-2 (0.2 0.1 0.75)))");
}

TEST(Projection, TracePredicatesAnswerTheSameOnTheLiveRunAndOnItsSavedFile) {
  Projector p(3);
  p.run();
  const std::vector<std::string> queries = {
      "(and (task-goal ?t ?g) (task-outcome ?t ?o) (task-started-at ?t ?s) (task-ended-at ?t ?e))",
      "(and (task-path ?t ?p) (subtask ?p2 ?t) (task-name ?t ?n))",
      "(subtask+ 1 ?d)",
      "(occurs ?event ?time)",
      "(and (task-goal ?t (achieve (entity-picked-up ?o ?arm))) (subtask+ ?t ?a) (task-location ?a "
      "?pose))",
      "(belief-at ?o ?p ?c ?t)",
      "(holds (task-status 4 ?s) (at 10.0))",
      "(holds (fluent-value robot-pose ?v) (at 30.0))",
      "(designator-solution ?d ?class ?description ?solution)"};
  auto answers = [&](const std::string& q) {
    return p.lisp.print(p.lisp.eval("(force-ll (prolog '" + q + "))"));
  };
  std::vector<std::string> live;
  for (const std::string& q : queries) live.push_back(answers(q));
  plans::PlanRuntime& plans = plans::PlanRuntime::of(p.lisp.runtime());
  plans.use_loaded_trace(
      plans::trace_from_jsonl(plans::trace_to_jsonl(plans.live_trace()), "saved"));
  for (size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(live[i], answers(queries[i])) << queries[i];
    EXPECT_NE(live[i], "nil") << queries[i] << " has no answers to compare";
  }
}

TEST(Projection, ProcessModuleFailuresArePlanFailuresWithTheSimsReason) {
  Projector p(1);
  EXPECT_THROW(p.run("(top-level (perceive (an object (type cup) (name cup-9))))"), Error);
  const std::string reason =
      p.lisp.print(p.lisp.eval("(handler-case (top-level (achieve '(robot-at (0.0 0.4 1.5708))))"
                               "  (navigation-failure (f) (failure-reason f)))"));
  EXPECT_EQ(reason, "blocked");
  // A bad action is the module's Lisp error: a plan failure that names the module and keeps it.
  const std::string bad =
      p.lisp.print(p.lisp.eval("(handler-case (top-level (pm-execute 'navigation (an action (type "
                               "navigate) (goal-pose '(0 0)))))"
                               "  (process-module-failure (e)"
                               "    (format nil \"~a ~a: ~a\" (failure-module e)"
                               "            (type-of (process-module-original e)) e)))"),
                   false);
  EXPECT_EQ(bad.rfind("navigation type-error: process module navigation failed: type error: "
                      "expected a goal pose",
                      0),
            0u)
      << bad;
}

// Plans see the belief: *robot-pose* holds where the robot thinks it stopped, and
// *robot-pose-covariance* the covariance its localisation reports; the world's
// location-changed event carries where it really stopped.
TEST(Projection, RobotPoseIsTheBeliefWithItsCovariance) {
  Projector p(2);
  Interpreter& l = p.lisp;
  l.eval("(top-level (achieve '(robot-at (0.05 -0.47 1.5708))))");
  auto number = [&](const std::string& form) {
    return std::stod(l.print(l.eval("(float " + form + ")")));
  };
  const plans::TraceEvent* moved = nullptr;
  for (const plans::TraceEvent& e : plans::PlanRuntime::of(l.runtime()).live_trace().events)
    if (e.kind == "world" && std::get<std::string>(e.fields.at("event")) == "location-changed")
      moved = &e;
  ASSERT_TRUE(moved);
  const auto truth = std::get<std::vector<double>>(moved->fields.at("pose"));
  const double bx = number("(first (value *robot-pose*))");
  const double by = number("(second (value *robot-pose*))");
  const double off = std::hypot(bx - truth[0], by - truth[1]);
  EXPECT_GT(off, 1e-6);
  EXPECT_LT(off, 5 * NavigationNoise{}.localisation_along);
  // Near the goal, not on it.
  EXPECT_GT(std::hypot(truth[0] - 0.05, truth[1] + 0.47), 1e-6);
  // The covariance: (xx xy yy), for a robot facing +y mostly the along-heading variance in y.
  EXPECT_EQ(l.print(l.eval("(length (value *robot-pose-covariance*))")), "3");
  const double yy = number("(third (value *robot-pose-covariance*))");
  EXPECT_NEAR(yy, std::pow(NavigationNoise{}.localisation_along, 2), 1e-5);
  // Both fluents are traced, and set together.
  EXPECT_EQ(l.print(l.eval("(length (force-ll (prolog '(holds (fluent-value robot-pose-covariance "
                           "?c) (at 30.0)))))")),
            "1");
  // A plan starts from the world's start, known exactly.
  l.eval("(top-level nil)");
  EXPECT_EQ(l.print(l.eval("(value *robot-pose-covariance*)")), "(0.0 0.0 0.0)");
}

// The robot stops near its goal, so its belief is never exactly there; a second at-location
// for the place it last arrived at does not drive again.
TEST(Projection, AtLocationDoesNotDriveAgainToTheGoalItLastArrivedAt) {
  Projector p(3);
  Interpreter& l = p.lisp;
  l.eval(
      "(top-level (let* ((?cup (perceive (an object (type cup) (name cup-1))))"
      "                  (place (a location (to reach) (object ?cup) (arm :left))))"
      "  (at-location place nil) (at-location place nil)))");
  EXPECT_EQ(l.print(l.eval("(length (force-ll (prolog '(task-goal ?t (achieve (robot-at ?p))))))")),
            "1");
}

}  // namespace
}  // namespace arplan::sim
