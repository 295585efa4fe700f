// The natives behind task objects (plans/task_objects.hpp): making them, their status
// fluents, ordering constraints, and CRAM's suspend and wake-up.
#include "plans/task_objects.hpp"

#include <string>

#include "plans/fluents.hpp"
#include "plans/installers.hpp"
#include "plans/plan_runtime.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {

namespace {

struct TaskObject {
  Value name;                      // the tag's name
  Value status;                    // a fluent holding :created, :running, ... :evaporated
  std::vector<Value> constraints;  // fluents that must be true before the task starts
  uint64_t run = 0;                // the task it stands for: run and id, 0 until it exists
  uint32_t id = 0;
  bool suspend_pending = false;  // suspended before its task was made: the task starts so
  Value suspend_reason;
};

const ForeignClass kTaskObjectClass{"task",
                                    [](void* data, Marker& m) {
                                      auto* o = static_cast<TaskObject*>(data);
                                      m.mark(o->name);
                                      m.mark(o->status);
                                      m.mark(o->suspend_reason);
                                      for (Value c : o->constraints) m.mark(c);
                                    },
                                    [](void* data) { delete static_cast<TaskObject*>(data); }};

TaskObject* object_of(Value v) {
  return v.is(Type::Foreign) && v.as<Foreign>()->cls == &kTaskObjectClass
             ? static_cast<TaskObject*>(v.as<Foreign>()->data)
             : nullptr;
}

TaskObject& object_argument(Ctx& cx, Value v) {
  TaskObject* o = object_of(v);
  if (!o) type_error(cx, v, "a task (a with-tags tag)");
  return *o;
}

// The task an object stands for in the current run, or null if it has none (yet).
Task* task_of_object(Ctx& cx, const TaskObject& o) {
  return PlanRuntime::of(cx.rt).scheduler().task_in_run(o.run, o.id);
}

// (%make-task-object NAME)
Value make_task_object(Ctx& cx, const Value* a, int) {
  if (!a[0].is(Type::Symbol) || a[0].is_nil()) type_error(cx, a[0], "a symbol naming the tag");
  StackMark mark(cx);
  Value status = cx.push(make_leaf_fluent(cx, Value::nil(), cx.rt.keyword("created")));
  auto* o = new TaskObject;
  o->name = a[0];
  o->status = status;
  return cx.rt.make_foreign(&kTaskObjectClass, o);
}

Value task_object_p(Ctx& cx, const Value* a, int) {
  return object_of(a[0]) ? Value::object(cx.rt.sym.t) : Value::nil();
}

Value task_object_name(Ctx& cx, const Value* a, int) { return object_argument(cx, a[0]).name; }

Value status(Ctx& cx, const Value* a, int) { return object_argument(cx, a[0]).status; }

// (%add-task-constraint OBJECT FLUENT)
Value add_constraint(Ctx& cx, const Value* a, int) {
  TaskObject& o = object_argument(cx, a[0]);
  // A task that ended may run again (a tag in a loop), rebinding the object; one that runs
  // now is past ordering.
  Task* t = task_of_object(cx, o);
  if (t && t->status != TaskStatus::Created && !has_ended(t->status))
    simple_error(cx, "partial-order: the task " + std::string(symbol_name(o.name)) +
                         " has started already; order it before it runs");
  o.constraints.push_back(a[1]);
  return a[0];
}

// (%suspend OBJECT REASON), (wake-up OBJECT): a task object not yet bound to a task keeps
// the request for it.
Value suspend_native(Ctx& cx, const Value* a, int) {
  TaskObject& o = object_argument(cx, a[0]);
  if (!a[1].is_nil() && !a[1].is(Type::String)) type_error(cx, a[1], "a reason: a string or nil");
  if (Task* t = task_of_object(cx, o)) {
    PlanRuntime::of(cx.rt).scheduler().suspend(t, a[1]);
  } else {
    o.suspend_pending = true;
    o.suspend_reason = a[1];
  }
  return Value::nil();
}

Value wake_up_native(Ctx& cx, const Value* a, int) {
  TaskObject& o = object_argument(cx, a[0]);
  o.suspend_pending = false;
  o.suspend_reason = Value::nil();
  if (Task* t = task_of_object(cx, o)) PlanRuntime::of(cx.rt).scheduler().wake_up(t);
  return Value::nil();
}

Value task_object_path(Ctx& cx, const Value* a, int) {
  Task* t = task_of_object(cx, object_argument(cx, a[0]));
  return t ? t->path : Value::nil();
}

}  // namespace

void bind_task_object(Ctx& cx, Value object, uint64_t run, Task* t) {
  TaskObject& o = object_argument(cx, object);
  o.run = run;
  o.id = t->id;
  if (o.suspend_pending) {
    t->suspend_requested = true;
    t->suspend_reason = o.suspend_reason;
    o.suspend_pending = false;
  }
  set_fluent_value(cx, o.status, cx.rt.keyword(status_name(TaskStatus::Created)));
}

void show_task_status(Ctx& cx, Value object, TaskStatus s) {
  set_fluent_value(cx, object_argument(cx, object).status, cx.rt.keyword(status_name(s)));
}

const std::vector<Value>& task_object_constraints(Value object) {
  return object_of(object)->constraints;
}

void install_task_object_natives(Runtime& rt) {
  rt.define_native("%make-task-object", make_task_object, 1,
                   "(%make-task-object NAME): a task object for the tag NAME, standing for no "
                   "task yet; behind with-tags.");
  rt.define_native("task-object-p", task_object_p, 1, "True when the argument is a task object.");
  rt.define_native("%task-object-name", task_object_name, 1, "The tag name of a task object.");
  rt.define_native("status", status, 1,
                   "(status TASK): the fluent holding TASK's status, :created :running "
                   ":suspended :succeeded :failed or :evaporated.");
  rt.define_native("%add-task-constraint", add_constraint, 2,
                   "(%add-task-constraint TASK FLUENT): TASK starts only once FLUENT is true.");
  rt.define_native("%suspend", suspend_native, 2, "(%suspend TASK REASON): behind suspend.");
  rt.define_native("wake-up", wake_up_native, 1,
                   "(wake-up TASK): ends TASK's suspension (and its subtree's); nothing if it is "
                   "not suspended.");
  rt.define_native("task-object-path", task_object_path, 1,
                   "(task-object-path TASK): the path of the task TASK stands for, nil before it "
                   "is made.");
}

}  // namespace arplan::plans
