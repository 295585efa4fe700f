#include "plans/plan_runtime.hpp"

#include <boost/context/detail/exception.hpp>
#include <exception>

#include "runtime/errors.hpp"
#include "runtime/fiber.hpp"

namespace arplan::plans {

namespace {

constexpr const char* kPlanRuntimeSymbol = "%plan-runtime";

const ForeignClass kPlanRuntimeClass{
    "plan-runtime", [](void* data, Marker& m) { static_cast<PlanRuntime*>(data)->trace(m); },
    [](void* data) { delete static_cast<PlanRuntime*>(data); }};

// Why a module's call ended other than by answering or by a plan failure of its own.
struct ModuleFault {
  std::string text;
  Value original = Value::nil();  // the Lisp error, if it was one
};

// Signals a process-module-failure in the calling task: a plan failure naming the module and,
// by its task-path, the task.
[[noreturn]] void signal_module_failure(Ctx& cx, const std::string& module, ModuleFault fault) {
  Runtime& rt = cx.rt;
  rt.load_deferred(cx);
  StackMark mark(cx);
  Value& original = cx.push(fault.original);
  Value& text = cx.push(rt.make_string("process module " + module + " failed: " + fault.text));
  Value& control = cx.push(rt.make_string("~a"));
  Value& args = cx.push(Value::nil());
  args = rt.cons(text, args);
  Value failure =
      cx.call(Value::object(rt.intern("make-condition")),
              {Value::object(rt.intern("process-module-failure")), rt.keyword("module"),
               Value::object(rt.intern(module)), rt.keyword("original"), original,
               rt.keyword("format-control"), control, rt.keyword("format-arguments"), args});
  throw_condition(cx, failure);
}

}  // namespace

PlanRuntime::PlanRuntime(Runtime& rt) : rt_(rt) {}

PlanRuntime& PlanRuntime::of(Runtime& rt) {
  Value v = rt.intern(kPlanRuntimeSymbol)->value;
  if (v.is(Type::Foreign) && v.as<Foreign>()->cls == &kPlanRuntimeClass)
    return *static_cast<PlanRuntime*>(v.as<Foreign>()->data);
  auto* created = new PlanRuntime(rt);
  rt.define_global(kPlanRuntimeSymbol, rt.make_foreign(&kPlanRuntimeClass, created));
  return *created;
}

Value PlanRuntime::run_top_level(Ctx& cx, Value name, Value thunk, Value code) {
  if (scheduler_.running() || Scheduler::task_of(cx))
    simple_error(cx, "a top-level plan cannot start while another one runs");
  use_live_trace();
  recorder_.clear(run_header_);
  return scheduler_.run(cx, name, thunk, code);
}

void PlanRuntime::record(Ctx& cx, std::string kind, std::map<std::string, TraceValue> fields) {
  if (!fields.count("task")) {
    Task* t = Scheduler::task_of(cx);
    fields["task"] = t ? TraceValue{int64_t{t->id}} : TraceValue{nullptr};
  }
  recorder_.record(scheduler_.now(), std::move(kind), std::move(fields));
}

void PlanRuntime::register_process_module(const std::string& name, ProcessModuleFn fn) {
  modules_[name].fn = std::move(fn);
}

void PlanRuntime::register_lisp_process_module(const std::string& name, Value fn) {
  lisp_modules_[name] = fn;
  register_process_module(name, [this, name](Ctx& cx, Value action) {
    return cx.call(lisp_modules_.at(name), {action});
  });
}

Value PlanRuntime::execute(Ctx& cx, const std::string& name, Value action) {
  auto it = modules_.find(name);
  if (it == modules_.end()) simple_error(cx, "no process module named " + name + " is registered");
  Task* self = Scheduler::task_of(cx);
  if (!self) simple_error(cx, "process modules run actions for tasks: call them inside a plan");
  Module& m = it->second;
  // Whatever ends this call (success, failure, evaporation) hands the module to the next task.
  struct Turn {
    Module& m;
    Scheduler& s;
    Task* self;
    ~Turn() {
      if (m.busy_with == self) {
        m.busy_with = nullptr;
        if (!m.queue.empty()) s.wake(m.queue.front());
      } else {
        std::erase(m.queue, self);
      }
    }
  } turn{m, scheduler_, self};
  if (m.busy_with) {
    m.queue.push_back(self);
    while (m.busy_with || m.queue.front() != self) scheduler_.wait(cx);
    m.queue.pop_front();
  }
  m.busy_with = self;
  StackMark mark(cx);
  cx.push(action);
  // Plan failures are the module's answer and pass as they are; so do evaporation, non-local
  // exits and an interruption. Anything else (a Lisp error, a C++ exception of any kind) must
  // not cross the task's fiber as it is: it becomes a plan failure that names the module. The
  // failure is signalled after the catch block, with the context as the call found it.
  ContextState state(cx);
  ModuleFault fault;
  try {
    return m.fn(cx, action);
  } catch (LispThrow& e) {
    Value c = e.condition.get();
    Value kind = c.is(Type::Condition) ? c.as<Condition>()->kind : Value::nil();
    if (!kind.is(Type::Symbol) || rt_.subtype_of(kind, Value::object(rt_.intern("plan-failure"))) ||
        !rt_.subtype_of(kind, Value::object(rt_.sym.error)))
      throw;
    fault = {condition_message(cx, c), c};
  } catch (NonLocalExit&) {
    throw;
  } catch (Fiber::Unwind&) {
    throw;
  } catch (const boost::context::detail::forced_unwind&) {
    throw;
  } catch (const std::exception& e) {
    fault.text = std::string("a C++ exception: ") + e.what();
  } catch (...) {
    fault.text = "a C++ exception that is not a std::exception";
  }
  state.restore(cx);
  cx.push(fault.original);
  signal_module_failure(cx, name, std::move(fault));
}

void PlanRuntime::trace(Marker& m) const {
  scheduler_.trace(m);
  code_tree_.trace(m);
  for (const auto& [name, fn] : lisp_modules_) m.mark(fn);
}

double plan_time(Ctx& cx) { return PlanRuntime::of(cx.rt).scheduler().now(); }

void advance_time(Ctx& cx, double seconds) {
  PlanRuntime::of(cx.rt).scheduler().sleep(cx, seconds);
}

}  // namespace arplan::plans
