// Argument parsing, the tables and the plots of `rpl experiment`. The tables go to `out`, the
// progress bar to `err` when that is a terminal.
#include "learning/experiment_command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numbers>

#include "draw/plot.hpp"
#include "learning/experiment_plots.hpp"
#include "learning/joint_distance.hpp"
#include "learning/pla4man_experiment.hpp"
#include "learning/sim_geometry.hpp"
#include "sim/command_flags.hpp"
#include "sim/navigation_noise.hpp"
#include "sim/progress_bar.hpp"
#include "sim/world_file.hpp"
#include "sim/world_reader.hpp"

namespace arplan::learning {

// examples/worlds/kitchen.rpl, compiled in (learning/CMakeLists.txt): the world the shipped
// models were learned in, so the experiments run from any directory.
extern const char* const kShippedModelsWorld;

namespace {

using sim::count;
using sim::flag;
using sim::Flags;
using sim::number;
using sim::parse_flags;
using sim::UsageError;

constexpr const char* kUsage =
    "usage: rpl experiment joint-distance [--world W] [--gsm FILE --gsm FILE] [--cup-sigma S]\n"
    "                      [--threshold P] [--samples N] [--seed S] [--png FILE]\n"
    "       rpl experiment pla4man-vs-fixed [--world W] [--arm left|right] [--gsm FILE]\n"
    "                      [--episodes N] [--seed S] [--threads N] [--sigmas S1,S2,...]\n"
    "                      [--png FILE]\n"
    "       rpl experiment two-cups ... (the planner's experiment: rpl experiment two-cups "
    "--help)\n";

uint64_t seed(const Flags& f) { return static_cast<uint64_t>(count(f, "--seed", 1, 0, LONG_MAX)); }

// The GSM of each arm: from --gsm files (each says its arm), else the shipped ones.
std::map<Arm, Gsm> models(const Flags& f) {
  std::map<Arm, Gsm> m = {{Arm::Left, shipped_gsm(Arm::Left)},
                          {Arm::Right, shipped_gsm(Arm::Right)}};
  for (auto [it, end] = f.equal_range("--gsm"); it != end; ++it) {
    Gsm g = read_gsm(it->second);
    m[g.arm] = std::move(g);
  }
  return m;
}

// Where the robot really is when it stands at a place it drove to from its start: the arrival
// error of that drive (a straight line, then a quarter turn to face the table) and the
// localisation error, both as the simulator draws them (sim/navigation_noise.hpp).
RobotPoseDistribution robot_pose_error(const sim::WorldSpec& world, const Eigen::Vector2d& cup,
                                       const TableEdgeFrame& edge) {
  const sim::NavigationNoise n;
  const double d = (cup - Eigen::Vector2d(world.robot_start.x, world.robot_start.y)).norm();
  const double phi = std::numbers::pi / 2;
  const double arrival = n.settle_xy * n.settle_xy + std::pow(n.xy_per_metre * d, 2) +
                         std::pow(n.xy_per_radian * phi, 2);
  const Eigen::Vector2d into = edge.into();  // the robot's heading at the table
  const Eigen::Matrix2d heading = into * into.transpose();
  const Eigen::Matrix2d across = Eigen::Matrix2d::Identity() - heading;
  const Eigen::Matrix2d localisation = n.localisation_along * n.localisation_along * heading +
                                       n.localisation_across * n.localisation_across * across;
  return RobotPoseDistribution::gaussian(arrival * Eigen::Matrix2d::Identity() + localisation);
}

sim::WorldSpec world_of(const Flags& f) {
  if (const std::string* path = flag(f, "--world")) return sim::load_world_file(*path);
  return sim::world_from_datums(sim::read_datums(kShippedModelsWorld, "kitchen.rpl"),
                                "kitchen.rpl");
}

std::string fixed(double v, int decimals) {
  char t[48];
  std::snprintf(t, sizeof t, "%.*f", decimals, v + 0.0);  // + 0.0: no "-0.000"
  if (std::string(t).find_first_not_of("-0.") == std::string::npos && t[0] == '-') {
    return t + 1;
  }
  return t;
}

int joint_distance(const std::vector<std::string>& args, std::ostream& out) {
  const Flags f = parse_flags(
      args, 1, {"--world", "--gsm", "--cup-sigma", "--threshold", "--samples", "--seed", "--png"},
      {"--gsm"});
  JointDistanceRequest rq;
  if (const std::string* s = flag(f, "--cup-sigma")) rq.cup_sigma = number(*s, "--cup-sigma");
  if (!(rq.cup_sigma >= 0)) throw UsageError("--cup-sigma must not be negative");
  if (const std::string* s = flag(f, "--threshold")) rq.threshold = number(*s, "--threshold");
  if (!(rq.threshold >= 0 && rq.threshold <= 1)) throw UsageError("--threshold is a probability");
  rq.samples = static_cast<int>(count(f, "--samples", 100, 1, 100000));
  rq.seed = seed(f);
  const std::map<Arm, Gsm> gsm = models(f);
  rq.table = gsm.at(Arm::Left).training_table;
  const sim::WorldSpec world = world_of(f);
  const TableEdgeFrame edge = front_edge_frame(rq.table);
  rq.robot = robot_pose_error(world, edge.to_world(rq.midpoint_local), edge);
  const std::vector<JointDistanceRow> rows =
      joint_distance_experiment(gsm.at(Arm::Left), gsm.at(Arm::Right), rq);

  out << "rpl experiment joint-distance: two cups " << fixed(100 * rq.midpoint_local.y(), 0)
      << " cm deep on table '" << rq.table.name << "', each seen with sigma "
      << fixed(100 * rq.cup_sigma, 1) << " cm, " << rq.samples << " samples\n";
  out << "  distance  best joint p  place (x, y)       arms (cup 1, cup 2)\n";
  for (const JointDistanceRow& r : rows) {
    out << "  " << fixed(100 * r.distance, 0) << " cm     " << fixed(r.best.probability, 3)
        << "        (" << fixed(r.best.position.x(), 3) << ", " << fixed(r.best.position.y(), 3)
        << ")   " << arm_name(r.arms[0]) << ", " << arm_name(r.arms[1])
        << (r.best.probability > rq.threshold ? "" : "   below threshold") << "\n";
  }
  const double cut = joint_distance_cut_off(rows, rq.threshold);
  out << "  threshold " << fixed(rq.threshold, 2) << ": "
      << (cut < 0 ? std::string("no distance has a joint place")
                  : "a joint place exists up to " + fixed(100 * cut, 0) + " cm")
      << " (the paper: up to 45 cm)\n";
  if (const std::string* png = flag(f, "--png")) {
    plot_joint_distance(rows, rq.threshold, *png);
    out << "wrote " << *png << "\n";
  }
  return 0;
}

std::vector<double> sigma_list(const std::string& text) {
  std::vector<double> v;
  size_t at = 0;
  while (true) {
    const size_t comma = text.find(',', at);
    v.push_back(number(text.substr(at, comma - at), "--sigmas"));
    if (!(v.back() >= 0)) throw UsageError("--sigmas must not be negative");
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return v;
}

int pla4man_vs_fixed(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Flags f = parse_flags(
      args, 1,
      {"--world", "--arm", "--gsm", "--episodes", "--seed", "--threads", "--sigmas", "--png"},
      {"--gsm"});
  Pla4manRequest rq;
  if (const std::string* a = flag(f, "--arm")) {
    if (*a != "left" && *a != "right") throw UsageError("--arm expects left or right");
    rq.arm = *a == "left" ? Arm::Left : Arm::Right;
  }
  rq.episodes = static_cast<int>(count(f, "--episodes", 300, 1, 1'000'000));
  rq.seed = seed(f);
  rq.threads = static_cast<int>(count(f, "--threads", 0, 1, 256));
  rq.sigmas = flag(f, "--sigmas") ? sigma_list(*flag(f, "--sigmas"))
                                  : std::vector<double>{0.0, 0.02, 0.04, 0.06};
  if (f.count("--gsm") > 1) throw UsageError("--gsm: give the one model of --arm");
  const sim::WorldSpec world = world_of(f);
  const Gsm gsm = f.count("--gsm") ? read_gsm(*flag(f, "--gsm")) : shipped_gsm(rq.arm);
  if (gsm.arm != rq.arm) {
    throw GsmError(*flag(f, "--gsm") + ": the model is for the " + arm_name(gsm.arm) +
                   " arm, not the " + arm_name(rq.arm));
  }
  if (!gsm.has_fixed_offset) {
    throw GsmError("the GSM holds no FIXED offset (learned before it was recorded); re-learn it");
  }
  rq.fixed_offset = gsm.fixed_offset;
  // Three cups on the GSM's training table: near the edge, in the middle, deep, all inside its
  // training range, as in the paper's three positions.
  const TableGeometry& table = gsm.training_table;
  const TableEdgeFrame edge = front_edge_frame(table);
  const Eigen::Vector2d lo = gsm.t_min, hi = gsm.t_max, mid = (lo + hi) / 2;
  for (const Eigen::Vector2d& t :
       {Eigen::Vector2d(mid.x() - 0.15, lo.y() + 0.25 * (hi.y() - lo.y())),
        Eigen::Vector2d(mid.x(), mid.y()),
        Eigen::Vector2d(mid.x() + 0.15, lo.y() + 0.75 * (hi.y() - lo.y()))}) {
    rq.cups.push_back(edge.to_world(t));
  }
  rq.robot = robot_pose_error(world, rq.cups[1], edge);

  const std::vector<Pla4manLevel> levels =
      pla4man_vs_fixed(world, gsm, rq, sim::terminal_progress(err));

  out << "rpl experiment pla4man-vs-fixed: world " << world.name << ", " << arm_name(rq.arm)
      << " arm, " << rq.episodes << " episodes per method and level, seed " << rq.seed << "\n";
  out << "  cups (world):";
  for (const Eigen::Vector2d& c : rq.cups)
    out << " (" << fixed(c.x(), 3) << ", " << fixed(c.y(), 3) << ")";
  out << "\n  FIXED stands at (" << fixed(rq.fixed_offset.x(), 3) << ", "
      << fixed(rq.fixed_offset.y(), 3) << ") from the cup in the table-edge frame ("
      << fixed(100 * gsm.fixed_offset_success_rate, 1)
      << " % of its training episodes succeeded)\n";
  out << "  cup sigma   PLA4MAN   FIXED     chi2     p\n";
  for (const Pla4manLevel& l : levels) {
    out << "  " << fixed(100 * l.sigma, 1) << " cm      " << fixed(100 * l.pla4man_rate(), 1)
        << " %    " << fixed(100 * l.fixed_rate(), 1) << " %    " << fixed(l.chi_square, 2)
        << "    " << fixed(l.p_value, 4) << "\n";
  }
  if (const std::string* png = flag(f, "--png")) {
    plot_pla4man_vs_fixed(levels, *png);
    out << "wrote " << *png << "\n";
  }
  return 0;
}

}  // namespace

int run_experiment_command(const std::vector<std::string>& args, std::ostream& out,
                           std::ostream& err) {
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      (args.empty() ? err : out) << kUsage;
      return args.empty() ? 2 : 0;
    }
    if (args[0] == "joint-distance") return joint_distance(args, out);
    if (args[0] == "pla4man-vs-fixed") return pla4man_vs_fixed(args, out, err);
    throw UsageError("unknown experiment '" + args[0] + "'");
  } catch (const UsageError& e) {
    err << "rpl experiment: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const sim::WorldFileError& e) {
    err << "rpl experiment: " << e.what() << "\n";
  } catch (const GsmError& e) {
    err << "rpl experiment: " << e.what() << "\n";
  } catch (const ArplaceError& e) {
    err << "rpl experiment: " << e.what() << "\n";
  } catch (const draw::DrawError& e) {
    err << "rpl experiment: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    err << "rpl experiment: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace arplan::learning
