// libFuzzer harness for trace files, which `rpl trace` and `rpl test` load: the input is parsed
// as JSON Lines, and a trace that loads is queried through every trace predicate, as
// `rpl trace` does, forcing the first answers of each query and printing them. A
// TraceFileError, or a Lisp error from a query (a sexp field that does not read), is an
// expected outcome; only a crash, a leak, undefined behaviour or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/sandboxed_interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "plans/trace_io.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace {

// One query per trace predicate, with arguments left open (which enumerates) and bound
// (which takes the indexed paths), and every form of holds and occurs. Each query's errors
// are caught, so one unreadable field does not hide the rest.
constexpr const char* kQueries = R"lisp(
(lambda ()
  (dolist (q '((and (task ?t) (task-path ?t ?p) (task-name ?t ?n))
               (and (task 1) (task-path 1 ?p) (subtask 1 ?c) (subtask ?p2 1))
               (subtask+ ?a ?d)
               (task-sibling ?t ?s)
               (and (task-goal ?t ?g) (goal-object ?t ?o))
               (and (task-status ?t ?s) (task-outcome ?t ?o))
               (task-outcome ?t :failed)
               (task-result ?t ?r)
               (task-error ?t (?type ?message))
               (and (task-created-at ?t ?a) (task-started-at ?t ?b) (task-ended-at ?t ?c))
               (holds (fluent-value ?f ?v) (at ?t))
               (holds (fluent-value ?f ?v) (at 1.5))
               (holds (task-status ?t ?s) (during ?a ?b))
               (holds (task-status ?t :running) (during 0 2.5))
               (holds (task-status ?t ?s) (throughout ?a ?b))
               (holds (fluent-value ?f ?v) (throughout 0.5 1))
               (occurs ?e ?t)
               (occurs (location-changed ?s ?p) ?t)
               (occurs (navigation-failed ?r) ?t)
               (occurs (collision ?s ?o) ?t)
               (occurs (object-perceived ?o ?p) ?t)
               (occurs (grasp-succeeded ?o ?a) ?t)
               (occurs (grasp-failed ?o ?a ?r) ?t)
               (occurs (object-lifted ?o) ?t)
               (occurs (object-put-down ?o ?p) ?t)
               (object-truth ?o ?p ?t)
               (object-truth cup-1 ?p 2.0)
               (and (task-location ?t ?p) (task-location-designator ?t ?d))
               (belief ?o ?p ?c)
               (belief-at ?o ?p ?c ?t)
               (belief-at ?o ?p ?c 3.0)
               (designator-solution ?d ?c ?desc ?s)))
    (handler-case
        (do ((answers (prolog q) (lazy-cdr answers))
             (n 0 (+ n 1)))
            ((or (null answers) (>= n 16)))
          (prin1-to-string (car answers)))
      (error (e) (princ-to-string e)))))
)lisp";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  arplan::plans::Trace trace;
  try {
    trace = arplan::plans::trace_from_jsonl(text, "<fuzz>");
  } catch (const arplan::plans::TraceFileError&) {
    return 0;
  }
  // Saving what loaded must work too, unless the trace holds what the format cannot (a
  // non-finite float, which JSON text cannot spell, so loading never makes one).
  (void)arplan::plans::trace_to_jsonl(trace);
  // A fresh interpreter per input, as `rpl trace` makes one per run.
  arplan::Interpreter lisp(arplan::fuzz::sandboxed_options());
  arplan::install_prolog(lisp.runtime());
  arplan::install_plans(lisp.runtime());
  arplan::plans::PlanRuntime::of(lisp.runtime()).use_loaded_trace(std::move(trace));
  try {
    lisp.call(lisp.eval(kQueries, "<trace-fuzzer>"), {});
  } catch (const arplan::Error&) {
  }
  return 0;
}
