// The REPL. Ctrl-C while evaluating asks the interpreter to stop at its next safe point (the
// evaluation ends with an "interrupted" error and the prompt comes back); at the prompt it
// discards the current input.
#include "cli/repl.hpp"

#include <editline/readline.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "plans/plan_runtime.hpp"
#include "plans/task_report.hpp"

namespace arplan::cli {

namespace {

Interpreter* g_lisp = nullptr;  // for the signal handler and the completer
volatile sig_atomic_t g_evaluating = 0;
volatile sig_atomic_t g_prompt_interrupted = 0;

void on_sigint(int) {
  if (g_evaluating) {
    g_lisp->interrupt();
  } else {
    g_prompt_interrupted = 1;
  }
}

char* complete_symbol(const char* text, int state) {
  static std::vector<std::string> matches;
  static size_t next = 0;
  if (state == 0) {
    matches = g_lisp->complete(text);
    next = 0;
  }
  if (next >= matches.size()) return nullptr;
  return strdup(matches[next++].c_str());
}

char** attempt_completion(const char* text, int, int) {
  rl_attempted_completion_over = 1;
  return rl_completion_matches(text, complete_symbol);
}

std::string history_path() {
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.rpl_history";
}

constexpr const char* kHelp = R"(Type Lisp forms; input continues until the parentheses balance.
  :help         this text
  :load FILE    load a file of Lisp forms
  :time EXPR    evaluate EXPR and print how long it took
  :tasks        the task tree of the last top-level plan run
  :flaws [CLASS] the behaviour flaws of the last top-level plan run
  :quit         leave (Ctrl-D too)
Tab completes symbol names; Ctrl-C interrupts a running evaluation.
To project plans: (use-world "examples/worlds/kitchen.rpl"), then call a top-level plan.
)";

void evaluate(Interpreter& lisp, const std::string& code, bool timed) {
  auto start = std::chrono::steady_clock::now();
  g_evaluating = 1;
  try {
    Handle result = lisp.eval(code, "<repl>");
    g_evaluating = 0;
    std::cout.flush();
    std::cout << lisp.print(result) << "\n";
  } catch (const Error& e) {
    g_evaluating = 0;
    std::cout.flush();
    std::cerr << e.what() << "\n";
  }
  if (timed) {
    double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "; " << ms << " ms\n";
  }
}

// The flaws find-flaws finds in the last run's trace, of CLASS and below when one is named.
void list_flaws(Interpreter& lisp, const std::string& flaw_class) {
  if (plans::PlanRuntime::of(lisp.runtime()).live_trace().events.empty()) {
    std::cout << "no top-level plan has run yet\n";
    return;
  }
  g_evaluating = 1;
  try {
    lisp.runtime().load_deferred(lisp.runtime().main());  // find-flaws is the planner's Lisp
    Handle which = flaw_class.empty() ? lisp.nil() : lisp.symbol(flaw_class);
    lisp.call("print-flaws", {lisp.call("find-flaws", {lisp.eval(":live"), which})});
    std::cout.flush();
  } catch (const Error& e) {
    std::cout.flush();
    std::cerr << e.what() << "\n";
  }
  g_evaluating = 0;
}

bool run_command(Interpreter& lisp, const std::string& line) {
  std::string command = line.substr(0, line.find(' '));
  std::string arg = line.size() > command.size() ? line.substr(command.size() + 1) : "";
  if (command == ":quit" || command == ":q") return false;
  if (command == ":help") {
    std::cout << kHelp;
  } else if (command == ":load") {
    if (arg.empty()) {
      std::cerr << ":load needs a file name\n";
    } else {
      g_evaluating = 1;
      try {
        lisp.load_file(arg);
        std::cout << "; loaded " << arg << "\n";
      } catch (const Error& e) {
        std::cerr << e.what() << "\n";
      }
      g_evaluating = 0;
    }
  } else if (command == ":time") {
    evaluate(lisp, arg, true);
  } else if (command == ":tasks") {
    const plans::Trace& trace = plans::PlanRuntime::of(lisp.runtime()).live_trace();
    if (trace.events.empty())
      std::cout << "no top-level plan has run yet\n";
    else
      std::cout << plans::format_task_table(trace);
  } else if (command == ":flaws") {
    list_flaws(lisp, arg.substr(0, arg.find_last_not_of(" \t") + 1));
  } else {
    std::cerr << "unknown command " << command << " (try :help)\n";
  }
  return true;
}

}  // namespace

int run_repl(Interpreter& lisp) {
  g_lisp = &lisp;
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a Ctrl-C at the prompt ends the pending read
  sigaction(SIGINT, &sa, nullptr);
  rl_catch_signals = 0;
  rl_attempted_completion_function = attempt_completion;
  rl_completer_word_break_characters = const_cast<char*>(" \t\n()'`,\"");
  std::string history = history_path();
  using_history();
  read_history(history.c_str());
  bool interactive = isatty(STDIN_FILENO);
  if (interactive) std::cout << "ARPlan rpl. :help for help, :quit to leave.\n";

  std::string buffer;
  for (;;) {
    g_prompt_interrupted = 0;
    char* raw = readline(buffer.empty() ? "rpl> " : "...> ");
    if (!raw) {
      if (g_prompt_interrupted) {
        buffer.clear();
        std::cout << "\n";
        continue;
      }
      break;
    }
    std::string line(raw);
    std::free(raw);
    if (buffer.empty() && line.find_first_not_of(" \t") == std::string::npos) continue;
    if (buffer.empty() && line[0] == ':') {
      add_history(line.c_str());
      if (!run_command(lisp, line)) break;
      continue;
    }
    buffer += line;
    buffer += '\n';
    if (lisp.incomplete(buffer)) continue;
    std::string entry = buffer.substr(0, buffer.size() - 1);
    add_history(entry.c_str());
    evaluate(lisp, buffer, false);
    buffer.clear();
  }
  write_history(history.c_str());
  if (interactive) std::cout << "\n";
  return 0;
}

}  // namespace arplan::cli
