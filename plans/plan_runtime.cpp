#include "plans/plan_runtime.hpp"

#include "runtime/errors.hpp"

namespace arplan::plans {

namespace {

constexpr const char* kPlanRuntimeSymbol = "%plan-runtime";

const ForeignClass kPlanRuntimeClass{
    "plan-runtime", [](void* data, Marker& m) { static_cast<PlanRuntime*>(data)->trace(m); },
    [](void* data) { delete static_cast<PlanRuntime*>(data); }};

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
  return m.fn(cx, action);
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
