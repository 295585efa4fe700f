#include "plans/scheduler.hpp"

#include <cmath>
#include <exception>

#include "plans/control.hpp"
#include "plans/fluents.hpp"
#include "plans/task_objects.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {

namespace {

// Task stacks are reserved, not committed: 10,000 tasks cost address space, and a deep
// recursion inside one still ends in a Lisp error at its own guard.
constexpr FiberStackSize kTaskStack{size_t{64} << 20, size_t{1} << 18};

// (goal (achieve x)) as (goal (achieve x) 2): the second sibling of that name.
Value with_occurrence(Runtime& rt, Value name, int n) {
  std::vector<Value> items;
  for (Value p = name; p.is_cons(); p = cdr(p)) items.push_back(car(p));
  Value out = rt.cons(Value::fixnum(n), Value::nil());
  for (size_t i = items.size(); i-- > 0;) out = rt.cons(items[i], out);
  return out;
}

}  // namespace

const char* status_name(TaskStatus s) {
  switch (s) {
    case TaskStatus::Created:
      return "created";
    case TaskStatus::Running:
      return "running";
    case TaskStatus::Suspended:
      return "suspended";
    case TaskStatus::Succeeded:
      return "succeeded";
    case TaskStatus::Failed:
      return "failed";
    case TaskStatus::Evaporated:
      return "evaporated";
  }
  return "unknown";
}

Scheduler::Scheduler(Runtime& rt, TraceRecorder& recorder, CodeTree& code_tree)
    : rt_(rt), recorder_(recorder), code_tree_(code_tree) {}

Scheduler::~Scheduler() { tear_down(); }

Task* Scheduler::make_task(Ctx& cx, Task* parent, Value name, Value thunk, Value code) {
  tasks_.push_back(std::make_unique<Task>());
  Task* t = tasks_.back().get();  // rooted from here on: trace() marks every task
  t->id = static_cast<uint32_t>(tasks_.size());
  t->parent = parent;
  t->name = name;
  t->thunk = thunk;
  t->code = code;
  t->created_at = now_;
  std::string name_text = TraceRecorder::sexp(cx, name);
  if (parent) {
    // A repeated name among siblings gets its occurrence number, so each path is unique and
    // the same from one run to the next.
    if (int seen = parent->child_names[name_text]++; seen > 0) {
      t->name = with_occurrence(rt_, name, seen + 1);
      name_text = TraceRecorder::sexp(cx, t->name);
    }
    parent->children.push_back(t);
  }
  t->path = rt_.cons(t->name, parent ? parent->path : Value::nil());
  const std::string path_text = TraceRecorder::sexp(cx, t->path);
  if (const CodeTree::Replacement* r = code_tree_.replacement(path_text)) {
    t->replaced_code = t->code;
    t->thunk = r->thunk;
    t->code = r->code;
  }
  code_tree_.record(path_text, t->code);
  recorder_.record(now_, "task-created",
                   {{"task", int64_t{t->id}},
                    {"parent", parent ? TraceValue{int64_t{parent->id}} : TraceValue{nullptr}},
                    {"path", path_text},
                    {"name", name_text}});
  // A child of a task being suspended is suspended with it.
  t->suspend_requested = parent && parent->suspend_requested;
  return t;
}

Value Scheduler::run(Ctx& cx, Value name, Value thunk, Value code) {
  if (running_ || task_of(cx))
    simple_error(cx, "a top-level plan cannot start while another one runs");
  tear_down();
  tasks_.clear();
  ++run_number_;
  now_ = 0;
  steps_ = 0;
  timer_sequence_ = 0;
  code_tree_.clear_recorded();
  running_ = true;
  interrupted_ = false;
  std::exception_ptr fatal;
  bool deadlocked = false;
  std::string deadlock;
  Task* root = nullptr;
  try {
    root = make_task(cx, nullptr, name, thunk, code);
    wake(root);
    bool evaporating_for_interrupt = false;
    while (!has_ended(root->status)) {
      // An interruption ends the whole run, whichever task it reached (or none, between two
      // steps): every task evaporates, running its cleanups, before any handler in the plan
      // could take it for a failure and retry.
      if (!evaporating_for_interrupt &&
          (interrupted_ || (rt_.interrupt_requested.load(std::memory_order_relaxed) &&
                            rt_.interrupt_requested.exchange(false, std::memory_order_relaxed)))) {
        interrupted_ = evaporating_for_interrupt = true;
        evaporate(root);
      }
      if (!urgent_.empty() || !ready_.empty()) {
        std::deque<Task*>& queue = urgent_.empty() ? ready_ : urgent_;
        Task* t = queue.front();
        queue.pop_front();
        t->queued = false;
        step(cx, t);
      } else if (!timers_.empty()) {
        now_ = timers_.begin()->first.first;
        while (!timers_.empty() && timers_.begin()->first.first == now_) {
          Task* t = timers_.begin()->second;
          disarm_timer(t);
          wake(t);
        }
      } else if (!deadlocked) {
        // Nothing can run and no time can pass: every task waits for something that no
        // task will do. The plan fails; its tasks evaporate, running their cleanups.
        deadlocked = true;
        deadlock = deadlock_report(cx);
        evaporate(root);
      } else {
        break;  // even the evaporation waits for nothing that will happen
      }
    }
  } catch (...) {
    fatal = std::current_exception();
  }
  running_ = false;
  if (fatal || !root || !has_ended(root->status)) {
    tear_down();
    if (fatal) std::rethrow_exception(fatal);
    simple_error(cx, "the plan's tasks wait for each other and cannot even evaporate");
  }
  if (interrupted_)
    signal_error(cx, rt_.sym.interrupted,
                 "interrupted at t=" + std::to_string(now_) +
                     " s of the plan: its tasks evaporated, their cleanups run");
  if (deadlocked) simple_error(cx, deadlock);
  if (root->status == TaskStatus::Failed) signal_top_level_failure(cx, root);
  return root->result;
}

std::string Scheduler::deadlock_report(Ctx& cx) {
  // The stuck tasks are the waiting ones with no child still running: their parents only
  // wait for them.
  std::vector<Task*> stuck;
  for (const auto& t : tasks_) {
    if (has_ended(t->status)) continue;
    bool waits_for_child = false;
    for (Task* c : t->children) waits_for_child |= !has_ended(c->status);
    if (!waits_for_child) stuck.push_back(t.get());
  }
  std::string text = "deadlock at t=" + std::to_string(now_) +
                     " s: every remaining task waits for something no task will do; waiting:";
  constexpr size_t kNamed = 5;
  for (size_t i = 0; i < stuck.size() && i < kNamed; ++i)
    text += (i ? ", " : " ") + TraceRecorder::sexp(cx, stuck[i]->path);
  if (stuck.size() > kNamed) text += " and " + std::to_string(stuck.size() - kNamed) + " more";
  return text;
}

Task* Scheduler::spawn(Ctx& cx, Value name, Value thunk, Value code, Value object) {
  Task* parent = task_of(cx);
  if (!parent) simple_error(cx, "plan forms run inside a top-level plan");
  Task* t = make_task(cx, parent, name, thunk, code);
  if (!object.is_nil()) {
    t->object = object;
    bind_task_object(cx, object, run_number_, t);
  }
  wake(t);
  return t;
}

void Scheduler::start_fiber(Task* t) {
  t->fiber = std::make_unique<Fiber>(
      rt_,
      [this, t](Ctx& fcx) {
        fcx.user = t;
        TaskStatus end = TaskStatus::Succeeded;
        try {
          act_on_requests(fcx, t);  // a suspension asked for before it started
          if (!t->object.is_nil())
            for (Value constraint : task_object_constraints(t->object))
              wait_until_true(fcx, constraint);
          t->result = fcx.call(t->thunk, nullptr, 0);
          act_on_requests(fcx, t);  // as in CRAM, a last look before it succeeds
        } catch (LispThrow& e) {
          t->error = e.condition.get();
          end = TaskStatus::Failed;
          if (t->error.is(Type::Condition) &&
              fcx.rt.subtype_of(t->error.as<Condition>()->kind,
                                Value::object(fcx.rt.sym.interrupted)))
            interrupted_ = true;
        } catch (NonLocalExit&) {
          t->error = make_condition(fcx, Value::object(fcx.rt.sym.control_error),
                                    "return-from or throw cannot leave the task it was made in");
          end = TaskStatus::Failed;
        } catch (Fiber::Unwind&) {
          end = TaskStatus::Evaporated;
        }
        t->status = end;
      },
      kTaskStack);
}

void Scheduler::step(Ctx& cx, Task* t) {
  if (has_ended(t->status)) return;
  if (t->status == TaskStatus::Created) {
    if (t->evaporating) {  // evaporated before it ever ran
      t->status = TaskStatus::Evaporated;
      finish(cx, t);
      return;
    }
    start_fiber(t);
    t->started_at = now_;
    set_status(cx, t, TaskStatus::Running);
  }
  ++steps_;
  running_task_ = t;
  t->fiber->resume();
  running_task_ = nullptr;
  if (t->fiber->finished()) finish(cx, t);
}

void Scheduler::finish(Ctx& cx, Task* t) {
  disarm_timer(t);
  t->evaporating = false;
  t->ended_at = now_;
  record_end(cx, t);
  t->fiber.reset();
  if (t->parent) {
    // The parent hears of a child's end before any sibling runs again: a par's first failure,
    // a pursue's first end or a try-all's first success evaporates the siblings at that
    // instant, instead of letting those already queued run on (a partial order's next step
    // among them, woken by the status fluent below).
    t->parent->ended_children.push_back(t);
    wake(t->parent, /*urgent=*/true);
  }
  if (!t->object.is_nil()) show_task_status(cx, t->object, t->status);
}

void Scheduler::set_status(Ctx& cx, Task* t, TaskStatus s) {
  t->status = s;
  std::map<std::string, TraceValue> fields{{"task", int64_t{t->id}}, {"status", status_name(s)}};
  if (s == TaskStatus::Suspended && t->suspend_reason.is(Type::String))
    fields["reason"] = t->suspend_reason.as<String>()->data;
  recorder_.record(now_, "task-status", std::move(fields));
  if (!t->object.is_nil()) show_task_status(cx, t->object, s);
  if (s == TaskStatus::Suspended && t->parent) wake(t->parent);  // it may wait for this
}

void Scheduler::record_end(Ctx& cx, Task* t) {
  std::map<std::string, TraceValue> fields{{"task", int64_t{t->id}},
                                           {"status", status_name(t->status)},
                                           {"result", nullptr},
                                           {"error", nullptr},
                                           {"error-type", nullptr}};
  if (t->status == TaskStatus::Succeeded) fields["result"] = TraceRecorder::sexp(cx, t->result);
  if (t->status == TaskStatus::Failed) {
    fields["error"] = condition_message(cx, t->error);
    Value type = t->error.is(Type::Condition) ? t->error.as<Condition>()->kind : Value::nil();
    fields["error-type"] = TraceRecorder::sexp(cx, type);
  }
  recorder_.record(now_, "task-status", std::move(fields));
}

void Scheduler::wait(Ctx& cx) {
  Task* t = task_of(cx);
  if (!t) simple_error(cx, "only a task can wait: run plans inside a top-level plan");
  if (!(t->evaporating && !t->unwinding)) Fiber::yield(cx);
  act_on_requests(cx, t);
}

void Scheduler::act_on_requests(Ctx& cx, Task* t) {
  if (t->suspend_requested && !t->evaporating) {
    // As in CRAM, its children (those made since the request too) are suspended first, and
    // then the task itself: once it shows :suspended, its whole subtree is.
    for (Task* child : t->children) suspend(child, t->suspend_reason);
    auto children_suspended = [t] {
      for (Task* child : t->children)
        if (!has_ended(child->status) && !child->evaporating &&
            child->status != TaskStatus::Suspended)
          return false;
      return true;
    };
    while (t->suspend_requested && !t->evaporating && !children_suspended()) Fiber::yield(cx);
    if (t->suspend_requested && !t->evaporating) {
      set_status(cx, t, TaskStatus::Suspended);
      while (t->suspend_requested && !t->evaporating) Fiber::yield(cx);
      if (!t->evaporating) set_status(cx, t, TaskStatus::Running);
    }
  }
  if (t->evaporating && !t->unwinding) {
    t->unwinding = true;
    prepare_deep_unwind(cx);
    throw Fiber::Unwind{};
  }
}

void Scheduler::suspend(Task* t, Value reason) {
  if (has_ended(t->status) || t->evaporating) return;
  t->suspend_requested = true;
  t->suspend_reason = reason;
  wake(t);  // a waiting task acts on it now
  for (Task* child : t->children) suspend(child, reason);
}

void Scheduler::wake_up(Task* t) {
  t->suspend_requested = false;
  t->suspend_reason = Value::nil();
  if (!has_ended(t->status)) wake(t);
  for (Task* child : t->children) wake_up(child);
}

void Scheduler::wake(Task* t, bool urgent) {
  if (t->queued || has_ended(t->status) || t == running_task_) return;
  t->queued = true;
  (urgent ? urgent_ : ready_).push_back(t);
}

void Scheduler::sleep(Ctx& cx, double seconds) {
  if (!std::isfinite(seconds) || seconds < 0)
    simple_error(cx, "a duration must be a finite number of seconds, at least 0");
  Task* t = task_of(cx);
  if (!t) simple_error(cx, "only a task can wait: run plans inside a top-level plan");
  arm_timer(t, now_ + seconds);
  while (t->timer_armed) wait(cx);
}

void Scheduler::arm_timer(Task* t, double time) {
  disarm_timer(t);
  t->timer = {time, timer_sequence_++};
  t->timer_armed = true;
  timers_[t->timer] = t;
}

void Scheduler::disarm_timer(Task* t) {
  if (!t->timer_armed) return;
  timers_.erase(t->timer);
  t->timer_armed = false;
}

void Scheduler::evaporate(Task* t) {
  if (has_ended(t->status) || t->evaporating) return;
  t->evaporating = true;
  for (Task* child : t->children) evaporate(child);
  disarm_timer(t);
  wake(t);
}

void Scheduler::await_end(Ctx& cx, const std::vector<Task*>& tasks) {
  for (Task* t : tasks)
    while (!has_ended(t->status)) wait(cx);
}

void Scheduler::tear_down() {
  // Leaves first: a parent unwinding never finds a child still suspended.
  for (size_t i = tasks_.size(); i-- > 0;) tasks_[i]->fiber.reset();
  running_task_ = nullptr;
  urgent_.clear();
  ready_.clear();
  timers_.clear();
}

void Scheduler::trace(Marker& m) const {
  for (const auto& t : tasks_) {
    m.mark(t->name);
    m.mark(t->path);
    m.mark(t->thunk);
    m.mark(t->code);
    m.mark(t->replaced_code);
    m.mark(t->result);
    m.mark(t->error);
    m.mark(t->object);
    m.mark(t->suspend_reason);
  }
}

}  // namespace arplan::plans
