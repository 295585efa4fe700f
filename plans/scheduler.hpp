// The deterministic scheduler: every task of a run is a fiber, resumed one at a time from a
// FIFO ready queue, and time is a simulated clock that only advances when no task is ready
// (to the earliest timer a process module or wait-for armed). Nothing depends on wall time or
// addresses, so the same plan and seed give the same schedule and trace, byte for byte.
//
// Waiting never happens inside a C++ catch block (see UnwindProtectNode): a task switches
// fibers only from wait(), and evaporation reaches a task as Fiber::Unwind thrown out of it.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plans/code_tree.hpp"
#include "plans/task.hpp"
#include "plans/trace_recorder.hpp"

namespace arplan::plans {

class Scheduler {
 public:
  Scheduler(Runtime& rt, TraceRecorder& recorder, CodeTree& code_tree);
  ~Scheduler();
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  double now() const { return now_; }
  bool running() const { return running_; }
  // The task whose fiber runs cx, or null on the main context.
  static Task* task_of(Ctx& cx) { return static_cast<Task*>(cx.user); }
  // The tasks of the current or last run, in creation order (the root first).
  const std::vector<std::unique_ptr<Task>>& tasks() const { return tasks_; }
  uint64_t steps() const { return steps_; }  // fiber resumptions so far in this run

  // From the main context: runs `thunk` as the root task of a new run until the whole tree
  // has ended. Returns its result, or signals its failure in cx.
  Value run(Ctx& cx, Value name, Value thunk, Value code);

  // Which run is current (or last): task objects name their task by run and id.
  uint64_t run_number() const { return run_number_; }
  Task* task_in_run(uint64_t run, uint32_t id) const {
    return run == run_number_ && id >= 1 && id <= tasks_.size() ? tasks_[id - 1].get() : nullptr;
  }

  // From a task: a new child of the current task, queued to start. If the code tree holds a
  // replacement for the child's path, the child runs that instead of `thunk`. A task object
  // given (or nil) stands for the child from now on; the child starts once the object's
  // ordering constraints hold.
  Task* spawn(Ctx& cx, Value name, Value thunk, Value code, Value object = Value::nil());
  // Blocks the current task until something wakes it: the task waits (its status stays
  // :running). Throws Fiber::Unwind when the task is asked to evaporate; a requested
  // suspension takes effect here first.
  void wait(Ctx& cx);
  // CRAM's suspension of a task from outside: t and its subtree become :suspended at their
  // next suspension point (a wait, their start or their end) and stay so, timers running on,
  // until wake_up or evaporation.
  void suspend(Task* t, Value reason);
  void wake_up(Task* t);
  // Queues t to run. An urgent wake-up (a fluent changed, a child ended) runs before the tasks
  // already queued.
  void wake(Task* t, bool urgent = false);
  // Suspends the current task for `seconds` of simulated time.
  void sleep(Ctx& cx, double seconds);
  // Arms (or re-arms) a timer that wakes t at `time`; disarm cancels it.
  void arm_timer(Task* t, double time);
  void disarm_timer(Task* t);
  // Asks t and its subtree to evaporate; they unwind (running cleanups) when next resumed.
  void evaporate(Task* t);
  // Waits until every task in `tasks` has ended.
  void await_end(Ctx& cx, const std::vector<Task*>& tasks);

  void trace(Marker& m) const;

 private:
  Task* make_task(Ctx& cx, Task* parent, Value name, Value thunk, Value code);
  void step(Ctx& cx, Task* t);
  void start_fiber(Task* t);
  void finish(Ctx& cx, Task* t);
  void set_status(Ctx& cx, Task* t, TaskStatus s);
  // Suspends the current task if that was asked for, and unwinds it if it is to evaporate.
  void act_on_requests(Ctx& cx, Task* t);
  void record_end(Ctx& cx, Task* t);
  void tear_down();
  std::string deadlock_report(Ctx& cx);  // the error a deadlock ends the run with

  Runtime& rt_;
  TraceRecorder& recorder_;
  CodeTree& code_tree_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::deque<Task*> urgent_;
  std::deque<Task*> ready_;
  std::map<TimerKey, Task*> timers_;
  uint64_t timer_sequence_ = 0;
  uint64_t steps_ = 0;
  uint64_t run_number_ = 0;
  Task* running_task_ = nullptr;  // the task whose fiber runs now
  double now_ = 0;
  bool running_ = false;
  bool interrupted_ = false;  // Ctrl-C (Interpreter::interrupt) reached this run
};

}  // namespace arplan::plans
