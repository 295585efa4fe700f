// rpl trace: answer a Prolog query over a saved trace, with the same trace predicates a live
// run has.
#include <iostream>

#include "cli/plan_commands.hpp"
#include "embedding/interpreter.hpp"
#include "learning/arplace_lisp.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "plans/trace_io.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace arplan::cli {

namespace {

constexpr const char* kTraceUsage =
    "usage: rpl trace TRACE.jsonl 'QUERY'\n"
    "  e.g. rpl trace run.jsonl '(and (task-goal ?t ?g) (task-outcome ?t :failed))'\n";

}  // namespace

int trace_command(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
    std::cout << kTraceUsage;
    return 0;
  }
  if (args.size() != 2) {
    std::cerr << "rpl trace: give a trace file and one query\n" << kTraceUsage;
    return 2;
  }
  plans::Trace trace;
  try {
    trace = plans::load_trace_file(args[0]);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  Interpreter lisp;
  install_prolog(lisp.runtime());
  install_plans(lisp.runtime());
  learning::install_arplace_lisp(lisp.runtime());
  plans::PlanRuntime::of(lisp.runtime()).use_loaded_trace(std::move(trace));
  try {
    Handle query = lisp.call("read-from-string", {lisp.string(args[1])});
    Handle answers = lisp.call("force-ll", {lisp.call("prolog", {query})});
    Handle count = lisp.call("length", {answers});
    if (lisp.to_integer(count) == 0) {
      std::cout << "false\n";
      return 1;
    }
    // One line per answer: ?x = value, ?y = value (true when the query binds nothing).
    Handle lines = lisp.eval(
        "(lambda (answers)"
        "  (dolist (a answers)"
        "    (format t \"~:[true~;~:*~{~a~^, ~}~]~%\""
        "            (mapcar (lambda (b) (format nil \"~a = ~s\" (car b) (cdr b))) a))))");
    lisp.call(lines, {answers});
    std::cout.flush();
    return 0;
  } catch (const Error& e) {
    std::cerr << "rpl trace: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace arplan::cli
