#include "plans/control.hpp"

#include <exception>

#include "plans/plan_runtime.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {

namespace {

[[noreturn]] void signal_composite_failure(Ctx& cx, const std::vector<Task*>& children) {
  StackMark mark(cx);
  Value errors = Value::nil();
  cx.push(errors);
  Value* slot = cx.sp - 1;
  for (size_t i = children.size(); i-- > 0;) *slot = cx.rt.cons(children[i]->error, *slot);
  throw_condition(cx, cx.call(Value::object(cx.rt.intern("%composite-failure")), {*slot}));
}

Value results_of(Ctx& cx, const std::vector<Task*>& children) {
  Value list = Value::nil();
  for (size_t i = children.size(); i-- > 0;) list = cx.rt.cons(children[i]->result, list);
  return list;
}

class Join {
 public:
  Join(Ctx& cx, Scheduler& s, std::vector<Task*>& kids) : cx_(cx), s_(s), kids_(kids) {}

  Value sequential(const std::vector<ChildSpec>& specs, bool until_success) {
    Value last = Value::nil();
    for (const ChildSpec& spec : specs) {
      Task* k = s_.spawn(cx_, spec.name, spec.thunk, spec.code, spec.object);
      kids_.push_back(k);
      s_.await_end(cx_, {k});
      if (k->status == TaskStatus::Succeeded) {
        if (until_success) return k->result;
        last = k->result;
      } else if (!until_success) {
        signal_failure_of(cx_, k);
      }
    }
    if (until_success) signal_composite_failure(cx_, kids_);
    return last;
  }

  Value parallel(ChildMode mode, const std::vector<ChildSpec>& specs) {
    for (const ChildSpec& spec : specs)
      kids_.push_back(s_.spawn(cx_, spec.name, spec.thunk, spec.code, spec.object));
    // The children's ends, in the order they happened; each is looked at once.
    const std::vector<Task*>& ended = Scheduler::task_of(cx_)->ended_children;
    for (size_t seen = 0;; s_.wait(cx_)) {
      for (; seen < ended.size(); ++seen) {
        Task* k = ended[seen];
        const bool decides = mode == ChildMode::Pursue ||
                             (mode == ChildMode::Par && k->status == TaskStatus::Failed) ||
                             (mode == ChildMode::TryAll && k->status == TaskStatus::Succeeded);
        if (decides) return decide(k);
      }
      if (seen == kids_.size()) {
        if (mode == ChildMode::TryAll) signal_composite_failure(cx_, kids_);
        return mode == ChildMode::Par ? results_of(cx_, kids_) : Value::nil();
      }
    }
  }

 private:
  // `decider` settles the parent: the others evaporate, and once they have ended the parent
  // takes its value or its failure.
  Value decide(Task* decider) {
    for (Task* k : kids_)
      if (k != decider) s_.evaporate(k);
    s_.await_end(cx_, kids_);
    if (decider->status != TaskStatus::Succeeded) signal_failure_of(cx_, decider);
    return decider->result;
  }

  Ctx& cx_;
  Scheduler& s_;
  std::vector<Task*>& kids_;
};

}  // namespace

void signal_failure_of(Ctx& cx, Task* task) {
  Value e = task->error;
  Value kind = e.is(Type::Condition) ? e.as<Condition>()->kind : Value::nil();
  if (!cx.rt.subtype_of(kind, Value::object(cx.rt.intern("plan-failure"))))
    e = cx.call(Value::object(cx.rt.intern("%task-error")), {e, task->path});
  throw_condition(cx, e);
}

void signal_top_level_failure(Ctx& cx, Task* root) {
  Value e = root->error;
  Value kind = e.is(Type::Condition) ? e.as<Condition>()->kind : Value::nil();
  if (cx.rt.subtype_of(kind, Value::object(cx.rt.intern("task-error"))))
    e = cx.call(Value::object(cx.rt.intern("task-error-original")), {e});
  throw_condition(cx, e);
}

Value run_children(Ctx& cx, ChildMode mode, const std::vector<ChildSpec>& children) {
  Scheduler& s = PlanRuntime::of(cx.rt).scheduler();
  if (!Scheduler::task_of(cx)) simple_error(cx, "plan forms run inside a top-level plan");
  std::vector<Task*> kids;
  // Every earlier child of this task has ended (no join outlives its children), so the
  // record of ends starts afresh.
  Scheduler::task_of(cx)->ended_children.clear();
  Join join(cx, s, kids);
  std::exception_ptr pending;
  Value result;
  try {
    if (mode == ChildMode::Seq || mode == ChildMode::TryInOrder)
      result = join.sequential(children, mode == ChildMode::TryInOrder);
    else
      result = join.parallel(mode, children);
  } catch (...) {
    pending = std::current_exception();
  }
  if (pending) {
    // The parent is failing or evaporating; its children end first (outside the catch block,
    // since waiting switches fibers).
    for (Task* k : kids) s.evaporate(k);
    for (bool waited = false; !waited;) {
      std::exception_ptr evaporated;
      try {
        s.await_end(cx, kids);
        waited = true;
      } catch (const Fiber::Unwind&) {  // asked to evaporate meanwhile: that is the outcome now
        evaporated = std::current_exception();
      }
      if (evaporated) pending = evaporated;
    }
    std::rethrow_exception(pending);
  }
  return result;
}

}  // namespace arplan::plans
