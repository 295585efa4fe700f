// The Lisp natives behind the plan forms (plans/lisp/20-tasks.lisp wraps them in macros):
// running top-level plans and child tasks, the clock, the trace, process modules, and the
// code tree.
#include <cmath>

#include "plans/control.hpp"
#include "plans/installers.hpp"
#include "plans/plan_runtime.hpp"
#include "runtime/errors.hpp"

namespace arplan::plans {

namespace {

PlanRuntime& plans_of(Ctx& cx) { return PlanRuntime::of(cx.rt); }

std::vector<Value> list_items(Ctx& cx, Value list, const char* what) {
  std::vector<Value> items;
  Value p = list;
  for (; p.is_cons(); p = cdr(p)) items.push_back(car(p));
  if (!p.is_nil()) type_error(cx, list, what);
  return items;
}

Value top_level(Ctx& cx, const Value* a, int) {
  return plans_of(cx).run_top_level(cx, a[0], a[1], a[2]);
}

ChildMode mode_of(Ctx& cx, Value v) {
  const std::string_view name = symbol_name(v);
  if (name == "seq") return ChildMode::Seq;
  if (name == "par") return ChildMode::Par;
  if (name == "pursue") return ChildMode::Pursue;
  if (name == "try-all") return ChildMode::TryAll;
  if (name == "try-in-order") return ChildMode::TryInOrder;
  type_error(cx, v, "one of :seq :par :pursue :try-all :try-in-order");
}

// (%run-children MODE NAMES THUNKS CODES OBJECTS): OBJECTS has a task object or nil per child
// (or is nil for none).
Value run_children_native(Ctx& cx, const Value* a, int) {
  const ChildMode mode = mode_of(cx, a[0]);
  const std::vector<Value> names = list_items(cx, a[1], "a list of task names");
  const std::vector<Value> thunks = list_items(cx, a[2], "a list of functions");
  const std::vector<Value> codes = list_items(cx, a[3], "a list of forms");
  std::vector<Value> objects = list_items(cx, a[4], "a list of task objects or nils");
  if (objects.empty()) objects.resize(thunks.size());
  if (names.size() != thunks.size() || codes.size() != thunks.size() ||
      objects.size() != thunks.size())
    simple_error(cx, "%run-children: as many names, forms and objects as functions are needed");
  std::vector<ChildSpec> specs;
  for (size_t i = 0; i < names.size(); ++i)
    specs.push_back({names[i], thunks[i], codes[i], objects[i]});
  return run_children(cx, mode, specs);
}

Value current_task(Ctx& cx, const Value*, int) {
  Task* t = Scheduler::task_of(cx);
  return t ? Value::fixnum(t->id) : Value::nil();
}

Value current_task_path(Ctx& cx, const Value*, int) {
  Task* t = Scheduler::task_of(cx);
  return t ? t->path : Value::nil();
}

Value task_replaced_code(Ctx& cx, const Value*, int) {
  Task* t = Scheduler::task_of(cx);
  return t ? t->replaced_code : Value::nil();
}

Value sim_time(Ctx& cx, const Value*, int) { return cx.rt.make_float(plan_time(cx)); }

Value wait_duration(Ctx& cx, const Value* a, int) {
  const double seconds = as_real(cx, a[0]);
  if (!std::isfinite(seconds) || seconds < 0)
    type_error(cx, a[0], "a duration: a finite number of seconds, at least 0");
  advance_time(cx, seconds);
  return Value::nil();
}

// (%trace-event KIND KEY VALUE ...): KIND and the keys are symbols or strings.
Value trace_event(Ctx& cx, const Value* a, int n) {
  if (n % 2 == 0) simple_error(cx, "%trace-event: keys and values must come in pairs");
  auto text_of = [&](Value v) -> std::string {
    if (v.is(Type::String)) return v.as<String>()->data;
    if (v.is(Type::Symbol)) return std::string(symbol_name(v));
    type_error(cx, v, "a symbol or a string");
  };
  std::map<std::string, TraceValue> fields;
  for (int i = 1; i + 1 < n; i += 2) fields[text_of(a[i])] = TraceRecorder::field(cx, a[i + 1]);
  plans_of(cx).record(cx, text_of(a[0]), std::move(fields));
  return Value::nil();
}

// (%set-run-header KEY VALUE): the next run's header holds VALUE printed readably under KEY
// (a string); nil removes the key.
Value set_run_header(Ctx& cx, const Value* a, int) {
  if (!a[0].is(Type::String)) type_error(cx, a[0], "a header key (a string)");
  std::map<std::string, TraceValue>& header = plans_of(cx).run_header();
  const std::string key = a[0].as<String>()->data;
  if (a[1].is_nil())
    header.erase(key);
  else
    header[key] = TraceRecorder::sexp(cx, a[1]);
  return a[1];
}

Value pm_execute_now(Ctx& cx, const Value* a, int) {
  if (!a[0].is(Type::Symbol) || a[0].is_nil()) type_error(cx, a[0], "a symbol naming the module");
  return plans_of(cx).execute(cx, std::string(symbol_name(a[0])), a[1]);
}

// (pm-execute MODULE ACTION [:timeout SECONDS]): with a timeout, %pm-execute-within races the
// action against the simulated clock.
Value pm_execute(Ctx& cx, const Value* a, int n) {
  if (n == 2) return pm_execute_now(cx, a, n);
  if (n != 4 || a[2] != cx.rt.keyword("timeout"))
    simple_error(cx, "pm-execute: after MODULE and ACTION only :timeout SECONDS may follow");
  const double seconds = as_real(cx, a[3]);
  if (!std::isfinite(seconds) || seconds < 0)
    type_error(cx, a[3], "a timeout: a finite number of seconds, at least 0");
  if (!a[0].is(Type::Symbol) || a[0].is_nil()) type_error(cx, a[0], "a symbol naming the module");
  if (!plans_of(cx).has_process_module(std::string(symbol_name(a[0]))))
    simple_error(cx,
                 "no process module named " + std::string(symbol_name(a[0])) + " is registered");
  return cx.call(Value::object(cx.rt.intern("%pm-execute-within")), {a[0], a[1], a[3]});
}

Value register_process_module_native(Ctx& cx, const Value* a, int) {
  if (!a[0].is(Type::Symbol) || a[0].is_nil()) type_error(cx, a[0], "a symbol naming the module");
  plans_of(cx).register_lisp_process_module(std::string(symbol_name(a[0])), a[1]);
  return a[0];
}

Value replace_task_code(Ctx& cx, const Value* a, int) {
  if (!a[0].is_cons()) type_error(cx, a[0], "a task path (a non-empty list)");
  plans_of(cx).code_tree().replace(TraceRecorder::sexp(cx, a[0]), a[1], a[2]);
  return a[0];
}

Value task_code(Ctx& cx, const Value* a, int) {
  CodeTree& tree = plans_of(cx).code_tree();
  const std::string path = TraceRecorder::sexp(cx, a[0]);
  if (const CodeTree::Replacement* r = tree.replacement(path)) return r->code;
  auto it = tree.recorded().find(path);
  return it == tree.recorded().end() ? Value::nil() : it->second;
}

// ((PATH-TEXT CODE THUNK) ...): every replacement, so a planner can put back the ones it found.
Value code_replacements(Ctx& cx, const Value*, int) {
  StackMark mark(cx);
  Value& list = cx.push(Value::nil());
  Value& path = cx.push(Value::nil());
  const auto& all = plans_of(cx).code_tree().replacements();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    path = cx.rt.make_string(it->first);
    path = cx.rt.list({path, it->second.code, it->second.thunk});
    list = cx.rt.cons(path, list);
  }
  return list;
}

// (%set-code-replacements LIST): exactly the replacements of LIST, as %code-replacements gives.
Value set_code_replacements(Ctx& cx, const Value* a, int) {
  CodeTree& tree = plans_of(cx).code_tree();
  std::vector<std::tuple<std::string, Value, Value>> entries;
  for (Value p = a[0]; p.is_cons(); p = cdr(p)) {
    Value e = car(p);
    if (!e.is_cons() || !car(e).is(Type::String))
      type_error(cx, e, "a replacement (PATH-TEXT CODE THUNK)");
    entries.emplace_back(car(e).as<String>()->data, car(cdr(e)), car(cdr(cdr(e))));
  }
  tree.clear_replacements();
  for (auto& [path, code, thunk] : entries) tree.replace(path, code, thunk);
  return a[0];
}

Value clear_code_replacements(Ctx& cx, const Value*, int) {
  plans_of(cx).code_tree().clear_replacements();
  return Value::nil();
}

// ((PATH . STATUS) ...) of the last run, in creation order.
Value task_tree(Ctx& cx, const Value*, int) {
  const auto& tasks = plans_of(cx).scheduler().tasks();
  Value list = Value::nil();
  for (size_t i = tasks.size(); i-- > 0;)
    list =
        cx.rt.cons(cx.rt.cons(tasks[i]->path, cx.rt.keyword(status_name(tasks[i]->status))), list);
  return list;
}

// (fail), (fail "format" args...), (fail 'type :initarg value ...). A native, so the failure
// is made, and later reported, at the plan's call of fail: its frame is the innermost with a
// source position.
Value fail(Ctx& cx, const Value* a, int n) {
  cx.rt.load_deferred(cx);  // plan-failure is defined by the plan layer's Lisp
  Runtime& rt = cx.rt;
  StackMark mark(cx);
  Value* base = cx.sp;
  if (n == 0 || a[0].is(Type::String)) {
    cx.push(Value::object(rt.intern("plan-failure")));
    if (n > 0) {
      cx.push(rt.keyword("format-control"));
      cx.push(a[0]);
      cx.push(rt.keyword("format-arguments"));
      Value rest = Value::nil();
      for (int i = n; i-- > 1;) rest = rt.cons(a[i], rest);
      cx.push(rest);
    }
  } else {
    for (int i = 0; i < n; ++i) cx.push(a[i]);
  }
  Value condition = a[0].is(Type::Condition) && n == 1
                        ? a[0]
                        : cx.call(Value::object(rt.intern("make-condition")), base,
                                  static_cast<int>(cx.sp - base));
  cx.push(condition);
  cx.call(Value::object(rt.intern("error")), {condition});
  simple_error(cx, "fail: the failure was not signalled");
}

Value scheduler_steps(Ctx& cx, const Value*, int) {
  return Value::fixnum(static_cast<int64_t>(plans_of(cx).scheduler().steps()));
}

}  // namespace

void install_task_natives(Runtime& rt) {
  PlanRuntime::of(rt);
  rt.define_native("%top-level", top_level, 3,
                   "(%top-level NAME THUNK CODE): runs THUNK as the root task of a new run.");
  rt.define_native("%run-children", run_children_native, 5,
                   "(%run-children MODE NAMES THUNKS CODES OBJECTS): behind seq, par, pursue, "
                   "try-all, try-in-order and partial-order.");
  rt.define_native("current-task", current_task, 0,
                   "The id of the task running this code, or nil outside a plan.");
  rt.define_native("current-task-path", current_task_path, 0,
                   "The path of the task running this code, innermost first; nil outside a plan.");
  rt.define_native("%task-replaced-code", task_replaced_code, 0,
                   "The code the running task's replacement stands in for; nil when it runs its "
                   "own code.");
  rt.define_native("sim-time", sim_time, 0, "The simulated clock of the current run, in seconds.");
  rt.define_native("wait-duration", wait_duration, 1,
                   "(wait-duration SECONDS): lets SECONDS of simulated time pass for this task.");
  rt.define_native("%trace-event", trace_event, Arity::at_least(1),
                   "(%trace-event KIND KEY VALUE ...): adds an event to the run's trace.");
  rt.define_native("%set-run-header", set_run_header, 2,
                   "(%set-run-header KEY VALUE): records VALUE under KEY in the next run's trace "
                   "header; nil removes it.");
  rt.define_native("pm-execute", pm_execute, Arity(2, 4),
                   "(pm-execute MODULE ACTION [:timeout SECONDS]): runs ACTION on the process "
                   "module named MODULE; past SECONDS of simulated time the action evaporates "
                   "and a process-module-timeout fails the calling task.");
  rt.define_native("%pm-execute", pm_execute_now, 2,
                   "(%pm-execute MODULE ACTION): pm-execute without a timeout.");
  rt.define_native("register-process-module", register_process_module_native, 2,
                   "(register-process-module NAME FUNCTION): FUNCTION runs each action given to "
                   "the module NAME.");
  rt.define_native("%replace-task-code", replace_task_code, 3,
                   "(%replace-task-code PATH CODE THUNK): behind replace-task-code.");
  rt.define_native("task-code", task_code, 1,
                   "(task-code PATH): the code the node at PATH runs: its replacement if it has "
                   "one, else what it ran in the last run.");
  rt.define_native("%code-replacements", code_replacements, 0,
                   "((PATH-TEXT CODE THUNK) ...): the code-tree replacements in place.");
  rt.define_native("%set-code-replacements", set_code_replacements, 1,
                   "(%set-code-replacements LIST): puts exactly LIST's replacements in place.");
  rt.define_native("clear-code-replacements", clear_code_replacements, 0,
                   "Forgets every replace-task-code.");
  rt.define_native("fail", fail, Arity::at_least(0),
                   "(fail), (fail \"format\" args...) or (fail 'failure-type :initarg value ...): "
                   "signals a plan failure in the current task.");
  rt.define_native("%scheduler-steps", scheduler_steps, 0,
                   "Tasks resumed so far in this run, for benchmarks and tests.");
  rt.define_native("task-tree", task_tree, 0,
                   "The last run's tasks as ((PATH . STATUS) ...), in creation order.");
}

}  // namespace arplan::plans
