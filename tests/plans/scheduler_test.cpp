// The scheduler as a host sees it: the trace events a run records, byte-identical traces from
// two runs, ten thousand tasks in one par, deep recursion and garbage collection inside tasks,
// and a fluent change waking its waiter on the very next scheduler step.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "plans/trace_io.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::plans {
namespace {

class SchedulerTest : public ::testing::Test {
 protected:
  SchedulerTest() : lisp(options()) {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
  }
  Interpreter::Options options() {
    Interpreter::Options o;
    o.output = &out;
    o.errors = &err;
    return o;
  }
  PlanRuntime& plans() { return PlanRuntime::of(lisp.runtime()); }
  std::string ev(std::string_view code) { return lisp.print(lisp.eval(code)); }
  std::string error_of(std::string_view code) {
    try {
      lisp.eval(code);
    } catch (const Error& e) {
      return e.condition_type() + ": " + e.message();
    }
    return "no error";
  }

  std::ostringstream out, err;
  Interpreter lisp;
};

std::string text(const TraceValue& v) {
  if (std::holds_alternative<std::nullptr_t>(v)) return "null";
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return "?";
}

// Each task event as "TIME KIND TASK DETAIL": the path of a created task, the status of a
// status change, and for an end also its result and error.
std::vector<std::string> task_events(const Trace& trace) {
  std::vector<std::string> lines;
  for (const TraceEvent& e : trace.events) {
    std::ostringstream line;
    line << e.time << " " << e.kind << " " << text(e.fields.at("task")) << " ";
    if (e.kind == "task-created") {
      line << text(e.fields.at("path")) << " parent " << text(e.fields.at("parent"));
    } else if (e.kind == "task-status") {
      line << text(e.fields.at("status"));
      if (e.fields.count("result"))
        line << " result " << text(e.fields.at("result")) << " error " << text(e.fields.at("error"))
             << " type " << text(e.fields.at("error-type"));
    } else {
      continue;
    }
    lines.push_back(line.str());
  }
  return lines;
}

TEST_F(SchedulerTest, ParWithAFailingChildRecordsEachTasksLife) {
  EXPECT_EQ(ev("(handler-case (top-level (par (wait-duration 1)"
               "                              (progn (wait-duration 2) (fail \"jammed\"))"
               "                              (wait-duration 5)))"
               "  (plan-failure () 'failed))"),
            "failed");
  // (par 1) fails at 2 s: the root hears of it before anything else runs, evaporates (par 2)
  // (which unwinds from its wait) and then fails with (par 1)'s failure. (par 0) ended at 1.
  // A task that waits stays :running, as in CRAM (only suspend makes it :suspended).
  const std::string failure = "jammed (in task ((par 1) (top-level anonymous)))";
  const std::vector<std::string> expected = {
      "0 task-created 1 ((top-level anonymous)) parent null",
      "0 task-status 1 running",
      "0 task-created 2 ((par 0) (top-level anonymous)) parent 1",
      "0 task-created 3 ((par 1) (top-level anonymous)) parent 1",
      "0 task-created 4 ((par 2) (top-level anonymous)) parent 1",
      "0 task-status 2 running",
      "0 task-status 3 running",
      "0 task-status 4 running",
      "1 task-status 2 succeeded result nil error null type null",
      "2 task-status 3 failed result null error " + failure + " type plan-failure",
      "2 task-status 4 evaporated result null error null type null",
      "2 task-status 1 failed result null error " + failure + " type plan-failure",
  };
  EXPECT_EQ(task_events(plans().live_trace()), expected);
  // The scheduler keeps the tasks with their times after the run.
  const auto& tasks = plans().scheduler().tasks();
  ASSERT_EQ(tasks.size(), 4u);
  EXPECT_EQ(tasks[3]->status, TaskStatus::Evaporated);
  EXPECT_EQ(tasks[3]->started_at, 0);
  EXPECT_EQ(tasks[3]->ended_at, 2);
  EXPECT_EQ(tasks[0]->ended_at, 2);
}

TEST_F(SchedulerTest, ASuspensionEntersTheTraceWithItsReason) {
  EXPECT_EQ(
      ev("(top-level (with-tags (par (:tag worker (wait-duration 3) 'done)"
         "  (progn (wait-duration 0.5)"
         "    (with-task-suspended (worker :reason \"the base moves\") (wait-duration 1))))))"),
      "(done nil)");
  // The worker (task 4) is suspended while the body runs; its wait's end (3 s) is not delayed.
  std::vector<std::string> worker;
  for (const TraceEvent& e : plans().live_trace().events) {
    if (e.kind != "task-status" || text(e.fields.at("task")) != "4") continue;
    std::ostringstream line;
    line << e.time << " " << text(e.fields.at("status"));
    if (e.fields.count("reason")) line << " because " << text(e.fields.at("reason"));
    worker.push_back(line.str());
  }
  EXPECT_EQ(worker, (std::vector<std::string>{"0 running", "0.5 suspended because the base moves",
                                              "1.5 running", "3 succeeded"}));
  // A saved trace keeps the reason.
  const std::string saved = trace_to_jsonl(plans().live_trace());
  EXPECT_NE(saved.find("\"reason\": \"the base moves\", \"status\": \"suspended\""),
            std::string::npos);
}

// A plan that uses every form, fluents and failures, with prints and a traced fluent.
constexpr const char* kBusyPlan = R"(
(defvar door (make-fluent :name 'door :traced t))
(def-plan fetch (x)
  (with-failure-handling ((plan-failure () (wait-duration 0.5) (return (list 'recovered x))))
    (pursue (progn (wait-duration x) (when (> x 2) (fail "too far: ~a" x)) x)
            (progn (wait-for door) 'door-opened))))
(def-top-level-plan busy ()
  (par (try-all (fetch 3) (fetch 1))
       (try-in-order (fail "no") (fetch 2.5))
       (seq (wait-duration 0.75) (setf (value door) 'open) (format t "door at ~a~%" (sim-time)))
       (par-loop (i '(1 2 3)) (unwind-protect (wait-duration (* i 0.4)) (push i *log*)))
       (partial-order ((:tag a (wait-duration 1)) (:tag b (fetch 4))) (:order a b))))
(defvar *log* nil)
)";

TEST_F(SchedulerTest, TheSamePlanGivesTheSameTraceByteForByte) {
  lisp.eval(kBusyPlan);
  lisp.eval("(busy)");
  const std::string first = trace_to_jsonl(plans().live_trace());
  const std::string first_out = out.str();
  lisp.eval("(setf (value door) nil)");
  lisp.eval("(busy)");
  const std::string second = trace_to_jsonl(plans().live_trace());
  EXPECT_EQ(first, second);
  EXPECT_EQ(out.str(), first_out + first_out);
  // It is a real trace: every task of the run, the traced fluent's change, several ends.
  EXPECT_GT(plans().scheduler().tasks().size(), 20u);
  EXPECT_NE(first.find("\"ev\": \"fluent\""), std::string::npos);
  EXPECT_NE(first.find("\"status\": \"evaporated\""), std::string::npos);
  EXPECT_NE(first.find("\"status\": \"failed\""), std::string::npos);
}

TEST_F(SchedulerTest, TenThousandTasksInOneParComplete) {
  lisp.eval("(defvar items (loop for i below 10000 collect i))");
  EXPECT_EQ(ev("(top-level (let ((r (par-loop (i items) (wait-duration (mod i 7)) (* 2 i))))"
               "  (list (length r) (reduce #'+ r) (nth 9999 r) (sim-time))))"),
            "(10000 99990000 19998 6.0)");
  const auto& tasks = plans().scheduler().tasks();
  ASSERT_EQ(tasks.size(), 10001u);
  for (const auto& t : tasks) EXPECT_EQ(t->status, TaskStatus::Succeeded);
  EXPECT_EQ(tasks[10000]->parent, tasks[0].get());
  EXPECT_EQ(lisp.print(lisp.eval("(car (car (car (last (task-tree)))))")), "(par-loop 9999)");
}

TEST_F(SchedulerTest, DeepRecursionInATaskIsALispError) {
  lisp.eval("(defun deep (n) (+ 1 (deep (+ n 1))))");
  // Which stack runs out first, the Lisp value stack or the C stack, depends on frame sizes
  // (sanitizer builds have larger ones); either way it is a stack-exhausted error in the task.
  // Its parent sees a task-error naming the task; the top-level plan's caller, the error itself.
  const std::string deep =
      ev("(top-level (handler-case (par (wait-duration 1) (deep 0))"
         "  (task-error (e) (format nil \"~a: ~a\" (type-of (task-error-original e)) e))))");
  EXPECT_EQ(deep.rfind("\"stack-exhausted: stack exhausted: ", 0), 0u) << deep;
  EXPECT_NE(deep.find("(in task ((par 1) (top-level anonymous)))"), std::string::npos) << deep;
  const std::string at_top = error_of("(top-level (par (wait-duration 1) (deep 0)))");
  EXPECT_EQ(at_top.rfind("stack-exhausted: stack exhausted: ", 0), 0u) << at_top;
  // C++ recursing over deep data (a fluent network nested two million deep) stops at the
  // task's own C stack guard: reading it, and whenever walking it before any read.
  lisp.eval(
      "(defvar chain (let ((f (make-fluent :value t)))"
      "  (dotimes (i 1000000) (setq f (fl-not (fl-not f)))) f))");
  const std::string too_deep = "stack exhausted: nesting too deep (the C stack is nearly used up)";
  EXPECT_EQ(
      ev("(top-level (handler-case (seq (value chain)) (task-error (e) (format nil \"~a\" e))))"),
      "\"" + too_deep + " (in task ((seq 0) (top-level anonymous)))\"");
  EXPECT_EQ(error_of("(top-level (seq (value chain)))"), "stack-exhausted: " + too_deep);
  EXPECT_EQ(error_of("(top-level (pursue (whenever (chain) (wait-duration 1)) (wait-duration 1)))"),
            "stack-exhausted: " + too_deep);
  // The runtime is intact afterwards.
  EXPECT_EQ(ev("(top-level (par 1 2))"), "(1 2)");
}

TEST_F(SchedulerTest, GarbageCollectionDuringARunKeepsEveryTasksData) {
  EXPECT_EQ(
      ev("(top-level"
         "  (let ((sums (par-loop (i (loop for i below 200 collect i))"
         "                (let ((l (loop for j below 500 collect (list i j (make-string 8)))))"
         "                  (wait-duration 1)"
         "                  (when (zerop (mod i 50)) (gc))"
         "                  (loop for j below 1000 collect (cons j j))"
         "                  (wait-duration 1)"
         "                  (reduce #'+ (mapcar #'cadr l))))))"
         "    (gc)"
         "    (list (length sums) (every (lambda (s) (= s 124750)) sums))))"),
      "(200 t)");
  // The tasks' names, paths and results survive the collections too.
  EXPECT_EQ(lisp.print(lisp.eval("(nth 200 (task-tree))")),
            "(((par-loop 199) (top-level anonymous)) . :succeeded)");
  EXPECT_EQ(ev("(gc) (task-code '((par-loop 7) (top-level anonymous)))").substr(0, 7), "(progn ");
}

TEST_F(SchedulerTest, AFluentChangeWakesItsWaiterOnTheNextStep) {
  lisp.define_native(
      "steps",
      [this](Interpreter& in, const Args&) {
        return in.integer(static_cast<int64_t>(plans().scheduler().steps()));
      },
      0, "The scheduler's steps so far in this run.");
  // When the setter changes the fluent, three siblings of it are ready to run; the waiter
  // still runs first, on the very next step.
  EXPECT_EQ(ev("(let ((f (make-fluent)) (log nil) (set-at nil))"
               "  (top-level"
               "    (par (progn (wait-for f) (push (list 'woke (steps)) log))"
               "         (progn (wait-duration 1)"
               "                (par (progn (setq set-at (steps)) (setf (value f) t))"
               "                     (push 'x log) (push 'y log) (push 'z log)))))"
               "  (list (- (cadr (car (last log))) set-at) (reverse (mapcar (lambda (e) (if (consp "
               "e) (car e) e)) log))))"),
            "(1 (woke x y z))");
}

}  // namespace
}  // namespace arplan::plans
