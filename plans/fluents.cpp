// Fluents: values that tasks can wait on. A leaf fluent holds a value; a derived one (a fluent
// network node: fl-and, fl<, fl-funcall ...) computes its value from its inputs on demand, so
// it is never stale. Waiters register on the leaves under what they wait for, and a change
// wakes them ahead of the ready queue: a wait-for resumes on the very next scheduler step.
#include <algorithm>
#include <cmath>

#include "plans/installers.hpp"
#include "plans/plan_runtime.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {

namespace {

struct Fluent {
  Value name;                 // a symbol, or nil
  Value value;                // a leaf's value
  Value fn;                   // a derived fluent's function; nil for a leaf
  std::vector<Value> inputs;  // a derived fluent's inputs: fluents or plain values
  bool traced = false;
  uint64_t pulses = 0;         // a leaf's changes and pulses so far
  std::vector<Task*> waiters;  // a leaf's waiting tasks
};

const ForeignClass kFluentClass{"fluent",
                                [](void* data, Marker& m) {
                                  auto* f = static_cast<Fluent*>(data);
                                  m.mark(f->name);
                                  m.mark(f->value);
                                  m.mark(f->fn);
                                  for (Value v : f->inputs) m.mark(v);
                                },
                                [](void* data) { delete static_cast<Fluent*>(data); }};

Fluent* fluent_of(Value v) {
  return v.is(Type::Foreign) && v.as<Foreign>()->cls == &kFluentClass
             ? static_cast<Fluent*>(v.as<Foreign>()->data)
             : nullptr;
}

Fluent& leaf_argument(Ctx& cx, Value v) {
  Fluent* f = fluent_of(v);
  if (!f) type_error(cx, v, "a fluent");
  if (!f->fn.is_nil()) type_error(cx, v, "a fluent that holds its own value (not a derived one)");
  return *f;
}

// A fluent's current value; anything else is its own value.
Value value_of(Ctx& cx, Value v) {
  Fluent* f = fluent_of(v);
  if (!f) return v;
  if (f->fn.is_nil()) return f->value;
  cx.check_c_stack();
  StackMark mark(cx);
  Value* base = cx.sp;
  for (Value input : f->inputs) cx.push(value_of(cx, input));
  return cx.call(f->fn, base, static_cast<int>(f->inputs.size()));
}

// The leaves under v, in the order a depth-first walk meets them. Iterative: a network may be
// nested deeper than the C stack would allow (whenever walks it before any value is read).
void collect_leaves(Value v, std::vector<Fluent*>& out) {
  std::vector<Value> pending{v};
  while (!pending.empty()) {
    Fluent* f = fluent_of(pending.back());
    pending.pop_back();
    if (!f) continue;
    if (f->fn.is_nil()) {
      if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
      continue;
    }
    pending.insert(pending.end(), f->inputs.rbegin(), f->inputs.rend());
  }
}

uint64_t pulses_of(Value v) {
  std::vector<Fluent*> leaves;
  collect_leaves(v, leaves);
  uint64_t n = 0;
  for (Fluent* f : leaves) n += f->pulses;
  return n;
}

void pulse(Ctx& cx, Fluent& f) {
  f.pulses++;
  Scheduler& s = PlanRuntime::of(cx.rt).scheduler();
  for (Task* t : f.waiters) s.wake(t, /*urgent=*/true);
}

// The current task, registered as a waiter on every leaf under `v` while it lives.
class Waiting {
 public:
  Waiting(Ctx& cx, Value v) : task_(Scheduler::task_of(cx)) {
    if (!task_)
      simple_error(cx, "only a task can wait for a fluent: run plans inside a top-level plan");
    collect_leaves(v, leaves_);
    for (Fluent* f : leaves_) f->waiters.push_back(task_);
  }
  ~Waiting() {
    for (Fluent* f : leaves_) std::erase(f->waiters, task_);
  }
  Task* task() const { return task_; }
  bool can_change() const { return !leaves_.empty(); }

 private:
  Task* task_;
  std::vector<Fluent*> leaves_;
};

Value make_fluent(Ctx& cx, const Value* a, int) {
  if (!a[0].is_nil() && !a[0].is(Type::Symbol)) type_error(cx, a[0], "a symbol naming the fluent");
  auto* f = new Fluent{a[0], a[1], Value::nil(), {}, a[2].truthy(), 0, {}};
  return cx.rt.make_foreign(&kFluentClass, f);
}

Value make_derived(Ctx& cx, const Value* a, int n) {
  auto* f = new Fluent{Value::nil(), Value::nil(), a[0], {a + 1, a + n}, false, 0, {}};
  return cx.rt.make_foreign(&kFluentClass, f);
}

Value value_native(Ctx& cx, const Value* a, int) { return value_of(cx, a[0]); }

Value set_value(Ctx& cx, const Value* a, int) {
  Fluent& f = leaf_argument(cx, a[0]);
  f.value = a[1];
  if (f.traced)
    PlanRuntime::of(cx.rt).record(
        cx, "fluent",
        {{"name", TraceRecorder::sexp(cx, f.name)}, {"value", TraceRecorder::sexp(cx, a[1])}});
  pulse(cx, f);
  return a[1];
}

Value pulse_native(Ctx& cx, const Value* a, int) {
  pulse(cx, leaf_argument(cx, a[0]));
  return Value::nil();
}

// (%wait-for FLUENT TIMEOUT): FLUENT's value once it is non-nil, or nil when TIMEOUT (seconds,
// or nil for none) passes first.
Value wait_for(Ctx& cx, const Value* a, int) {
  // The timeout is checked first, so a bad one is an error whether or not the fluent is
  // already true.
  double timeout = -1;
  if (!a[1].is_nil()) {
    timeout = a[1].is_fixnum()       ? static_cast<double>(a[1].as_fixnum())
              : a[1].is(Type::Float) ? a[1].as<Float>()->value
                                     : -1;
    if (!std::isfinite(timeout) || timeout < 0)
      type_error(cx, a[1], "a timeout: a number of seconds, at least 0");
  }
  Value now = value_of(cx, a[0]);
  if (now.truthy()) return now;
  Waiting waiting(cx, a[0]);
  Scheduler& s = PlanRuntime::of(cx.rt).scheduler();
  if (!waiting.can_change() && timeout < 0)
    simple_error(cx, "wait-for on a value that no fluent can change would wait forever");
  Task* t = waiting.task();
  if (timeout >= 0) s.arm_timer(t, s.now() + timeout);
  struct Disarm {
    Scheduler& s;
    Task* t;
    ~Disarm() { s.disarm_timer(t); }
  } disarm{s, t};
  for (;;) {
    s.wait(cx);
    Value v = value_of(cx, a[0]);
    if (v.truthy()) return v;
    if (timeout >= 0 && !t->timer_armed) return Value::nil();
  }
}

// (%wait-for-pulse FLUENT SEEN): once FLUENT has been changed or pulsed more than SEEN times
// in all, that count (at once when SEEN is smaller already). Behind whenever.
Value wait_for_pulse(Ctx& cx, const Value* a, int) {
  if (!a[1].is_fixnum()) type_error(cx, a[1], "a pulse count");
  const int64_t seen = a[1].as_fixnum();
  auto count = [&] { return static_cast<int64_t>(pulses_of(a[0])); };
  if (count() > seen) return Value::fixnum(count());
  Waiting waiting(cx, a[0]);
  if (!waiting.can_change()) simple_error(cx, "whenever on a value that no fluent can change");
  Scheduler& s = PlanRuntime::of(cx.rt).scheduler();
  while (count() <= seen) s.wait(cx);
  return Value::fixnum(count());
}

Value fluent_p(Ctx& cx, const Value* a, int) {
  return fluent_of(a[0]) ? Value::object(cx.rt.sym.t) : Value::nil();
}

Value fluent_name(Ctx& cx, const Value* a, int) {
  Fluent* f = fluent_of(a[0]);
  if (!f) type_error(cx, a[0], "a fluent");
  return f->name;
}

}  // namespace

void install_fluent_natives(Runtime& rt) {
  rt.define_native("%make-fluent", make_fluent, 3,
                   "(%make-fluent NAME VALUE TRACED): behind make-fluent.");
  rt.define_native("fl-funcall", make_derived, Arity::at_least(1),
                   "(fl-funcall FUNCTION ARG ...): a fluent whose value is FUNCTION applied to the "
                   "values of the ARGs (fluents or plain values), recomputed on every read.");
  rt.define_native("value", value_native, 1,
                   "(value FLUENT): its current value; anything that is not a fluent is returned "
                   "as it is. (setf (value FLUENT) V) changes a fluent and wakes its waiters.");
  rt.define_native("%set-fluent-value", set_value, 2, "(%set-fluent-value FLUENT V): behind setf.");
  rt.define_native("pulse", pulse_native, 1,
                   "(pulse FLUENT): wakes FLUENT's waiters as a change would, value unchanged.");
  rt.define_native("%wait-for", wait_for, 2, "(%wait-for FLUENT TIMEOUT): behind wait-for.");
  rt.define_native("%wait-for-pulse", wait_for_pulse, 2,
                   "(%wait-for-pulse FLUENT SEEN): behind whenever.");
  rt.define_native("fluent-p", fluent_p, 1, "True when the argument is a fluent.");
  rt.define_native("fluent-name", fluent_name, 1, "The name a fluent was made with, or nil.");
}

}  // namespace arplan::plans
