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
    "usage: rpl trace TRACE.jsonl 'QUERY' [--gsm FILE ...]\n"
    "  e.g. rpl trace run.jsonl '(and (task-goal ?t ?g) (task-outcome ?t :failed))'\n"
    "  --gsm  a GSM file for optimized-action-location, for the arm it was learned for\n"
    "         (default: the shipped models)\n";

}  // namespace

int trace_command(const std::vector<std::string>& all_args) {
  if (all_args.size() == 1 && (all_args[0] == "-h" || all_args[0] == "--help")) {
    std::cout << kTraceUsage;
    return 0;
  }
  std::vector<std::string> args, gsm_files;
  for (size_t i = 0; i < all_args.size(); ++i) {
    if (all_args[i] != "--gsm") {
      args.push_back(all_args[i]);
    } else if (i + 1 < all_args.size()) {
      gsm_files.push_back(all_args[++i]);
    } else {
      std::cerr << "rpl trace: --gsm needs a file name\n" << kTraceUsage;
      return 2;
    }
  }
  if (args.size() != 2) {
    std::cerr << "rpl trace: give a trace file and one query\n" << kTraceUsage;
    return 2;
  }
  plans::Trace trace;
  std::vector<learning::Arm> arms;  // of each GSM file
  try {
    trace = plans::load_trace_file(args[0]);
    for (const std::string& file : gsm_files) arms.push_back(learning::read_gsm(file).arm);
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
    if (!gsm_files.empty()) {
      Handle models = lisp.nil();  // *arplace-models*: (:left FILE :right FILE)
      for (size_t i = gsm_files.size(); i-- > 0;)
        models = lisp.call("list*", {lisp.eval(std::string(":") + learning::arm_name(arms[i])),
                                     lisp.string(gsm_files[i]), models});
      lisp.call("set", {lisp.symbol("*arplace-models*"), models});
    }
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
