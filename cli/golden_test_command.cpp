// rpl test: golden-trace regression testing. Each plan file in a directory is projected with
// the world and seed its header names, and its trace is compared, byte for byte, with the
// golden NAME.trace.jsonl beside it. A plan file's header:
//   ;; world: ../../examples/worlds/kitchen.rpl     (relative to the plan file)
//   ;; seed: 3
//   ;; plan: NAME                                    (optional: the file's last top-level plan)
//   ;; locations: fixed                              (optional: rpl run's --locations; arplace)
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/plan_commands.hpp"
#include "cli/projection.hpp"
#include "plans/trace_io.hpp"

namespace arplan::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTestUsage = "usage: rpl test DIR [--update]\n";

std::string read_file(const fs::path& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The ";; key: value" lines at the top of a plan file.
bool read_header(const fs::path& plan, ProjectionRequest& request, std::string& error) {
  std::ifstream in(plan);
  std::string line;
  bool seeded = false;
  while (std::getline(in, line) && line.rfind(";;", 0) == 0) {
    const size_t start = line.find_first_not_of("; ");
    if (start == std::string::npos) continue;
    const std::string body = line.substr(start);
    const size_t colon = body.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = body.substr(0, colon);
    std::string value = body.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    if (key == "world") request.world_file = (plan.parent_path() / value).string();
    if (key == "plan") request.plan = value;
    if (key == "locations") request.locations = value;
    if (key == "seed") {
      char* end = nullptr;
      request.seed = std::strtoull(value.c_str(), &end, 10);
      seeded = end != value.c_str() && !*end;
    }
  }
  if (request.world_file.empty())
    error = "its header has no ';; world: FILE' line";
  else if (!valid_location_strategy(request.locations))
    error = "its ';; locations:' line names " + request.locations + ", not arplace or fixed";
  else if (!seeded)
    error = "its header has no ';; seed: N' line";
  return error.empty();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The first line where the traces differ, with the two lines before it for context.
void report_difference(const std::string& expected, const std::string& actual) {
  const std::vector<std::string> want = lines_of(expected), got = lines_of(actual);
  size_t i = 0;
  while (i < want.size() && i < got.size() && want[i] == got[i]) ++i;
  std::cout << "  first difference at line " << i + 1 << " (event " << i << "):\n";
  for (size_t k = i >= 2 ? i - 2 : 0; k < i; ++k) std::cout << "    " << want[k] << "\n";
  std::cout << "  - " << (i < want.size() ? want[i] : "(golden trace ends)") << "\n";
  std::cout << "  + " << (i < got.size() ? got[i] : "(projected trace ends)") << "\n";
}

}  // namespace

int golden_test_command(const std::vector<std::string>& args) {
  std::string dir;
  bool update = false;
  for (const std::string& a : args) {
    if (a == "--update") {
      update = true;
    } else if (a == "-h" || a == "--help") {
      std::cout << kTestUsage;
      return 0;
    } else if (dir.empty() && (a.empty() || a[0] != '-')) {
      dir = a;
    } else {
      std::cerr << "rpl test: unexpected argument " << a << "\n" << kTestUsage;
      return 2;
    }
  }
  if (dir.empty()) {
    std::cerr << "rpl test: no directory given\n" << kTestUsage;
    return 2;
  }
  if (update && std::getenv("CI") && *std::getenv("CI")) {
    std::cerr << "rpl test: --update refuses to run under CI (CI is set): golden files are "
                 "updated by people, on purpose\n";
    return 2;
  }
  std::error_code ec;
  std::vector<fs::path> plans;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".rpl") plans.push_back(entry.path());
  if (ec) {
    std::cerr << "rpl test: cannot read " << dir << ": " << ec.message() << "\n";
    return 1;
  }
  std::sort(plans.begin(), plans.end());
  if (plans.empty()) {
    std::cerr << "rpl test: no .rpl plans in " << dir << "\n";
    return 1;
  }
  int failures = 0;
  for (const fs::path& plan : plans) {
    const std::string name = plan.stem().string();
    const fs::path golden = plan.parent_path() / (name + ".trace.jsonl");
    ProjectionRequest request;
    request.plan_file = plan.string();
    std::string error;
    Projection run;
    std::ostringstream setup_errors;
    if (!read_header(plan, request, error) || !project(request, run, setup_errors)) {
      std::cout << "FAIL " << name << ": " << (error.empty() ? setup_errors.str() : error + "\n");
      ++failures;
      continue;
    }
    const std::string actual = plans::trace_to_jsonl(*run.trace);
    const std::string outcome = run.succeeded ? "succeeded" : "failed";
    if (update) {
      plans::save_trace_file(*run.trace, golden.string());
      std::cout << "updated " << name << " (" << outcome << ", " << run.trace->events.size()
                << " events)\n";
      continue;
    }
    bool found = false;
    const std::string expected = read_file(golden, found);
    if (!found) {
      std::cout << "FAIL " << name << ": no golden trace " << golden.string()
                << "; make it with rpl test " << dir << " --update\n";
      ++failures;
    } else if (expected != actual) {
      std::cout << "FAIL " << name << ": the trace differs from " << golden.string() << "\n";
      report_difference(expected, actual);
      ++failures;
    } else {
      std::cout << "ok   " << name << " (" << outcome << ", " << run.trace->events.size()
                << " events)\n";
    }
  }
  if (update) return 0;
  if (failures)
    std::cout << failures << " of " << plans.size() << " golden tests failed\n";
  else
    std::cout << "all " << plans.size() << " golden traces match\n";
  return failures ? 1 : 0;
}

}  // namespace arplan::cli
