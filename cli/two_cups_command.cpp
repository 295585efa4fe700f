// `rpl experiment two-cups`: its arguments, the table beside the paper's figures, the CSV, and
// the plot, which the pictures module draws so that rpl links no Cairo.
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/sim_loader.hpp"
#include "cli/two_cups_experiment.hpp"
#include "learning/atomic_file.hpp"
#include "learning/two_cups_plot.hpp"
#include "sim/command_flags.hpp"
#include "sim/progress_bar.hpp"
#include "sim/world_file.hpp"
#include "sim/world_reader.hpp"

namespace arplan::learning {
// examples/worlds/kitchen.rpl and examples/pick-two-cups.rpl, compiled in (cli/CMakeLists.txt),
// so the experiment runs from any directory.
extern const char* const kTwoCupsWorld;
extern const char* const kTwoCupsPlan;
}  // namespace arplan::learning

namespace arplan::cli {

namespace {

using sim::count;
using sim::flag;
using sim::Flags;
using sim::number;
using sim::parse_flags;
using sim::UsageError;

constexpr const char* kUsage =
    "usage: rpl experiment two-cups [--seeds N] [--world W] [--plan FILE]\n"
    "                      [--distances CM,CM,...] [--timeout S] [--threads N]\n"
    "                      [--out FILE.csv] [--png FILE]\n"
    "  The default plan (examples/pick-two-cups.rpl) and the plan the transformational\n"
    "  planner makes of it, with cup-1 and cup-2 20 to 60 cm apart (default) along the table\n"
    "  edge, each projected under seeds 1 to N (default 10, at least 2).\n";

constexpr const char* kDefaultWorld = "examples/worlds/kitchen.rpl";
constexpr const char* kDefaultPlan = "examples/pick-two-cups.rpl";

// "20,25,30" in cm, to metres.
std::vector<double> distance_list(const std::string& text) {
  std::vector<double> v;
  size_t at = 0;
  while (true) {
    const size_t comma = text.find(',', at);
    const double cm = number(text.substr(at, comma - at), "--distances");
    if (!(cm > 0)) throw UsageError("--distances must be positive (cm)");
    v.push_back(cm / 100);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return v;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TwoCupsError("cannot open " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string fixed(double v, int decimals) {
  char t[48];
  std::snprintf(t, sizeof t, "%.*f", decimals, v);
  // No "-0.0000" for a coordinate a rounding error below zero.
  if (t[0] == '-' && std::string(t).find_first_not_of("-0.") == std::string::npos) return t + 1;
  return t;
}

std::string p_text(double p) { return p < 0.001 ? "< 0.001" : fixed(p, 3); }

std::string cm(double metres) { return fixed(100 * metres, 0) + " cm"; }

std::string padded(std::string s, size_t width) {
  // Widths count characters, and ± is two bytes.
  size_t shown = 0;
  for (unsigned char c : s) shown += (c & 0xC0) != 0x80;
  if (shown < width) s.append(width - shown, ' ');
  return s;
}

// What the planner did: kept a transformation, found no flaw, or tried a rule's candidate and
// turned it down (the flaw holds on the beliefs; the projections judge the candidate).
std::string planner_outcome(const TwoCupsRow& r) {
  if (r.applied) return "applied";
  if (!r.flawed) return "no flaw";
  if (r.rejected.empty()) return "flaw, no candidate";
  if (r.candidate.success_rate() < r.original.success_rate()) {
    return "rejected: " + fixed(100 * r.candidate.success_rate(), 0) + " % ok in " +
           fixed(r.candidate.mean(), 1) + " s";
  }
  return "rejected: " + fixed(r.candidate.mean(), 1) + " s, not faster";
}

std::string runs_text(const PlanRuns& r) {
  return fixed(r.mean(), 1) + " ± " + fixed(r.standard_deviation(), 1);
}

// The paper's figures (Section VII) at a distance: about 48 s before, about 32 s after up to
// about 45 cm, and the plan left alone beyond.
bool paper_applies(const learning::TwoCupsPaperFigures& paper, double distance) {
  return distance <= paper.cut_off + 1e-9;
}

void print_table(const std::vector<TwoCupsRow>& rows, const TwoCupsRequest& rq,
                 const std::string& world_source, const std::string& plan,
                 const learning::TwoCupsPaperFigures& paper, std::ostream& out) {
  out << "rpl experiment two-cups: world " << rq.world.name << " (" << world_source << "), plan "
      << plan << " (" << rq.plan_source << "), " << rq.seeds << " seeds per distance\n";
  if (!rows.empty()) {
    const TwoCupsRow& r = rows.front();
    out << "  cups centred on (" << fixed((r.cup_1.x + r.cup_2.x) / 2, 3) << ", "
        << fixed((r.cup_1.y + r.cup_2.y) / 2, 3)
        << ") along the table edge; durations in simulated s, mean ± sd over the seeds\n";
  }
  out << "            ours" << std::string(76, ' ') << "| the paper\n";
  out << "  distance  default       ok     transformed   ok     planner                      "
         "Welch p  | default  transformed  applied\n";
  for (const TwoCupsRow& r : rows) {
    const bool p_applied = paper_applies(paper, r.distance);
    out << "  " << padded(cm(r.distance), 10) << padded(runs_text(r.original), 14)
        << padded(fixed(100 * r.original.success_rate(), 0) + " %", 7)
        << padded(runs_text(r.transformed), 14)
        << padded(fixed(100 * r.transformed.success_rate(), 0) + " %", 7)
        << padded(planner_outcome(r), 29) << padded(p_text(r.test.p_value), 9) << "| ~"
        << padded(fixed(paper.default_seconds, 0), 8) << "~"
        << padded(fixed(p_applied ? paper.transformed_seconds : paper.default_seconds, 0), 12)
        << (p_applied ? "yes" : "no") << "\n";
  }
  double largest = -1, before = 0, after = 0;
  int n = 0, warnings = 0;
  for (const TwoCupsRow& r : rows) {
    warnings += r.warnings;
    if (!r.applied) continue;
    largest = std::max(largest, r.distance);
    before += r.original.mean();
    after += r.transformed.mean();
    ++n;
  }
  if (n == 0) {
    out << "  the planner applied no transformation at any distance";
  } else {
    out << "  transformed at " << n << " of " << rows.size() << " distances, up to " << cm(largest)
        << "; there the mean goes from " << fixed(before / n, 1) << " s to " << fixed(after / n, 1)
        << " s";
  }
  out << " (the paper: ~" << fixed(paper.default_seconds, 0) << " s to ~"
      << fixed(paper.transformed_seconds, 0) << " s up to ~" << cm(paper.cut_off)
      << ", no transformation beyond)\n";
  std::vector<std::string> rules;  // over all distances, in the order first applied
  for (const TwoCupsRow& r : rows) {
    for (const std::string& rule : r.rules) {
      if (std::find(rules.begin(), rules.end(), rule) == rules.end()) rules.push_back(rule);
    }
  }
  if (!rules.empty()) {
    out << "  rules applied:";
    for (const std::string& rule : rules) out << " " << rule;
    out << "\n";
  }
  if (warnings) {
    out << "  (" << warnings << " warning lines of the projections not shown, e.g. ARPLACEs "
        << "extrapolated beyond the GSM's training range)\n";
  }
}

std::string joined(const std::vector<double>& v) {
  std::string s;
  for (double d : v) s += (s.empty() ? "" : " ") + fixed(d, 4);
  return s;
}

std::string csv(const std::vector<TwoCupsRow>& rows, int seeds,
                const learning::TwoCupsPaperFigures& paper) {
  std::ostringstream s;
  s << "distance_m,seeds,cup_1_x,cup_1_y,cup_2_x,cup_2_y,default_mean_s,default_sd_s,"
       "default_success,transformed_mean_s,transformed_sd_s,transformed_success,applied,rules,"
       "stopped,flaw_found,candidate_mean_s,candidate_success,welch_t,welch_df,p_value,paper_"
       "default_s,paper_transformed_s,paper_applied,"
       "default_durations_s,transformed_durations_s\n";
  for (const TwoCupsRow& r : rows) {
    const bool p_applied = paper_applies(paper, r.distance);
    std::string rules;
    for (const std::string& rule : r.rules) rules += (rules.empty() ? "" : " ") + rule;
    s << fixed(r.distance, 3) << "," << seeds << "," << fixed(r.cup_1.x, 4) << ","
      << fixed(r.cup_1.y, 4) << "," << fixed(r.cup_2.x, 4) << "," << fixed(r.cup_2.y, 4) << ","
      << fixed(r.original.mean(), 4) << "," << fixed(r.original.standard_deviation(), 4) << ","
      << fixed(r.original.success_rate(), 3) << "," << fixed(r.transformed.mean(), 4) << ","
      << fixed(r.transformed.standard_deviation(), 4) << ","
      << fixed(r.transformed.success_rate(), 3) << "," << (r.applied ? "yes" : "no") << "," << rules
      << "," << r.stopped << "," << (r.flawed ? "yes" : "no") << ","
      << (r.rejected.empty() ? "" : fixed(r.candidate.mean(), 4)) << ","
      << (r.rejected.empty() ? "" : fixed(r.candidate.success_rate(), 3)) << ","
      << fixed(r.test.t, 4) << "," << fixed(r.test.df, 3) << "," << r.test.p_value << ","
      << fixed(paper.default_seconds, 0) << ","
      << fixed(p_applied ? paper.transformed_seconds : paper.default_seconds, 0) << ","
      << (p_applied ? "yes" : "no") << "," << joined(r.original.durations) << ","
      << joined(r.transformed.durations) << "\n";
  }
  return s.str();
}

int two_cups(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Flags f = parse_flags(
      args, 1,
      {"--seeds", "--world", "--plan", "--distances", "--timeout", "--threads", "--out", "--png"});
  TwoCupsRequest rq;
  rq.seeds = static_cast<int>(count(f, "--seeds", 10, 2, 10000));
  rq.threads = static_cast<int>(count(f, "--threads", 0, 1, 256));
  if (const std::string* s = flag(f, "--timeout")) rq.timeout = number(*s, "--timeout");
  if (!(rq.timeout > 0)) throw UsageError("--timeout must be a positive number of seconds");
  if (const std::string* s = flag(f, "--distances")) rq.distances = distance_list(*s);

  std::string world_source = kDefaultWorld + std::string(", compiled in");
  if (const std::string* path = flag(f, "--world")) {
    rq.world = sim::load_world_file(*path);
    world_source = *path;
  } else {
    rq.world = sim::world_from_datums(sim::read_datums(learning::kTwoCupsWorld, kDefaultWorld),
                                      kDefaultWorld);
  }
  if (const std::string* path = flag(f, "--plan")) {
    rq.plan_text = file_text(*path);
    rq.plan_source = *path;
  } else {
    rq.plan_text = learning::kTwoCupsPlan;
    rq.plan_source = kDefaultPlan;
  }
  // Catch a world without the two cups before loading anything.
  world_with_cups_apart(rq.world, 0.4);

  std::string error;
  const sim::SimModule* sim = load_sim_module(error);
  if (!sim) throw TwoCupsError(error);
  // The pictures module is loaded before the run, so a missing one costs no run.
  const learning::PicturesModule* pictures = nullptr;
  if (flag(f, "--png") && !(pictures = load_pictures_module(error))) throw TwoCupsError(error);

  const std::vector<TwoCupsRow> rows =
      run_two_cups_experiment(rq, *sim, sim::terminal_progress(err));
  const learning::TwoCupsPaperFigures paper;
  const std::string plan = rows.empty() ? std::string() : rows.front().plan;
  print_table(rows, rq, world_source, plan, paper, out);
  if (const std::string* path = flag(f, "--out")) {
    try {
      learning::write_file_atomically(*path, csv(rows, rq.seeds, paper));
    } catch (const std::runtime_error& e) {
      throw TwoCupsError(e.what());
    }
    out << "wrote " << *path << "\n";
  }
  if (const std::string* path = flag(f, "--png")) {
    std::vector<learning::TwoCupsPlotRow> points;
    for (const TwoCupsRow& r : rows) {
      points.push_back({r.distance, r.original.mean(), r.original.standard_deviation(),
                        r.transformed.mean(), r.transformed.standard_deviation(), r.applied,
                        r.test.p_value, !r.rejected.empty(), r.candidate.mean(),
                        r.candidate.success_rate()});
    }
    if (!pictures->write_two_cups_plot(points, paper, rq.seeds, *path, error)) {
      throw TwoCupsError(error);
    }
    out << "wrote " << *path << "\n";
  }
  return 0;
}

}  // namespace

int two_cups_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.size() > 1 && (args[1] == "--help" || args[1] == "-h")) {
      out << kUsage;
      return 0;
    }
    return two_cups(args, out, err);
  } catch (const UsageError& e) {
    err << "rpl experiment two-cups: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const sim::WorldFileError& e) {
    err << "rpl experiment two-cups: " << e.what() << "\n";
  } catch (const TwoCupsError& e) {
    err << "rpl experiment two-cups: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace arplan::cli
