// Argument parsing and output for the sim subcommands. Results go to `out` as JSON; messages
// and the progress bar go to `err`, the bar only when that is std::cerr on a terminal.
#include "sim/sim_command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "plans/trace_io.hpp"
#include "sim/map_render.hpp"
#include "sim/navigation.hpp"
#include "sim/progress_bar.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_world.hpp"
#include "sim/sweep.hpp"
#include "sim/world_file.hpp"

namespace arplan::sim {

namespace {

constexpr const char* kUsage =
    "usage: rpl sim scenario --world W --robot X,Y[,THETA] --cup X,Y [--estimate X,Y]\n"
    "                        [--start X,Y[,THETA]] [--arm left|right] [--seed N]\n"
    "                        [--cup-name NAME]\n"
    "       rpl sim sweep --world W --cup X,Y --arm left|right --png FILE [--csv FILE]\n"
    "                     [--episodes N] [--seed N] [--threads N] [--extent M]\n"
    "                     [--cup-name NAME]\n"
    "       rpl sim render --world W --png FILE [--path X,Y[,THETA]]\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Flags = std::map<std::string, std::string>;

Flags parse_flags(const std::vector<std::string>& args, size_t first,
                  std::initializer_list<const char*> allowed) {
  Flags f;
  for (size_t i = first; i < args.size(); i += 2) {
    const std::string& k = args[i];
    bool known = false;
    for (const char* a : allowed) known |= k == a;
    if (!known) throw UsageError("unknown option '" + k + "'");
    if (i + 1 >= args.size()) throw UsageError("option " + k + " needs a value");
    f[k] = args[i + 1];
  }
  return f;
}

const std::string& need(const Flags& f, const std::string& key) {
  auto it = f.find(key);
  if (it == f.end()) throw UsageError("missing " + key);
  return it->second;
}

double parse_number(const std::string& s, const std::string& what) {
  double v = 0;
  const char* b = s.data();
  const auto [p, ec] = std::from_chars(b, b + s.size(), v);
  if (ec != std::errc() || p != b + s.size()) {
    throw UsageError(what + ": '" + s + "' is not a number");
  }
  if (!std::isfinite(v)) throw UsageError(what + ": '" + s + "' is not a finite number");
  return v;
}

std::vector<double> parse_numbers(const std::string& s, size_t lo, size_t hi,
                                  const std::string& what) {
  std::vector<double> v;
  size_t at = 0;
  while (true) {
    const size_t comma = s.find(',', at);
    v.push_back(parse_number(s.substr(at, comma - at), what));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  if (v.size() < lo || v.size() > hi) {
    throw UsageError(what + " expects " + std::to_string(lo) +
                     (hi > lo ? " or " + std::to_string(hi) : "") + " comma-separated numbers");
  }
  return v;
}

Vec2 parse_point(const Flags& f, const std::string& key) {
  const auto v = parse_numbers(need(f, key), 2, 2, key);
  return {v[0], v[1]};
}

Arm parse_arm(const Flags& f) {
  auto it = f.find("--arm");
  if (it == f.end() || it->second == "left") return Arm::Left;
  if (it->second == "right") return Arm::Right;
  throw UsageError("--arm must be left or right");
}

uint64_t parse_seed(const Flags& f) {
  auto it = f.find("--seed");
  if (it == f.end()) return 1;
  uint64_t v = 0;
  const std::string& s = it->second;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    throw UsageError("--seed must be a whole number");
  return v;
}

// A position on the command line that the world cannot have. Reported as a bad world file's
// faults are, naming the option: exit status 1, and nothing written.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string point_text(Vec2 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

// The world as the learning scenario sees it: `cup` (the first cup when empty) at `at`, the
// other cups taken away, checked by the world file's own rules.
WorldSpec with_cup_at(const WorldSpec& world, const std::string& cup, Vec2 at,
                      const std::string& option) {
  WorldSpec w = world;
  auto it = std::find_if(w.cups.begin(), w.cups.end(),
                         [&](const Cup& c) { return cup.empty() || c.name == cup; });
  if (it == w.cups.end()) return w;  // the scenario says there is no such cup
  it->position = at;
  w.cups = {*it};
  for (const WorldFault& f : validate(w))
    if (f.object == it->name) throw InputError(option + ": " + f.message);
  return w;
}

// A pose the base could stand at: on the floor, clear of walls, tables, obstacles and cups.
void check_base_pose(const SimWorld& w, Vec2 p, const std::string& option,
                     const std::string& what) {
  if (!w.on_floor(p))
    throw InputError(option + ": " + what + " " + point_text(p) + " is not on the room's floor");
  if (auto hit = w.base_collision({p.x, p.y, 0}))
    throw InputError(option + ": " + what + " " + point_text(p) + " would stand inside '" +
                     w.scene().name(*hit) + "'");
}

nlohmann::json pose_json(const Pose2& p) { return {{"x", p.x}, {"y", p.y}, {"theta", p.theta}}; }

int scenario(const std::vector<std::string>& args, std::ostream& out) {
  const Flags f = parse_flags(
      args, 1,
      {"--world", "--robot", "--start", "--cup", "--estimate", "--arm", "--seed", "--cup-name"});
  const std::string world_path = need(f, "--world");
  const auto r = parse_numbers(need(f, "--robot"), 2, 3, "--robot");
  ScenarioInput in;
  in.goal = {r[0], r[1], r.size() > 2 ? r[2] : 0.0};
  in.face_table = r.size() == 2;
  in.cup_true = parse_point(f, "--cup");
  in.cup_estimate = f.count("--estimate") ? parse_point(f, "--estimate") : in.cup_true;
  in.arm = parse_arm(f);
  in.seed = parse_seed(f);
  if (f.count("--start")) {
    const auto s = parse_numbers(f.at("--start"), 2, 3, "--start");
    in.start = Pose2{s[0], s[1], s.size() > 2 ? s[2] : 0.0};
  }
  const std::string cup = f.count("--cup-name") ? f.at("--cup-name") : "";
  const WorldSpec world =
      with_cup_at(load_world_file(world_path), cup, in.cup_true, "--cup " + need(f, "--cup"));
  {
    const SimWorld w(world, 0);
    check_base_pose(w, {in.goal.x, in.goal.y}, "--robot " + need(f, "--robot"), "the robot at");
    if (in.start)
      check_base_pose(w, {in.start->x, in.start->y}, "--start " + f.at("--start"), "the start");
    if (!w.on_floor(in.cup_estimate))
      throw InputError("--estimate " + f.at("--estimate") + ": the estimate " +
                       point_text(in.cup_estimate) + " is not in the room");
  }
  const ScenarioOutcome o = execute_scenario(world, in, cup);
  nlohmann::json j = {{"success", o.success},
                      {"reason", reason_name(o.reason)},
                      {"duration", o.duration},
                      {"goal", pose_json(o.goal)},
                      {"reached", pose_json(o.reached)},
                      {"belief", pose_json(o.belief.pose)},
                      {"belief_covariance",
                       {o.belief.covariance[0], o.belief.covariance[1], o.belief.covariance[2]}},
                      {"arm", arm_name(in.arm)},
                      {"cup_true", {in.cup_true.x, in.cup_true.y}},
                      {"cup_estimate", {in.cup_estimate.x, in.cup_estimate.y}},
                      {"seed", in.seed}};
  if (!o.collided_with.empty()) j["collided_with"] = o.collided_with;
  out << j.dump() << "\n";
  return 0;
}

int sweep(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Flags f = parse_flags(args, 1,
                              {"--world", "--cup", "--arm", "--png", "--csv", "--seed", "--threads",
                               "--extent", "--cup-name", "--episodes"});
  const std::string world_path = need(f, "--world");
  const std::string png = need(f, "--png");
  SweepRequest rq;
  rq.cup = parse_point(f, "--cup");
  if (!f.count("--arm")) throw UsageError("missing --arm");
  rq.arm = parse_arm(f);
  rq.seed = parse_seed(f);
  if (f.count("--threads")) {
    const double t = parse_number(f.at("--threads"), "--threads");
    if (!(t >= 1 && t <= 256) || t != std::floor(t)) throw UsageError("--threads must be 1 to 256");
    rq.threads = static_cast<int>(t);
  }
  if (f.count("--extent")) {
    rq.half_extent = parse_number(f.at("--extent"), "--extent");
    if (!(rq.half_extent > 0.05 && rq.half_extent <= 5)) {
      throw UsageError("--extent must be between 0.05 and 5 metres");
    }
  }
  if (f.count("--episodes")) {
    const double e = parse_number(f.at("--episodes"), "--episodes");
    if (!(e >= 1 && e <= 1000) || e != std::floor(e))
      throw UsageError("--episodes must be 1 to 1000");
    rq.episodes = static_cast<int>(e);
  }
  if (f.count("--cup-name")) rq.cup_name = f.at("--cup-name");
  const WorldSpec world =
      with_cup_at(load_world_file(world_path), rq.cup_name, rq.cup, "--cup " + need(f, "--cup"));
  const SuccessMap map = sweep_success_map(world, rq, terminal_progress(err));
  try {
    render_success_map(world, map).save(png);
  } catch (const draw::DrawError& e) {
    err << "sim sweep: " << e.what() << "\n";
    return 1;
  }
  nlohmann::json j = {{"cells", map.nx * map.ny},     {"episodes", map.episodes},
                      {"successes", map.successes()}, {"seconds", map.seconds},
                      {"threads", map.threads},       {"png", png},
                      {"arm", arm_name(rq.arm)},      {"cup", {rq.cup.x, rq.cup.y}}};
  if (f.count("--csv")) {
    try {
      plans::write_file_atomically(f.at("--csv"), success_map_csv(map));
    } catch (const plans::TraceFileError& e) {
      err << "sim sweep: " << e.what() << "\n";
      return 1;
    }
    j["csv"] = f.at("--csv");
  }
  out << j.dump() << "\n";
  return 0;
}

int render(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Flags f = parse_flags(args, 1, {"--world", "--png", "--path"});
  const std::string world_path = need(f, "--world");
  const std::string png = need(f, "--png");
  std::optional<Pose2> goal;
  if (f.count("--path")) {
    const auto g = parse_numbers(f.at("--path"), 2, 3, "--path");
    goal = Pose2{g[0], g[1], g.size() > 2 ? g[2] : 0.0};
  }
  const WorldSpec world = load_world_file(world_path);
  nlohmann::json j = {{"png", png}};
  std::vector<Vec2> path;
  if (goal) {
    SimWorld w(world, 1);
    check_base_pose(w, {goal->x, goal->y}, "--path " + f.at("--path"), "the goal");
    const NavPlan plan = plan_path(w, *goal);
    j["path_reason"] = reason_name(plan.reason);
    j["path_length"] = plan.length;
    path = plan.waypoints;
    if (plan.reason != Reason::None) {
      err << "sim render: no path to (" << goal->x << ", " << goal->y
          << "): " << reason_name(plan.reason) << "\n";
    }
  }
  try {
    render_world(world, world.robot_start, path).save(png);
  } catch (const draw::DrawError& e) {
    err << "sim render: " << e.what() << "\n";
    return 1;
  }
  out << j.dump() << "\n";
  return 0;
}

}  // namespace

int run_sim_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.empty()) throw UsageError("missing subcommand");
    const std::string& cmd = args[0];
    if (cmd == "scenario") return scenario(args, out);
    if (cmd == "sweep") return sweep(args, out, err);
    if (cmd == "render") return render(args, out, err);
    if (cmd == "help" || cmd == "--help") {
      out << kUsage;
      return 0;
    }
    throw UsageError("unknown subcommand '" + cmd + "'");
  } catch (const UsageError& e) {
    err << "sim: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const InputError& e) {
    err << "sim " << args[0] << ": " << e.what() << "\n";
    return 1;
  } catch (const WorldFileError& e) {
    err << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "sim: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace arplan::sim
