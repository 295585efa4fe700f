// Fluents: values that tasks can wait on. A leaf fluent holds a value; a derived one (a fluent
// network node: fl-and, fl<, fl-funcall ...) computes its value from its inputs on demand, so
// it is never stale. Waiters register on the leaves under what they wait for, and a change
// wakes them ahead of the ready queue: a wait-for resumes on the very next scheduler step.
// A pulse fluent (fl-pulsed) is true once per pulse of what it watches, as CRAM's is.
#include "plans/fluents.hpp"

#include <algorithm>
#include <cmath>

#include "plans/installers.hpp"
#include "plans/plan_runtime.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {

namespace {

enum class FluentKind : uint8_t { Leaf, Network, Pulsed };

// CRAM's :handle-missed-pulses: what a pulse fluent does with pulses made before its value is
// read. :once and :never merge them into one true reading (:never ignores those made before
// the pulse fluent was), :always gives one true reading per pulse.
enum class MissedPulses : uint8_t { Once, Always, Never };

struct Fluent {
  FluentKind kind = FluentKind::Leaf;
  Value name;                 // a symbol, or nil
  Value value;                // a leaf's value
  Value fn;                   // a network's function
  std::vector<Value> inputs;  // a network's inputs (fluents or plain values); a pulse fluent's one
  bool traced = false;
  uint64_t pulses = 0;  // a leaf's changes and pulses so far; a pulse fluent's extra wake-ups
  std::vector<Task*> waiters;  // a leaf's waiting tasks
  MissedPulses missed = MissedPulses::Once;
  uint64_t processed = 0;  // a pulse fluent's pulses of its input accounted for so far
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
  if (f->kind != FluentKind::Leaf)
    type_error(cx, v, "a fluent that holds its own value (not a derived one)");
  return *f;
}

// The fluents under v, in the order a depth-first walk meets them: the leaves and the pulse
// fluents. Iterative: a network may be nested deeper than the C stack would allow (whenever
// walks it before any value is read).
void collect_sources(Value v, std::vector<Fluent*>& leaves, std::vector<Fluent*>* pulsed) {
  std::vector<Value> pending{v};
  while (!pending.empty()) {
    Fluent* f = fluent_of(pending.back());
    pending.pop_back();
    if (!f) continue;
    if (f->kind == FluentKind::Leaf) {
      if (std::find(leaves.begin(), leaves.end(), f) == leaves.end()) leaves.push_back(f);
      continue;
    }
    if (f->kind == FluentKind::Pulsed && pulsed &&
        std::find(pulsed->begin(), pulsed->end(), f) == pulsed->end())
      pulsed->push_back(f);
    pending.insert(pending.end(), f->inputs.rbegin(), f->inputs.rend());
  }
}

void collect_leaves(Value v, std::vector<Fluent*>& out) { collect_sources(v, out, nullptr); }

// The pulses under v so far: its leaves' changes and pulses, and the extra wake-ups of its
// pulse fluents (one per pulse an :always one still owes its reader).
uint64_t pulses_of(Value v) {
  std::vector<Fluent*> leaves, pulsed;
  collect_sources(v, leaves, &pulsed);
  uint64_t n = 0;
  for (Fluent* f : leaves) n += f->pulses;
  for (Fluent* f : pulsed) n += f->pulses;
  return n;
}

// A pulse fluent's reading: true while pulses of its input are unaccounted for. Reading it
// accounts for them: all at once, or one (and so, like CRAM's, it pulses itself to wake its
// reader for the next) with :always.
Value read_pulsed(Ctx& cx, Fluent& f) {
  const uint64_t seen = pulses_of(f.inputs[0]);
  if (f.processed >= seen) return Value::nil();
  if (f.missed == MissedPulses::Always) {
    ++f.processed;
    ++f.pulses;
  } else {
    f.processed = seen;
  }
  return Value::object(cx.rt.sym.t);
}

// A fluent's current value; anything else is its own value.
Value value_of(Ctx& cx, Value v) {
  Fluent* f = fluent_of(v);
  if (!f) return v;
  if (f->kind == FluentKind::Leaf) return f->value;
  if (f->kind == FluentKind::Pulsed) return read_pulsed(cx, *f);
  cx.check_c_stack();
  StackMark mark(cx);
  Value* base = cx.sp;
  for (Value input : f->inputs) cx.push(value_of(cx, input));
  return cx.call(f->fn, base, static_cast<int>(f->inputs.size()));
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
  auto* f = new Fluent;
  f->name = a[0];
  f->value = a[1];
  f->traced = a[2].truthy();
  return cx.rt.make_foreign(&kFluentClass, f);
}

// (%fluent-network FUNCTION INPUT ...): always a fluent, whatever the inputs.
Value make_network(Ctx& cx, const Value* a, int n) {
  auto* f = new Fluent;
  f->kind = FluentKind::Network;
  f->fn = a[0];
  f->inputs.assign(a + 1, a + n);
  return cx.rt.make_foreign(&kFluentClass, f);
}

// (%fl-pulsed FLUENT MODE): behind fl-pulsed.
Value make_pulsed(Ctx& cx, const Value* a, int) {
  if (!fluent_of(a[0])) type_error(cx, a[0], "a fluent");
  const std::string_view mode = a[1].is(Type::Symbol) ? symbol_name(a[1]) : "";
  auto* f = new Fluent;
  f->kind = FluentKind::Pulsed;
  f->inputs = {a[0]};
  if (mode == "once")
    f->missed = MissedPulses::Once;
  else if (mode == "always")
    f->missed = MissedPulses::Always;
  else if (mode == "never")
    f->missed = MissedPulses::Never;
  else {
    delete f;
    type_error(cx, a[1], "a :handle-missed-pulses of :once, :always or :never");
  }
  // :never ignores the pulses made before; :once and :always account for every one so far.
  if (f->missed == MissedPulses::Never) f->processed = pulses_of(a[0]);
  return cx.rt.make_foreign(&kFluentClass, f);
}

Value value_native(Ctx& cx, const Value* a, int) { return value_of(cx, a[0]); }

Value set_value(Ctx& cx, const Value* a, int) {
  set_fluent_value(cx, a[0], a[1]);
  return a[1];
}

Value pulse_native(Ctx& cx, const Value* a, int) {
  pulse(cx, leaf_argument(cx, a[0]));
  return Value::nil();
}

// `v`'s value once it is non-nil, or nil when `timeout` seconds (if at least 0) pass first.
Value wait_while_false(Ctx& cx, Value v, double timeout) {
  Value now = value_of(cx, v);
  if (now.truthy()) return now;
  Waiting waiting(cx, v);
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
    Value next = value_of(cx, v);
    if (next.truthy()) return next;
    if (timeout >= 0 && !t->timer_armed) return Value::nil();
  }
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
  return wait_while_false(cx, a[0], timeout);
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

Value make_leaf_fluent(Ctx& cx, Value name, Value value) {
  auto* f = new Fluent;
  f->name = name;
  f->value = value;
  return cx.rt.make_foreign(&kFluentClass, f);
}

void set_fluent_value(Ctx& cx, Value fluent, Value value) {
  Fluent& f = leaf_argument(cx, fluent);
  f.value = value;
  if (f.traced)
    PlanRuntime::of(cx.rt).record(
        cx, "fluent",
        {{"name", TraceRecorder::sexp(cx, f.name)}, {"value", TraceRecorder::sexp(cx, value)}});
  pulse(cx, f);
}

Value wait_until_true(Ctx& cx, Value fluent) { return wait_while_false(cx, fluent, -1); }

void install_fluent_natives(Runtime& rt) {
  rt.define_native("%make-fluent", make_fluent, 3,
                   "(%make-fluent NAME VALUE TRACED): behind make-fluent.");
  rt.define_native("%fluent-network", make_network, Arity::at_least(1),
                   "(%fluent-network FUNCTION INPUT ...): a fluent whose value is FUNCTION applied "
                   "to the values of the INPUTs (fluents or plain values), recomputed on every "
                   "read; behind fl-funcall and fl-apply.");
  rt.define_native("%fl-pulsed", make_pulsed, 2, "(%fl-pulsed FLUENT MODE): behind fl-pulsed.");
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
