// The C++ half of behaviour flaws: where a definition was written (so its errors name the
// user's file:line), and running a flaw search over a saved trace file or the live trace,
// with the trace the predicates answered over put back afterwards.
#include <chrono>
#include <optional>

#include "plans/plan_runtime.hpp"
#include "plans/trace_io.hpp"
#include "reasoning/planner/planner.hpp"
#include "runtime/eval.hpp"

namespace arplan::planner {

extern const char* const k_behavior_flaws_lisp_source;  // behavior_flaws.lisp, embedded by CMake
extern const char* const k_flaw_classes_lisp_source;    // flaw_classes.lisp
extern const char* const k_transformation_rules_lisp_source;
extern const char* const k_planning_loop_lisp_source;
extern const char* const k_planning_report_lisp_source;
extern const char* const k_shipped_rules_lisp_source;
extern const char* const k_recovery_rules_lisp_source;

namespace {

Value form_source(Ctx& cx, const Value* a, int) {
  const SourcePos* p = a[0].is_cons() ? cx.rt.position_of(a[0]) : nullptr;
  return p && p->known() ? cx.rt.make_string(to_string(*p)) : Value::nil();
}

// Puts back the trace the predicates answered over before, however the search ends.
class TraceSwitch {
 public:
  explicit TraceSwitch(plans::PlanRuntime& plans) : plans_(plans) {
    if (plans.current_trace() != &plans.live_trace()) saved_ = *plans.current_trace();
  }
  ~TraceSwitch() {
    if (saved_)
      plans_.use_loaded_trace(std::move(*saved_));
    else
      plans_.use_live_trace();
  }
  TraceSwitch(const TraceSwitch&) = delete;
  TraceSwitch& operator=(const TraceSwitch&) = delete;

 private:
  plans::PlanRuntime& plans_;
  std::optional<plans::Trace> saved_;
};

// (call-with-trace SOURCE THUNK): SOURCE is a trace file's name or :live.
Value call_with_trace(Ctx& cx, const Value* a, int) {
  plans::PlanRuntime& plans = plans::PlanRuntime::of(cx.rt);
  std::optional<plans::Trace> loaded;
  if (a[0].is(Type::String)) {
    std::string message;
    try {
      loaded = plans::load_trace_file(a[0].as<String>()->data);
    } catch (const std::exception& e) {
      message = e.what();
    }
    if (!loaded) simple_error(cx, "call-with-trace: " + message);
  } else if (a[0].bits() != cx.rt.keyword("live").bits()) {
    type_error(cx, a[0], "a trace file name (a string) or :live");
  }
  TraceSwitch back(plans);
  if (loaded)
    plans.use_loaded_trace(std::move(*loaded));
  else
    plans.use_live_trace();
  return cx.call(a[1], {});
}

// Real time for the planning loop's timeout, in seconds from an arbitrary start.
Value planner_seconds(Ctx& cx, const Value*, int) {
  const auto since = std::chrono::steady_clock::now().time_since_epoch();
  return cx.rt.make_float(std::chrono::duration<double>(since).count());
}

}  // namespace

void install_planner(Runtime& rt) {
  rt.define_native("%form-source", form_source, 1,
                   "(%form-source FORM): where FORM was read, \"file:line:col\", or nil.");
  rt.define_native("call-with-trace", call_with_trace, 2,
                   "(call-with-trace SOURCE THUNK): calls THUNK with the trace predicates "
                   "answering over SOURCE, a trace file's name or :live, then puts back the "
                   "trace they answered over before.",
                   NativeAccess::FileSystem);
  rt.define_native("%planner-seconds", planner_seconds, 0,
                   "Real time in seconds from an arbitrary start, for the planner's timeout.");
  rt.defer_library("the planner", [](Ctx& cx) {
    eval_library_source(cx, k_behavior_flaws_lisp_source, "reasoning/planner/behavior_flaws.lisp");
    eval_library_source(cx, k_flaw_classes_lisp_source, "reasoning/planner/flaw_classes.lisp");
    eval_library_source(cx, k_transformation_rules_lisp_source,
                        "reasoning/planner/transformation_rules.lisp");
    eval_library_source(cx, k_planning_loop_lisp_source, "reasoning/planner/planning_loop.lisp");
    eval_library_source(cx, k_planning_report_lisp_source,
                        "reasoning/planner/planning_report.lisp");
    eval_library_source(cx, k_shipped_rules_lisp_source, "reasoning/planner/shipped_rules.lisp");
    eval_library_source(cx, k_recovery_rules_lisp_source, "reasoning/planner/recovery_rules.lisp");
  });
}

}  // namespace arplan::planner
