#include "learning/learn_command.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "learning/boundary_picture.hpp"
#include "learning/episodes.hpp"
#include "learning/gsm_learning.hpp"
#include "learning/learning_report.hpp"
#include "learning/mode_picture.hpp"
#include "learning/picture_marks.hpp"
#include "sim/progress_bar.hpp"
#include "sim/world_file.hpp"

namespace arplan::learning {

namespace {

constexpr const char* kUsage =
    "usage: rpl learn --world W --arm left|right [--episodes N] [--seed S] [--threads N]\n"
    "                 --out FILE [--experience FILE.csv | --from-experience FILE.csv]\n"
    "                 [--png FILE]\n"
    "  --png  draw the learned boundaries of all training positions over their experience\n"
    "         into FILE (the paper's Fig. 4), and the mean boundary with its first two modes\n"
    "         into FILE with -modes before the extension (Fig. 6a); PNG, or SVG for .svg\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::map<std::string, std::string> parse_flags(const std::vector<std::string>& args) {
  static const char* const kKnown[] = {"--world",   "--arm", "--episodes",   "--seed",
                                       "--threads", "--out", "--experience", "--from-experience",
                                       "--png"};
  std::map<std::string, std::string> flags;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (std::find(std::begin(kKnown), std::end(kKnown), a) == std::end(kKnown)) {
      throw UsageError("unknown argument '" + a + "'");
    }
    if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
    if (!flags.emplace(a, args[++i]).second) throw UsageError(a + " given twice");
  }
  return flags;
}

uint64_t count_flag(const std::map<std::string, std::string>& f, const std::string& name,
                    uint64_t fallback, uint64_t min, uint64_t max) {
  const auto it = f.find(name);
  if (it == f.end()) return fallback;
  uint64_t v = 0;
  const std::string& s = it->second;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < min || v > max) {
    throw UsageError(name + " expects an integer from " + std::to_string(min) + " to " +
                     std::to_string(max) + ", got '" + s + "'");
  }
  return v;
}

std::string need(const std::map<std::string, std::string>& f, const std::string& name) {
  const auto it = f.find(name);
  if (it == f.end()) throw UsageError("missing " + name);
  return it->second;
}

// learned-boundaries.png -> learned-boundaries-modes.png, in the same folder.
std::string modes_path(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-modes" + p.extension().string())).string();
}

bool picture_extension(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".png" || ext == ".svg";
}

// Fig. 4 and Fig. 6a of what was learned, both files or neither. DrawError on failure.
void write_pictures(const GsmLearning& learned, const TableGeometry& table,
                    const std::string& path) {
  std::vector<TrainingBoundary> positions;
  for (const PositionModel& m : learned.positions) {
    TrainingBoundary b;
    b.cup = m.cup;
    b.contour = m.boundary.points;
    b.aligned = m.aligned;
    for (size_t i = 0; i < m.robots.size(); ++i)
      b.experience.push_back({m.robots[i], m.success[i]});
    positions.push_back(std::move(b));
  }
  BoundaryPictureOptions boundaries;
  boundaries.title = "learned boundaries, " + std::string(arm_name(learned.gsm.arm)) + " arm";
  boundaries.table = pictures::in_edge_frame(table);
  boundaries.experience = BoundaryPictureOptions::Experience::All;
  boundary_picture(positions, boundaries).save(path);
  try {
    mode_picture(learned.gsm).save(modes_path(path));
  } catch (...) {
    std::filesystem::remove(path);
    throw;
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int run_learn_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::map<std::string, std::string> f;
  std::string world_path, out_path, arm_text;
  EpisodeRequest rq;
  try {
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
      out << kUsage;
      return 0;
    }
    f = parse_flags(args);
    world_path = need(f, "--world");
    out_path = need(f, "--out");
    arm_text = need(f, "--arm");
    if (arm_text != "left" && arm_text != "right") {
      throw UsageError("--arm expects left or right, got '" + arm_text + "'");
    }
    rq.arm = arm_text == "left" ? Arm::Left : Arm::Right;
    rq.episodes_per_position = static_cast<int>(count_flag(f, "--episodes", 350, 10, 1'000'000));
    rq.seed = count_flag(f, "--seed", 1, 0, UINT64_MAX);
    rq.threads = static_cast<int>(count_flag(f, "--threads", 0, 1, 256));
    if (f.count("--experience") && f.count("--from-experience")) {
      throw UsageError("--experience and --from-experience exclude each other");
    }
    if (f.count("--png") && !picture_extension(f.at("--png"))) {
      throw UsageError("--png expects a file ending in .png or .svg, got '" + f.at("--png") + "'");
    }
    if (f.count("--from-experience") && (f.count("--episodes") || f.count("--threads"))) {
      throw UsageError(
          "--from-experience re-learns without simulating: no --episodes or --threads");
    }
  } catch (const UsageError& e) {
    err << "rpl learn: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    const sim::WorldSpec world = sim::load_world_file(world_path);
    const TrainingSetup setup = training_setup(world);
    ExperienceSet experience;
    const auto start = std::chrono::steady_clock::now();
    double simulating = 0;
    if (const auto from = f.find("--from-experience"); from != f.end()) {
      experience = read_experience(from->second);
      if (experience.arm != rq.arm) {
        throw LearnError(from->second + ": the experience is for the " + arm_name(experience.arm) +
                         " arm, not the " + arm_text);
      }
      if (!experience.world.empty() && experience.world != world.name) {
        throw LearnError(from->second + ": the experience is from world '" + experience.world +
                         "', not '" + world.name + "'");
      }
      if (experience.positions() != static_cast<int>(setup.cups.size())) {
        throw LearnError(from->second + ": the experience has " +
                         std::to_string(experience.positions()) + " cup positions, cup-positions " +
                         setup.position_set + " has " + std::to_string(setup.cups.size()));
      }
    } else {
      experience = collect_experience(world, setup, rq, sim::terminal_progress(err));
      simulating = seconds_since(start);
      if (const auto to = f.find("--experience"); to != f.end()) {
        write_experience(experience, to->second);
      }
    }
    GsmLearningOptions options;
    options.world = world.name;
    options.position_set = setup.position_set;
    options.table = setup.table;
    options.split_seed = experience.seed;
    const auto fitting_start = std::chrono::steady_clock::now();
    const GsmLearning learned = learn_gsm(experience, options);
    const double fitting = seconds_since(fitting_start);
    const auto png = f.find("--png");
    if (png != f.end()) write_pictures(learned, setup.table, png->second);
    try {
      write_gsm(learned.gsm, out_path);
    } catch (...) {
      if (png != f.end()) {
        std::filesystem::remove(png->second);
        std::filesystem::remove(modes_path(png->second));
      }
      throw;
    }
    char head[256];
    std::snprintf(head, sizeof head,
                  "rpl learn: world %s, cup-positions %s, %s arm, seed %llu (%.2f s simulating, "
                  "%.2f s fitting)\n",
                  world.name.c_str(), setup.position_set.c_str(), arm_text.c_str(),
                  static_cast<unsigned long long>(experience.seed), simulating, fitting);
    char fixed[200];
    std::snprintf(fixed, sizeof fixed,
                  "  FIXED's offset (the best in this experience): (%.3f, %.3f) from the cup in "
                  "the edge frame, %.1f %% success\n",
                  learned.gsm.fixed_offset.x(), learned.gsm.fixed_offset.y(),
                  100 * learned.gsm.fixed_offset_success_rate);
    out << head << statistics_report(learned.gsm.stats, learned.gsm.kept_modes()) << fixed
        << "wrote " << out_path << "\n";
    if (png != f.end())
      out << "wrote " << png->second << " and " << modes_path(png->second) << "\n";
    return 0;
  } catch (const sim::WorldFileError& e) {
    err << "rpl learn: " << e.what() << "\n";
  } catch (const ExperienceError& e) {
    err << "rpl learn: " << e.what() << "\n";
  } catch (const LearnError& e) {
    err << "rpl learn: " << e.what() << "\n";
  } catch (const GsmError& e) {
    err << "rpl learn: " << e.what() << "\n";
  } catch (const draw::DrawError& e) {
    err << "rpl learn: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace arplan::learning
