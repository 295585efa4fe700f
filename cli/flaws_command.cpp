// rpl flaws: the behaviour flaws of a saved trace, with the shipped flaw classes and those of
// the user's own file.
#include <iostream>

#include "cli/plan_commands.hpp"
#include "cli/rpl_lisp.hpp"
#include "embedding/interpreter.hpp"

namespace arplan::cli {

namespace {

constexpr const char* kFlawsUsage =
    "usage: rpl flaws TRACE.jsonl [--plan FILE] [--class CLASS]\n"
    "  the behaviour flaws find-flaws finds in a saved trace (rpl run --trace writes one)\n"
    "  --plan   a file of Lisp forms to load first: the user's def-behavior-flaw definitions\n"
    "  --class  only flaws of CLASS and the classes below it (default behavior-flaw)\n";

int usage(const std::string& message) {
  std::cerr << "rpl flaws: " << message << "\n" << kFlawsUsage;
  return 2;
}

}  // namespace

int flaws_command(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
    std::cout << kFlawsUsage;
    return 0;
  }
  std::string trace, plan, flaw_class;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--plan" || a == "--class") {
      if (i + 1 >= args.size()) return usage(a + " needs a value");
      std::string& into = a == "--plan" ? plan : flaw_class;
      if (!into.empty()) return usage(a + " is given twice");
      into = args[++i];
    } else if (a.rfind("--", 0) == 0) {
      return usage("unknown option " + a);
    } else if (trace.empty()) {
      trace = a;
    } else {
      return usage("give one trace file");
    }
  }
  if (trace.empty()) return usage("give a trace file");
  Interpreter lisp;
  install_rpl_lisp(lisp);
  try {
    lisp.runtime().load_deferred(lisp.runtime().main());  // find-flaws is the planner's Lisp
    if (!plan.empty()) lisp.load_file(plan);
    Handle which = flaw_class.empty() ? lisp.nil() : lisp.symbol(flaw_class);
    Handle flaws = lisp.call("find-flaws", {lisp.string(trace), which});
    lisp.call("print-flaws", {flaws});
    std::cout.flush();
    return 0;
  } catch (const Error& e) {
    std::cout.flush();
    std::cerr << "rpl flaws: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace arplan::cli
