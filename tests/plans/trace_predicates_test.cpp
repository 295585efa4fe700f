// The trace predicates over a hand-built trace of a two-cup pick-up: every predicate with its
// arguments bound and unbound, holds at the edges of its spans, and traces that grow, go
// away or get replaced between queries.
#include "plans/trace_predicates.hpp"

#include <map>
#include <sstream>
#include <string>

#include "tests/prolog/prolog_fixture.hpp"

namespace arplan::plans {
namespace {

using Fields = std::map<std::string, TraceValue>;
using Floats = std::vector<double>;

// Appends events in time order; a task's path is built from its name and its parent's path.
class TraceBuilder {
 public:
  TraceBuilder& at(double time) {
    now_ = time;
    return *this;
  }
  TraceBuilder& event(std::string kind, Fields fields) {
    trace.events.push_back(TraceEvent{now_, std::move(kind), std::move(fields)});
    return *this;
  }
  TraceBuilder& task(int64_t id, std::optional<int64_t> parent, const std::string& name) {
    const std::string& up = parent ? paths_.at(*parent) : "()";
    paths_[id] = "(" + name + (parent ? " " : "") + up.substr(1);
    return event("task-created", {{"task", id},
                                  {"parent", parent ? TraceValue(*parent) : nullptr},
                                  {"path", paths_[id]},
                                  {"name", name}});
  }
  TraceBuilder& status(int64_t id, std::string status) {
    return event("task-status", {{"task", id}, {"status", std::move(status)}});
  }
  TraceBuilder& finish(int64_t id, std::string status, TraceValue result, TraceValue error,
                       TraceValue error_type) {
    return event("task-status", {{"task", id},
                                 {"status", std::move(status)},
                                 {"result", std::move(result)},
                                 {"error", std::move(error)},
                                 {"error-type", std::move(error_type)}});
  }
  TraceBuilder& fluent(std::string name, std::string value) {
    return event("fluent", {{"task", nullptr}, {"name", std::move(name)}, {"value", value}});
  }
  TraceBuilder& world(std::string kind, std::string subject, std::string other = "",
                      std::string reason = "", Floats pose = {0, 0, 0},
                      Floats position = {0, 0, 0}) {
    return event("world", {{"event", std::move(kind)},
                           {"subject", std::move(subject)},
                           {"other", std::move(other)},
                           {"reason", std::move(reason)},
                           {"pose", std::move(pose)},
                           {"position", std::move(position)},
                           {"covariance", Floats{0, 0, 0}}});
  }
  TraceBuilder& belief(int64_t task, std::string object, Floats position, Floats covariance) {
    return event("belief", {{"task", task},
                            {"object", std::move(object)},
                            {"position", std::move(position)},
                            {"covariance", std::move(covariance)}});
  }

  Trace trace;

 private:
  double now_ = 0;
  std::map<int64_t, std::string> paths_;
};

// Task 1 picks up two cups: goal 2 (cup-1) moves to a location (task 3) and fails to grasp
// there (task 4, suspended once); goal 5 (cup-2) succeeds at the very instant it starts.
Trace pick_two_cups() {
  TraceBuilder b;
  b.at(0).task(1, std::nullopt, "(top-level pick-two-cups)").status(1, "running");
  b.at(0.5).task(2, 1, "(goal (achieve (entity-picked-up cup-1)))");
  b.event(
      "goal",
      {{"task", int64_t{2}}, {"goal", "(achieve (entity-picked-up cup-1))"}, {"object", "cup-1"}});
  b.status(2, "running");
  b.at(1).task(3, 2, "(at-location loc-1)").status(3, "running");
  b.event("designator", {{"task", int64_t{3}},
                         {"designator", int64_t{7}},
                         {"class", "location"},
                         {"description", "((to reach) (obj cup-1))"},
                         {"solution", "(1.0 2.0 0.5)"}});
  b.fluent("(door-state  kitchen)", "open");  // not printed canonically: still one fluent
  b.at(2).fluent("(door-state kitchen)", "open").fluent("robot-moving", "t");
  b.at(3).world("location-changed", "robot", "", "", {1.01, 2, 0.5});
  b.event("at-location", {{"task", int64_t{3}},
                          {"designator", int64_t{7}},
                          {"resolved", Floats{1, 2, 0.5}},
                          {"reached", Floats{1.01, 2, 0.5}}});
  b.fluent("robot-moving", "nil");
  b.at(3.5).belief(2, "cup-1", {1.5, 2.5, 0.8}, {0.01, 0, 0.01});
  b.world("object-perceived", "cup-1", "", "", {0, 0, 0}, {1.5, 2.5, 0.8});
  b.event("designator", {{"task", int64_t{2}},
                         {"designator", int64_t{8}},
                         {"class", "object"},
                         {"description", "((type cup) (name cup-1))"},
                         {"solution", "cup-1"}});
  b.at(4).fluent("(door-state kitchen)", "closed");
  b.belief(2, "cup-2", {2, 2.5, 0.8}, {0.02, 0, 0.02});
  b.at(4.5).task(4, 3, "(grasp cup-1)").status(4, "running");
  b.at(4.7).world("collision", "left-arm", "table");
  b.at(4.8).status(4, "suspended");
  b.at(4.9).status(4, "running");
  b.at(5).world("grasp-failed", "cup-1", "left", "out-of-reach");
  b.finish(4, "failed", nullptr, "out of reach", "manipulation-failed");
  b.at(5.5).belief(2, "cup-1", {1.52, 2.5, 0.8}, {0.005, 0, 0.005});
  b.at(6).finish(3, "succeeded", "nil", nullptr, nullptr);
  b.finish(2, "failed", nullptr, "cup-1 slipped", nullptr);
  b.at(6.5).task(5, 1, "(goal (achieve (entity-picked-up cup-2)))");
  b.event(
      "goal",
      {{"task", int64_t{5}}, {"goal", "(achieve (entity-picked-up cup-2))"}, {"object", "cup-2"}});
  b.status(5, "running").finish(5, "succeeded", "cup-2", nullptr, nullptr);
  b.world("grasp-succeeded", "cup-2", "right").world("object-lifted", "cup-2");
  b.at(7).world("navigation-failed", "", "", "no-path");
  b.at(7.5).world("object-put-down", "cup-2", "", "", {0, 0, 0}, {3, 1, 0.8});
  return b.trace;
}

class TracePredicates : public PrologTest {
 protected:
  TracePredicates() {
    install_trace_predicates(lisp.runtime(), [this] { return current; });
  }
  // The answers of a query as one list per answer of the variables named, e.g. "(?t ?s)".
  std::string rows(std::string_view variables, std::string_view query) {
    std::string row = "(list";
    std::istringstream names(std::string(variables.substr(1, variables.size() - 2)));
    for (std::string name; names >> name;) row += " (cdr (assoc '" + name + " b))";
    return ev("(mapcar (lambda (b) " + row + ")) (force-ll (prolog '" + std::string(query) + ")))");
  }

  Trace trace = pick_two_cups();
  const Trace* current = &trace;
};

TEST_F(TracePredicates, TasksAndTheirPathsAndNames) {
  EXPECT_EQ(values("?t", "(task ?t)"), "(1 2 3 4 5)");
  EXPECT_TRUE(proves("(task 3)"));
  EXPECT_FALSE(proves("(task 9)"));
  EXPECT_FALSE(proves("(task foo)"));
  EXPECT_EQ(values("?p", "(task-path 4 ?p)"),
            "(((grasp cup-1) (at-location loc-1) (goal (achieve (entity-picked-up cup-1))) "
            "(top-level pick-two-cups)))");
  EXPECT_EQ(values("?t",
                   "(task-path ?t ((goal (achieve (entity-picked-up ?o))) "
                   "(top-level pick-two-cups)))"),
            "(2 5)");
  EXPECT_EQ(values("?n", "(task-name 3 ?n)"), "((at-location loc-1))");
  EXPECT_EQ(values("?t", "(task-name ?t (grasp ?_))"), "(4)");
  EXPECT_EQ(rows("(?t ?g)", "(task-name ?t (goal ?g))"),
            "((2 (achieve (entity-picked-up cup-1))) (5 (achieve (entity-picked-up cup-2))))");
}

TEST_F(TracePredicates, Subtasks) {
  EXPECT_EQ(values("?c", "(subtask 1 ?c)"), "(2 5)");
  EXPECT_EQ(values("?p", "(subtask ?p 4)"), "(3)");
  EXPECT_EQ(values("?p", "(subtask ?p 1)"), "nil");
  EXPECT_EQ(rows("(?p ?c)", "(subtask ?p ?c)"), "((1 2) (2 3) (3 4) (1 5))");
  EXPECT_TRUE(proves("(subtask 2 3)"));
  EXPECT_FALSE(proves("(subtask 1 4)"));

  EXPECT_EQ(values("?d", "(subtask+ 1 ?d)"), "(2 3 4 5)");
  EXPECT_EQ(values("?d", "(subtask+ 3 ?d)"), "(4)");
  EXPECT_EQ(values("?a", "(subtask+ ?a 4)"), "(3 2 1)");
  EXPECT_TRUE(proves("(subtask+ 1 4)"));
  EXPECT_FALSE(proves("(subtask+ 4 1)"));
  EXPECT_FALSE(proves("(subtask+ 5 4)"));
  EXPECT_EQ(rows("(?a ?d)", "(subtask+ ?a ?d)"), "((1 2) (2 3) (1 3) (3 4) (2 4) (1 4) (1 5))");
}

TEST_F(TracePredicates, Siblings) {
  EXPECT_EQ(values("?s", "(task-sibling 2 ?s)"), "(5)");
  EXPECT_EQ(values("?t", "(task-sibling ?t 5)"), "(2)");
  EXPECT_EQ(values("?s", "(task-sibling 3 ?s)"), "nil");
  EXPECT_EQ(values("?s", "(task-sibling 1 ?s)"), "nil");
  EXPECT_EQ(rows("(?t ?s)", "(task-sibling ?t ?s)"), "((2 5) (5 2))");
  EXPECT_FALSE(proves("(task-sibling 2 2)"));
}

TEST_F(TracePredicates, GoalsAndGoalObjects) {
  EXPECT_EQ(values("?g", "(task-goal 2 ?g)"), "((achieve (entity-picked-up cup-1)))");
  EXPECT_EQ(values("?g", "(task-goal 3 ?g)"), "nil");
  // The shape of the paper's Listing 1: two different pick-up tasks.
  EXPECT_EQ(rows("(?t1 ?o1 ?t2 ?o2)",
                 "(and (task-goal ?t1 (achieve (entity-picked-up ?o1))) "
                 "(task-goal ?t2 (achieve (entity-picked-up ?o2))) (thnot (== ?t1 ?t2)))"),
            "((2 cup-1 5 cup-2) (5 cup-2 2 cup-1))");
  EXPECT_EQ(rows("(?t ?o)", "(goal-object ?t ?o)"), "((2 cup-1) (5 cup-2))");
  EXPECT_EQ(values("?t", "(goal-object ?t cup-2)"), "(5)");
  EXPECT_EQ(values("?o", "(goal-object 2 ?o)"), "(cup-1)");
}

TEST_F(TracePredicates, StatusesAndOutcomes) {
  EXPECT_EQ(rows("(?t ?s)", "(task-status ?t ?s)"),
            "((1 :running) (2 :failed) (3 :succeeded) (4 :failed) (5 :succeeded))");
  EXPECT_TRUE(proves("(task-status 4 :failed)"));
  EXPECT_FALSE(proves("(task-status 4 :running)"));
  EXPECT_EQ(values("?t", "(task-status ?t :succeeded)"), "(3 5)");

  EXPECT_EQ(rows("(?t ?o)", "(task-outcome ?t ?o)"),
            "((2 :failed) (3 :succeeded) (4 :failed) (5 :succeeded))");
  EXPECT_EQ(values("?o", "(task-outcome 1 ?o)"), "nil");

  EXPECT_EQ(rows("(?t ?r)", "(task-result ?t ?r)"), "((3 nil) (5 cup-2))");
  EXPECT_EQ(values("?r", "(task-result 4 ?r)"), "nil");

  EXPECT_EQ(values("?e", "(task-error 4 ?e)"), "((manipulation-failed \"out of reach\"))");
  EXPECT_EQ(values("?e", "(task-error 2 ?e)"), "((error \"cup-1 slipped\"))");
  EXPECT_EQ(values("?t", "(task-error ?t (?type ?message))"), "(2 4)");
  EXPECT_EQ(values("?t", "(task-error ?t (manipulation-failed ?_))"), "(4)");
  EXPECT_EQ(values("?e", "(task-error 3 ?e)"), "nil");
}

TEST_F(TracePredicates, TaskTimes) {
  EXPECT_EQ(rows("(?t ?time)", "(task-created-at ?t ?time)"),
            "((1 0.0) (2 0.5) (3 1.0) (4 4.5) (5 6.5))");
  EXPECT_EQ(values("?time", "(task-started-at 4 ?time)"), "(4.5)");
  EXPECT_EQ(values("?t", "(task-started-at ?t 6.5)"), "(5)");
  EXPECT_EQ(rows("(?t ?time)", "(task-ended-at ?t ?time)"), "((2 6.0) (3 6.0) (4 5.0) (5 6.5))");
  EXPECT_EQ(values("?time", "(task-ended-at 1 ?time)"), "nil");
  EXPECT_TRUE(proves("(task-created-at 3 1.0)"));
}

TEST_F(TracePredicates, HoldsAtAnInstant) {
  const std::string door = "(holds (fluent-value (door-state kitchen) ?v) ";
  EXPECT_EQ(values("?v", door + "(at 0.99))"), "nil");
  EXPECT_EQ(values("?v", door + "(at 1.0))"), "(open)");
  EXPECT_EQ(values("?v", door + "(at 3.999))"), "(open)");
  EXPECT_EQ(values("?v", door + "(at 4.0))"), "(closed)");
  EXPECT_EQ(values("?v", door + "(at 4))"), "(closed)");
  EXPECT_EQ(values("?v", door + "(at 100.0))"), "(closed)");
  // Unbound instant: when each value began to hold; the repeated "open" is one span.
  EXPECT_EQ(rows("(?v ?t)", door + "(at ?t))"), "((open 1.0) (closed 4.0))");
  EXPECT_EQ(rows("(?n ?v)", "(holds (fluent-value ?n ?v) (at 2.5))"),
            "(((door-state kitchen) open) (robot-moving t))");
  EXPECT_EQ(values("?when", "(holds (fluent-value robot-moving ?v) ?when)"), "((at 2.0) (at 3.0))");

  EXPECT_EQ(values("?s", "(holds (task-status 4 ?s) (at 4.85))"), "(:suspended)");
  EXPECT_EQ(values("?s", "(holds (task-status 4 ?s) (at 4.9))"), "(:running)");
  EXPECT_EQ(values("?t", "(holds (task-status ?t :failed) (at 5.5))"), "(4)");
  EXPECT_EQ(values("?t", "(holds (task-status ?t :failed) (at 6.0))"), "(2 4)");
  // Task 5 was running for no time at all: at 6.5 it has already succeeded.
  EXPECT_FALSE(proves("(holds (task-status 5 :running) (at 6.5))"));
  EXPECT_EQ(rows("(?s ?t)", "(holds (task-status 5 ?s) (at ?t))"), "((:succeeded 6.5))");

  EXPECT_EQ(values("?f", "(holds ?f (at 6.0))"),
            "((fluent-value (door-state kitchen) closed) (fluent-value robot-moving nil) "
            "(task-status 1 :running) (task-status 2 :failed) (task-status 3 :succeeded) "
            "(task-status 4 :failed))");
}

TEST_F(TracePredicates, HoldsDuringAndThroughout) {
  EXPECT_TRUE(proves("(holds (fluent-value (door-state kitchen) closed) (during 3.0 4.0))"));
  EXPECT_FALSE(proves("(holds (fluent-value (door-state kitchen) closed) (during 3.0 3.99))"));
  EXPECT_TRUE(proves("(holds (fluent-value (door-state kitchen) open) (during 0.0 1.0))"));
  EXPECT_FALSE(proves("(holds (fluent-value (door-state kitchen) open) (during 0.0 0.9))"));
  EXPECT_FALSE(proves("(holds (fluent-value (door-state kitchen) open) (during 3.0 2.0))"));

  EXPECT_TRUE(proves("(holds (fluent-value (door-state kitchen) open) (throughout 1.0 3.99))"));
  EXPECT_FALSE(proves("(holds (fluent-value (door-state kitchen) open) (throughout 1.0 4.0))"));
  EXPECT_FALSE(proves("(holds (fluent-value (door-state kitchen) open) (throughout 0.5 2.0))"));
  EXPECT_TRUE(proves("(holds (fluent-value robot-moving t) (throughout 2 2.999))"));
  EXPECT_FALSE(proves("(holds (fluent-value robot-moving t) (throughout 2 3))"));

  EXPECT_TRUE(proves("(holds (task-status 4 :running) (throughout 4.5 4.79))"));
  EXPECT_FALSE(proves("(holds (task-status 4 :running) (throughout 4.5 4.95))"));
  EXPECT_TRUE(proves("(holds (task-status 4 :suspended) (during 4.5 4.95))"));
  EXPECT_EQ(values("?t", "(holds (task-status ?t :running) (throughout 1.0 4.0))"), "(1 2 3)");

  // Open instants enumerate the spans: start, and the next change (or the trace's end).
  EXPECT_EQ(rows("(?v ?a ?b)", "(holds (fluent-value (door-state kitchen) ?v) (during ?a ?b))"),
            "((open 1.0 4.0) (closed 4.0 7.5))");
  EXPECT_EQ(rows("(?s ?a ?b)", "(holds (task-status 4 ?s) (throughout ?a ?b))"),
            "((:running 4.5 4.8) (:suspended 4.8 4.9) (:running 4.9 5.0) (:failed 5.0 7.5))");
}

TEST_F(TracePredicates, HoldsRejectsWhatItDoesNotKnow) {
  EXPECT_EQ(all("(holds (fluent-value robot-moving ?v) (sometime 3.0))"), "nil");
  EXPECT_EQ(all("(holds (fluent-value robot-moving ?v) (at foo))"), "nil");
  EXPECT_EQ(all("(holds (on cup table) (at 1.0))"), "nil");
  EXPECT_EQ(all("(holds (task-status cup ?s) (at 1.0))"), "nil");
  EXPECT_EQ(all("(holds (fluent-value no-such-fluent ?v) (at 1.0))"), "nil");
}

TEST_F(TracePredicates, OccursOverWorldEvents) {
  EXPECT_EQ(rows("(?t ?e)", "(occurs ?e ?t)"),
            "((3.0 (location-changed robot (1.01 2.0 0.5))) "
            "(3.5 (object-perceived cup-1 (1.5 2.5 0.8))) "
            "(4.7 (collision left-arm table)) "
            "(5.0 (grasp-failed cup-1 left out-of-reach)) "
            "(6.5 (grasp-succeeded cup-2 right)) "
            "(6.5 (object-lifted cup-2)) "
            "(7.0 (navigation-failed no-path)) "
            "(7.5 (object-put-down cup-2 (3.0 1.0 0.8))))");
  EXPECT_EQ(rows("(?o ?arm ?why)", "(occurs (grasp-failed ?o ?arm ?why) ?t)"),
            "((cup-1 left out-of-reach))");
  EXPECT_EQ(values("?t", "(occurs (object-lifted cup-2) ?t)"), "(6.5)");
  EXPECT_TRUE(proves("(occurs (collision ?a ?b) 4.7)"));
  EXPECT_FALSE(proves("(occurs (collision ?a ?b) 4.8)"));
  EXPECT_FALSE(proves("(occurs (teleported ?x) ?t)"));
}

TEST_F(TracePredicates, TaskLocationsComeFromTheNearestAncestorOrTheOneAtLocationInside) {
  // Task 1 (the top level) and task 2 (the pick-up goal) contain the one at-location, task 3;
  // task 4 runs inside it.
  EXPECT_EQ(rows("(?t ?p)", "(task-location ?t ?p)"),
            "((1 (1.01 2.0 0.5)) (2 (1.01 2.0 0.5)) (3 (1.01 2.0 0.5)) (4 (1.01 2.0 0.5)))");
  EXPECT_EQ(values("?p", "(task-location 4 ?p)"), "((1.01 2.0 0.5))");
  EXPECT_EQ(values("?p", "(task-location 2 ?p)"), "((1.01 2.0 0.5))");
  EXPECT_EQ(values("?p", "(task-location 5 ?p)"), "nil");
  EXPECT_EQ(values("?d", "(task-location-designator 4 ?d)"), "(7)");
  EXPECT_EQ(values("?t", "(task-location-designator ?t 7)"), "(1 2 3 4)");
  EXPECT_EQ(
      values("?sol", "(and (task-location-designator 4 ?d) (designator-solution ?d ?c ?x ?sol))"),
      "((1.0 2.0 0.5))");
}

TEST_F(TracePredicates, Beliefs) {
  EXPECT_EQ(rows("(?o ?p ?c)", "(belief ?o ?p ?c)"),
            "((cup-1 (1.52 2.5 0.8) (0.005 0.0 0.005)) (cup-2 (2.0 2.5 0.8) (0.02 0.0 0.02)))");
  EXPECT_EQ(values("?p", "(belief cup-1 ?p ?c)"), "((1.52 2.5 0.8))");
  EXPECT_EQ(values("?p", "(belief cup-3 ?p ?c)"), "nil");
  EXPECT_EQ(values("?t", "(belief-at cup-1 ?p ?c ?t)"), "(3.5 5.5)");
  EXPECT_EQ(rows("(?o ?t)", "(belief-at ?o ?p ?c ?t)"), "((cup-1 3.5) (cup-2 4.0) (cup-1 5.5))");
  EXPECT_EQ(values("?o", "(belief-at ?o ?p ?c 4.0)"), "(cup-2)");
}

TEST_F(TracePredicates, DesignatorSolutions) {
  EXPECT_EQ(rows("(?d ?c ?x ?s)", "(designator-solution ?d ?c ?x ?s)"),
            "((7 :location ((to reach) (obj cup-1)) (1.0 2.0 0.5)) "
            "(8 :object ((type cup) (name cup-1)) cup-1))");
  EXPECT_EQ(values("?s", "(designator-solution 8 ?c ?x ?s)"), "(cup-1)");
  EXPECT_EQ(values("?d", "(designator-solution ?d :location ?x ?s)"), "(7)");
  EXPECT_EQ(values("?s", "(designator-solution 9 ?c ?x ?s)"), "nil");
}

TEST_F(TracePredicates, FieldsRecordedAsTypedValuesAreThatLispData) {
  TraceBuilder b;
  b.at(0).task(1, std::nullopt, "(a)").finish(1, "succeeded", int64_t{42}, nullptr, nullptr);
  b.task(2, std::nullopt, "(b)").finish(2, "succeeded", nullptr, nullptr, nullptr);
  b.task(3, std::nullopt, "(c)").finish(3, "succeeded", Floats{1, 2.5}, nullptr, nullptr);
  b.task(4, std::nullopt, "(d)").finish(4, "succeeded", true, nullptr, nullptr);
  b.task(5, std::nullopt, "(e)").finish(5, "failed", nullptr, "boom", "nil");
  b.event("fluent", {{"task", nullptr}, {"name", "speed"}, {"value", int64_t{3}}});
  b.at(1).event("fluent", {{"task", nullptr}, {"name", "speed"}, {"value", 0.5}});
  b.at(2).event("fluent", {{"task", nullptr}, {"name", "speed"}, {"value", nullptr}});
  b.event("designator", {{"task", int64_t{1}},
                         {"designator", int64_t{1}},
                         {"class", "location"},
                         {"description", "((to see))"},
                         {"solution", Floats{1, 2, 0}}});
  trace = b.trace;
  EXPECT_EQ(rows("(?t ?r)", "(task-result ?t ?r)"), "((1 42) (2 nil) (3 (1.0 2.5)) (4 t))");
  EXPECT_EQ(values("?e", "(task-error 5 ?e)"), "((error \"boom\"))");
  EXPECT_EQ(rows("(?v ?t)", "(holds (fluent-value speed ?v) (at ?t))"),
            "((3 0.0) (0.5 1.0) (nil 2.0))");
  EXPECT_EQ(values("?s", "(designator-solution 1 ?c ?d ?s)"), "((1.0 2.0 0.0))");
}

TEST_F(TracePredicates, AnswersSurviveGarbageCollectionBetweenThem) {
  lisp.eval("(defun collect (x) (make-list 10000) (gc) x)");
  EXPECT_EQ(rows("(?n ?v ?t)", "(and (holds (fluent-value ?n ?v) (at ?t)) (lisp-pred collect t))"),
            "(((door-state kitchen) open 1.0) ((door-state kitchen) closed 4.0) "
            "(robot-moving t 2.0) (robot-moving nil 3.0))");
  EXPECT_EQ(rows("(?o ?p)", "(and (belief-at ?o ?p ?c ?t) (lisp-pred collect ?p))"),
            "((cup-1 (1.5 2.5 0.8)) (cup-2 (2.0 2.5 0.8)) (cup-1 (1.52 2.5 0.8)))");
}

TEST_F(TracePredicates, NoTraceOrAnEmptyOneHasNoAnswers) {
  const char* queries[] = {"(task ?t)",
                           "(subtask+ ?a ?d)",
                           "(task-status ?t ?s)",
                           "(holds ?f (at 1.0))",
                           "(occurs ?e ?t)",
                           "(belief ?o ?p ?c)",
                           "(designator-solution ?d ?c ?x ?s)"};
  current = nullptr;
  for (const char* q : queries) EXPECT_EQ(all(q), "nil") << q;
  Trace empty;
  current = &empty;
  for (const char* q : queries) EXPECT_EQ(all(q), "nil") << q;
}

TEST_F(TracePredicates, AGrowingTraceIsIndexedAgain) {
  EXPECT_EQ(values("?c", "(subtask 5 ?c)"), "nil");
  lisp.eval("(defparameter *pending* (prolog '(task ?t)))");  // one answer computed
  TraceBuilder more;
  more.at(8).event("task-created", {{"task", int64_t{6}},
                                    {"parent", int64_t{5}},
                                    {"path", "((put-down cup-2))"},
                                    {"name", "(put-down cup-2)"}});
  more.status(6, "running");
  more.fluent("robot-moving", "t");
  trace.events.insert(trace.events.end(), more.trace.events.begin(), more.trace.events.end());

  EXPECT_EQ(values("?t", "(task ?t)"), "(1 2 3 4 5 6)");
  EXPECT_EQ(values("?c", "(subtask 5 ?c)"), "(6)");
  EXPECT_EQ(values("?a", "(subtask+ ?a 6)"), "(5 1)");
  EXPECT_TRUE(proves("(holds (task-status 6 :running) (at 8.0))"));
  EXPECT_EQ(values("?t", "(holds (fluent-value robot-moving t) (at ?t))"), "(2.0 8.0)");
  // Answers drawn before the trace grew keep reading the index they started on.
  EXPECT_EQ(ev("(mapcar (lambda (b) (cdr (assoc '?t b))) (force-ll *pending*))"), "(1 2 3 4 5)");
}

TEST_F(TracePredicates, AnotherTraceUnderTheSamePointerIsIndexedAfresh) {
  EXPECT_TRUE(proves("(task 1)"));
  TraceBuilder other;
  for (int64_t id = 100; id < 160; ++id) other.task(id, std::nullopt, "(step)");
  trace = other.trace;  // same address, more events, different ones
  EXPECT_FALSE(proves("(task 1)"));
  EXPECT_EQ(ev("(length (force-ll (prolog '(task ?t))))"), "60");
  EXPECT_EQ(values("?n", "(task-name 159 ?n)"), "((step))");
}

TEST_F(TracePredicates, ObjectTruthComesFromTheWorldEventsThatKnowIt) {
  // The fixture's grasp events carry no truth, as a trace from before it or a real robot's.
  EXPECT_EQ(all("(object-truth ?o ?p ?t)"), "nil");
  TraceBuilder b;
  b.at(1).world("object-perceived", "cup-1", "", "", {0, 0, 0}, {1.5, 2.5, 0.8});
  b.at(2).event("world", {{"event", "grasp-failed"},
                          {"subject", "cup-1"},
                          {"other", "left"},
                          {"reason", "missed-object"},
                          {"pose", Floats{1, 2, 0.5}},
                          {"truth", Floats{1.52, 2.48, 0.8}},
                          {"covariance", Floats{0, 0, 0}}});
  b.at(3).event("world", {{"event", "grasp-succeeded"},
                          {"subject", "cup-2"},
                          {"other", "right"},
                          {"reason", ""},
                          {"pose", Floats{1, 2, 0.5}},
                          {"truth", Floats{2, 2.5, 0.8}},
                          {"covariance", Floats{0, 0, 0}}});
  trace = b.trace;
  EXPECT_EQ(rows("(?o ?p ?t)", "(object-truth ?o ?p ?t)"),
            "((cup-1 (1.52 2.48 0.8) 2.0) (cup-2 (2.0 2.5 0.8) 3.0))");
  EXPECT_EQ(values("?t", "(object-truth cup-2 ?p ?t)"), "(3.0)");
  EXPECT_EQ(values("?p", "(object-truth cup-3 ?p ?t)"), "nil");
  EXPECT_FALSE(proves("(object-truth 42 ?p ?t)"));
  EXPECT_TRUE(proves("(object-truth cup-1 (1.52 ?y 0.8) 2.0)"));
}

}  // namespace
}  // namespace arplan::plans
