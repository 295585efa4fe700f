// The rpl program: run a plan file, evaluate an expression, or start the REPL.
#include <signal.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/plan_commands.hpp"
#include "cli/projection.hpp"
#include "cli/repl.hpp"
#include "cli/rpl_lisp.hpp"
#include "cli/sim_loader.hpp"
#include "cli/two_cups_experiment.hpp"
#include "embedding/interpreter.hpp"

namespace {

constexpr const char* kUsage = R"(usage: rpl [options] [FILE.rpl]
       rpl [options] -e EXPR
       rpl run PLAN.rpl --world WORLD.rpl [--seed N] [--trace FILE] [--dot FILE]
                [--locations arplace|fixed]
       rpl trace TRACE.jsonl 'QUERY'
       rpl flaws TRACE.jsonl [--plan FILE] [--class CLASS]
       rpl plan PLAN.rpl --world WORLD.rpl [--seeds N] [--timeout S] [--out NEW.rpl]
                [--report FILE.json]
       rpl test DIR [--update]
       rpl arplace --cup X,Y[,SXX,SXY,SYY] [--cup ...] [options]
       rpl sim scenario|sweep|render ...
       rpl learn --world W --arm left|right --out FILE ...
       rpl experiment joint-distance|pla4man-vs-fixed|two-cups ...

  FILE.rpl            load and run a file of Lisp forms
  -e EXPR             evaluate EXPR and print its value
  (no file, no -e)    start the interactive REPL
  run ...             project a plan in a simulated world and summarise the run
  trace ...           answer a Prolog query over a saved execution trace
  flaws ...           the behaviour flaws in a saved execution trace
  plan ...            improve a plan by transformational planning (rpl plan --help)
  test ...            golden-trace regression tests over a directory of plans
  arplace ...         where to stand to grasp cups: an ARPLACE map (rpl arplace --help)
  sim ...             the simulator on its own (rpl sim --help)
  learn ...           learn a GSM from simulated experience (rpl learn --help)
  experiment ...      the paper's Section VII experiments (rpl experiment --help)

options:
  --max-steps N       stop with an error after N function calls and loop iterations
  --heap-cap MB       stop with an error when more than MB MiB of heap is live
  --max-depth N       Lisp call depth limit (default 250000)
  --sandbox           no file system access from Lisp code
  -h, --help          this text

exit status: 0 success, 1 Lisp error, 2 usage error
)";

int usage_error(const std::string& message) {
  std::cerr << "rpl: " << message << "\n" << kUsage;
  return 2;
}

bool parse_count(const char* text, uint64_t* out) {
  char* end = nullptr;
  errno = 0;
  unsigned long long v = std::strtoull(text, &end, 10);
  if (errno || end == text || *end || text[0] == '-') return false;
  *out = v;
  return true;
}

// Exits without tearing down the heap object by object: the process is ending anyway.
[[noreturn]] void finish(int status) {
  std::cout.flush();
  std::cerr.flush();
  std::_Exit(status);
}

int run_sim(int argc, char** argv) {
  std::string error;
  const arplan::sim::SimModule* sim = arplan::cli::load_sim_module(error);
  if (!sim) {
    std::cerr << "rpl: " << error << "\n";
    return 1;
  }
  return sim->run_command(std::vector<std::string>(argv + 2, argv + argc), std::cout, std::cerr);
}

// `rpl learn` and `rpl experiment`, both in the learning module but for the two-cup
// experiment, which needs the planner (cli/two_cups_experiment.hpp).
int run_learning(int argc, char** argv, bool experiment) {
#ifdef ARPLAN_HAVE_WORLD_FILES
  if (experiment && argc > 2 && std::strcmp(argv[2], "two-cups") == 0) {
    return arplan::cli::two_cups_command(std::vector<std::string>(argv + 2, argv + argc), std::cout,
                                         std::cerr);
  }
#endif
  std::string error;
  const arplan::learning::LearnModule* learn = arplan::cli::load_learn_module(error);
  if (!learn) {
    std::cerr << "rpl: " << error << "\n";
    return 1;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  return experiment ? learn->run_experiment(args, std::cout, std::cerr)
                    : learn->run_command(args, std::cout, std::cerr);
}

int run(int argc, char** argv) {
  if (argc > 1) {
    const std::string command = argv[1];
    const std::vector<std::string> rest(argv + 2, argv + argc);
    if (command == "sim") return run_sim(argc, argv);
    if (command == "learn") return run_learning(argc, argv, false);
    if (command == "experiment") return run_learning(argc, argv, true);
    if (command == "run") return arplan::cli::run_command(rest);
    if (command == "trace") return arplan::cli::trace_command(rest);
    if (command == "flaws") return arplan::cli::flaws_command(rest);
    if (command == "plan") return arplan::cli::plan_command(rest);
    if (command == "test") return arplan::cli::golden_test_command(rest);
    if (command == "arplace") return arplan::cli::arplace_command(rest);
  }
  arplan::Interpreter::Options options;
  std::vector<std::string> expressions;
  std::string file;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&](const char* what) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)what;
      return argv[++i];
    };
    uint64_t n = 0;
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "-e") {
      const char* e = value("-e");
      if (!e) return usage_error("-e needs an expression");
      expressions.emplace_back(e);
    } else if (arg == "--max-steps" || arg == "--heap-cap" || arg == "--max-depth") {
      const char* v = value(arg.c_str());
      if (!v || !parse_count(v, &n) || n == 0)
        return usage_error(arg + " needs a positive whole number");
      if (arg == "--max-steps") options.limits.step_budget = n;
      if (arg == "--heap-cap") options.limits.heap_cap = static_cast<size_t>(n) << 20;
      if (arg == "--max-depth") options.limits.max_depth = static_cast<size_t>(n);
    } else if (arg == "--sandbox") {
      options.sandboxed = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage_error("unknown option " + arg);
    } else if (file.empty()) {
      file = arg;
    } else {
      return usage_error("more than one file given: " + file + " and " + arg);
    }
  }
  if (!file.empty() && !expressions.empty()) return usage_error("give a file or -e, not both");

  try {
    arplan::Interpreter lisp(options);
    arplan::cli::install_rpl_lisp(lisp);
    if (!file.empty()) {
      if (options.sandboxed) {
        // The sandbox keeps Lisp code away from files; the file named on the command line is
        // read here, by the host.
        std::ifstream in(file, std::ios::binary);
        if (!in) {
          std::cerr << "rpl: cannot open " << file << "\n";
          return 1;
        }
        std::stringstream text;
        text << in.rdbuf();
        lisp.eval(text.str(), file);
      } else {
        lisp.load_file(file);
      }
      std::cout.flush();
      return 0;
    }
    if (!expressions.empty()) {
      for (const std::string& e : expressions) std::cout << lisp.print(lisp.eval(e, "-e")) << "\n";
      return 0;
    }
    return arplan::cli::run_repl(lisp);
  } catch (const arplan::Error& e) {
    std::cout.flush();
    std::cerr << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit a write then fails with EFBIG, which the writers report (the file
  // named, the old one kept), instead of the signal killing rpl part-way through.
  ::signal(SIGXFSZ, SIG_IGN);
  finish(run(argc, argv));
}
