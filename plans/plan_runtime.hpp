// The plan layer's state in one runtime: the scheduler and its task tree, the live trace, the
// code tree, the process modules, and the trace the predicates answer over. One per Runtime,
// reachable from it (install_plans creates it), so several interpreters never share a run.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "plans/code_tree.hpp"
#include "plans/scheduler.hpp"
#include "plans/trace.hpp"
#include "plans/trace_recorder.hpp"

namespace arplan::plans {

// A process module executes actions (navigation, perception, manipulation) for a robot: in
// projection the simulator's, on a robot its drivers. It runs in the calling task, may wait
// (advance_time) and signals a plan failure when the action fails.
using ProcessModuleFn = std::function<Value(Ctx& cx, Value action)>;

class PlanRuntime {
 public:
  explicit PlanRuntime(Runtime& rt);
  static PlanRuntime& of(Runtime& rt);  // made on first use, kept in the runtime's heap

  Runtime& runtime() { return rt_; }
  Scheduler& scheduler() { return scheduler_; }
  TraceRecorder& recorder() { return recorder_; }
  const Trace& live_trace() const { return live_; }
  CodeTree& code_tree() { return code_tree_; }

  // Metadata of the next run, written into its trace's header (plan, world, seed).
  std::map<std::string, TraceValue>& run_header() { return run_header_; }

  // Runs a top-level plan: a fresh trace, then the scheduler from the main context.
  Value run_top_level(Ctx& cx, Value name, Value thunk, Value code);

  // An event at the current simulated time, stamped with the current task (if any).
  void record(Ctx& cx, std::string kind, std::map<std::string, TraceValue> fields);

  // The trace the trace predicates answer over: a loaded one if any, else the live one.
  const Trace* current_trace() const { return loaded_ ? &*loaded_ : &live_; }
  void use_loaded_trace(Trace t) { loaded_ = std::move(t); }
  void use_live_trace() { loaded_.reset(); }

  void register_process_module(const std::string& name, ProcessModuleFn fn);
  // A module written in Lisp: `fn` is called with the action.
  void register_lisp_process_module(const std::string& name, Value fn);
  // Runs `action` on the named module, one action per module at a time (later callers wait
  // their turn, first come first served).
  Value execute(Ctx& cx, const std::string& module, Value action);
  bool has_process_module(const std::string& name) const { return modules_.count(name) > 0; }

  void trace(Marker& m) const;

 private:
  struct Module {
    ProcessModuleFn fn;
    Task* busy_with = nullptr;
    std::deque<Task*> queue;
  };

  Runtime& rt_;
  Trace live_;
  std::optional<Trace> loaded_;
  TraceRecorder recorder_{live_};
  CodeTree code_tree_;
  Scheduler scheduler_{rt_, recorder_, code_tree_};
  std::map<std::string, TraceValue> run_header_;
  std::map<std::string, Module> modules_;
  std::map<std::string, Value> lisp_modules_;  // their functions, kept alive for the collector
};

// For process modules and other hosts' natives: the simulated clock, and waiting on it.
double plan_time(Ctx& cx);
void advance_time(Ctx& cx, double seconds);

}  // namespace arplan::plans
