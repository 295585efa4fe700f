// rpl plan: transformational planning from the command line. Loads the plan file (and the
// user's flaws and rules in it), runs plan-transformationally in the world, prints each
// iteration as it goes, then writes the transformed plan as a plan file and shows its diff.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/plan_commands.hpp"
#include "cli/projection.hpp"
#include "cli/text_diff.hpp"
#include "plans/trace_io.hpp"

namespace arplan::cli {

namespace {

constexpr const char* kPlanUsage =
    "usage: rpl plan PLAN.rpl --world WORLD.rpl [--seeds N] [--timeout S] [--max-iterations K]\n"
    "                [--out NEW.rpl] [--report FILE.json] [--plan NAME] [--locations "
    "arplace|fixed]\n"
    "  improves the plan by transformational planning: projects it under seeds 1 to N, finds its\n"
    "  behaviour flaws, applies the transformation rules that fix them (the shipped ones and\n"
    "  those PLAN.rpl defines) and keeps a change only if the plan gets faster on average and\n"
    "  succeeds as often; prints each iteration and the diff of the transformed plan\n"
    "  --seeds N           projections per evaluation (default 10)\n"
    "  --timeout S         stop after S seconds of real time with the best plan so far (60)\n"
    "  --max-iterations K  at most K transformations (default 10)\n"
    "  --out NEW.rpl       write the transformed plan: PLAN.rpl and the code replacements found,\n"
    "                      which `rpl run NEW.rpl` projects exactly as the planner did\n"
    "  --report FILE.json  write the planner's report: every iteration, flaw and candidate\n"
    "  --plan NAME         the top-level plan to improve (default: the file's last)\n"
    "exit status: 0 planned (improved or not), 1 a bad file or a plan that cannot run, 2 usage\n";

int usage(const std::string& message) {
  std::cerr << "rpl plan: " << message << "\n" << kPlanUsage;
  return 2;
}

bool positive_number(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && out > 0;
}

bool whole_number(const std::string& text, int64_t& out, int64_t least) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::strtoll(text.c_str(), nullptr, 10);
  return out >= least && out < 1000000;
}

bool read_text(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

}  // namespace

int plan_command(const std::vector<std::string>& args) {
  ProjectionRequest request;
  std::string out_file, report_file;
  int64_t seeds = 10, max_iterations = 10;
  double timeout = 60;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    auto value = [&]() {
      if (i + 1 >= args.size()) return false;
      v = args[++i];
      return true;
    };
    if (a == "-h" || a == "--help") {
      std::cout << kPlanUsage;
      return 0;
    } else if (a == "--world") {
      if (!value()) return usage("--world needs a world file");
      request.world_file = v;
    } else if (a == "--seeds") {
      if (!value() || !whole_number(v, seeds, 1)) return usage("--seeds needs a whole number > 0");
    } else if (a == "--timeout") {
      if (!value() || !positive_number(v, timeout))
        return usage("--timeout needs a number of seconds > 0");
    } else if (a == "--max-iterations") {
      if (!value() || !whole_number(v, max_iterations, 0))
        return usage("--max-iterations needs a whole number");
    } else if (a == "--out") {
      if (!value()) return usage("--out needs a file name");
      out_file = v;
    } else if (a == "--report") {
      if (!value()) return usage("--report needs a file name");
      report_file = v;
    } else if (a == "--plan") {
      if (!value()) return usage("--plan needs a plan name");
      request.plan = v;
    } else if (a == "--locations") {
      if (!value() || !valid_location_strategy(v))
        return usage("--locations needs arplace or fixed");
      request.locations = v;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (request.plan_file.empty()) {
      request.plan_file = a;
    } else {
      return usage("more than one plan file given: " + request.plan_file + " and " + a);
    }
  }
  if (request.plan_file.empty()) return usage("no plan file given");
  if (request.world_file.empty()) return usage("no --world given");
  std::string original;
  if (!read_text(request.plan_file, original)) {
    std::cerr << "rpl plan: cannot read " << request.plan_file << "\n";
    return 1;
  }

  Projection loaded;
  if (!load_plan(request, loaded, std::cerr)) return 1;
  Interpreter& lisp = *loaded.lisp;
  std::string transformed, report_json;
  try {
    Handle report = lisp.call(
        "plan-transformationally",
        {lisp.symbol(loaded.plan), lisp.eval(":seeds"), lisp.integer(seeds), lisp.eval(":timeout"),
         lisp.real(timeout), lisp.eval(":max-iterations"), lisp.integer(max_iterations),
         lisp.eval(":stream"), lisp.eval("*standard-output*")});
    transformed = lisp.to_string(lisp.call("transformed-plan-text", {report}));
    if (!report_file.empty())
      report_json = lisp.to_string(lisp.call("planning-report-json", {report}));
  } catch (const Error& e) {
    std::cout.flush();
    std::cerr << "rpl plan: " << e.what() << "\n";
    return 1;
  }
  std::cout.flush();

  int status = 0;
  const std::string new_text =
      transformed.empty()
          ? original
          : original + (original.empty() || original.back() == '\n' ? "" : "\n") + transformed;
  if (transformed.empty()) {
    std::cout << "\nthe plan is unchanged\n";
  } else {
    std::cout << "\n"
              << unified_diff(original, new_text, request.plan_file,
                              out_file.empty() ? "(transformed)" : out_file);
  }
  try {
    if (!out_file.empty()) {
      plans::write_file_atomically(out_file, new_text);
      std::cout << "transformed plan: " << out_file << " (rpl run " << out_file << " --world "
                << request.world_file << ")\n";
    }
    if (!report_file.empty()) {
      plans::write_file_atomically(report_file, report_json + "\n");
      std::cout << "report: " << report_file << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "rpl plan: " << e.what() << "\n";
    status = 1;
  }
  return status;
}

}  // namespace arplan::cli
