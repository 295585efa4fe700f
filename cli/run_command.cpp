// rpl run: project a plan and summarise the run.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli/plan_commands.hpp"
#include "cli/projection.hpp"
#include "plans/task_report.hpp"
#include "plans/trace_io.hpp"

namespace arplan::cli {

namespace {

constexpr const char* kRunUsage =
    "usage: rpl run PLAN.rpl --world WORLD.rpl [--seed N] [--plan NAME] [--trace FILE] "
    "[--dot FILE] [--locations arplace|fixed]\n"
    "  --locations   how places to reach objects are chosen: the learned ARPLACE maps (the\n"
    "                default) or FIXED, one offset per arm from the object (well-in-reach)\n";

int run_usage(const std::string& message) {
  std::cerr << "rpl run: " << message << "\n" << kRunUsage;
  return 2;
}

bool parse_seed(const std::string& text, uint64_t& seed) {
  char* end = nullptr;
  errno = 0;
  seed = std::strtoull(text.c_str(), &end, 10);
  return !errno && end != text.c_str() && !*end && text[0] != '-';
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  ProjectionRequest request;
  std::string trace_file, dot_file;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= args.size()) return false;
      into = args[++i];
      return true;
    };
    std::string seed;
    if (a == "-h" || a == "--help") {
      std::cout << kRunUsage;
      return 0;
    } else if (a == "--world") {
      if (!value(request.world_file)) return run_usage("--world needs a world file");
    } else if (a == "--seed") {
      if (!value(seed) || !parse_seed(seed, request.seed))
        return run_usage("--seed needs a whole number");
    } else if (a == "--plan") {
      if (!value(request.plan)) return run_usage("--plan needs a plan name");
    } else if (a == "--trace") {
      if (!value(trace_file)) return run_usage("--trace needs a file name");
    } else if (a == "--locations") {
      if (!value(request.locations) || !valid_location_strategy(request.locations))
        return run_usage("--locations needs arplace or fixed");
    } else if (a == "--dot") {
      if (!value(dot_file)) return run_usage("--dot needs a file name");
    } else if (!a.empty() && a[0] == '-') {
      return run_usage("unknown option " + a);
    } else if (request.plan_file.empty()) {
      request.plan_file = a;
    } else {
      return run_usage("more than one plan file given: " + request.plan_file + " and " + a);
    }
  }
  if (request.plan_file.empty()) return run_usage("no plan file given");
  if (request.world_file.empty()) return run_usage("no --world given");

  Projection run;
  if (!project(request, run, std::cerr)) return 1;
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.2f", run.duration);
  std::cout << run.plan << ": " << (run.succeeded ? "succeeded" : "failed") << " after " << duration
            << " s of simulated time (seed " << request.seed << ")\n";
  if (!run.succeeded) std::cout << "failure: " << run.failure << "\n";
  std::cout << "\n" << plans::format_task_table(*run.trace);
  int status = run.succeeded ? 0 : 1;
  if (!trace_file.empty()) {
    try {
      plans::save_trace_file(*run.trace, trace_file);
      std::cout << "\ntrace: " << trace_file << " (" << run.trace->events.size() << " events)\n";
    } catch (const std::exception& e) {
      std::cerr << "rpl run: " << e.what() << "\n";
      status = 1;
    }
  }
  if (!dot_file.empty()) {
    try {
      plans::write_file_atomically(dot_file, plans::task_tree_dot(*run.trace));
      std::cout << "task tree: " << dot_file << " (dot -Tpng " << dot_file << " -o tree.png)\n";
    } catch (const std::exception& e) {
      std::cerr << "rpl run: " << e.what() << "\n";
      status = 1;
    }
  }
  return status;
}

}  // namespace arplan::cli
