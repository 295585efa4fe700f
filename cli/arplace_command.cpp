// rpl arplace: the ARPLACE map for grasping one cup, or the best joint place for several, from
// the command line, printed as one JSON line. Only the online half runs: no simulator.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/plan_commands.hpp"
#include "cli/sim_loader.hpp"
#include "learning/place_query.hpp"
#ifdef ARPLAN_HAVE_WORLD_FILES
#include "learning/sim_geometry.hpp"
#include "sim/world_file.hpp"
#endif

namespace arplan::cli {

namespace {

using learning::Arm;

constexpr const char* kArplaceUsage =
    "usage: rpl arplace --cup X,Y[,SXX,SXY,SYY] [--cup ...] [--arm left|right|both]\n"
    "                   [--gsm FILE ...] [--robot-sigma S | --robot-particles FILE]\n"
    "                   [--samples N] [--seed S] [--world W] [--csv FILE] [--png FILE]\n"
    "  --cup          a cup's believed position, with its covariance (m^2; default none)\n"
    "  --arm          the arm to grasp one cup with; both (the default) takes the better one.\n"
    "                 Several cups always get one arm each, the best assignment\n"
    "  --gsm          a GSM file for the arm it was learned for (default: the shipped models)\n"
    "  --robot-sigma  the robot's position uncertainty, a standard deviation in metres\n"
    "  --robot-particles  a CSV file of x,y[,weight] lines: the robot's position belief\n"
    "  --samples      Monte Carlo samples of each cup's position (default 100)\n"
    "  --world        place the cups by the world file's tables (default: the GSM's table)\n"
    "  --csv          write the map as x,y,probability lines\n"
    "  --png          draw the map (PNG, or SVG for .svg): one cup, the chosen arm's map; one\n"
    "                 cup with --arm both given, both arms' maps side by side; two cups, each\n"
    "                 cup's map with its arm and the joint map\n"
    "prints {\"best\": [x, y, theta], \"probability\": p, \"arms\": ...}\n";

struct UsageError {
  std::string message;
};
struct InputError {
  std::string message;
};

bool parse_number(const std::string& text, double& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return !errno && end != text.c_str() && !*end && std::isfinite(out);
}

bool parse_whole(const std::string& text, uint64_t& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtoull(text.c_str(), &end, 10);
  return !errno && end != text.c_str() && !*end && text[0] != '-';
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, by);) parts.push_back(part);
  if (!text.empty() && text.back() == by) parts.emplace_back();
  return parts;
}

learning::ObjectBelief parse_cup(const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
  std::vector<double> v;
  for (const std::string& p : parts) {
    double x = 0;
    if (!parse_number(p, x)) break;
    v.push_back(x);
  }
  if (v.size() != parts.size() || (v.size() != 2 && v.size() != 5))
    throw UsageError{"--cup " + text + ": expected X,Y or X,Y,SXX,SXY,SYY (numbers)"};
  learning::ObjectBelief b;
  b.mean = {v[0], v[1]};
  if (v.size() == 5) {
    b.covariance << v[2], v[3], v[3], v[4];
    const double det = v[2] * v[4] - v[3] * v[3];
    if (v[2] < 0 || v[4] < 0 || det < -1e-12 * (1 + v[2] + v[4]))
      throw InputError{"--cup " + text + ": the covariance is not positive semi-definite"};
  }
  return b;
}

learning::RobotPoseDistribution read_particles(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError{path + ": cannot read the particle file"};
  std::vector<learning::RobotPoseDistribution::Particle> particles;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> parts = split(line, ',');
    std::vector<double> v;
    for (const std::string& p : parts) {
      double x = 0;
      if (!parse_number(p, x)) break;
      v.push_back(x);
    }
    if (v.size() != parts.size() || v.size() < 2 || v.size() > 3 || (v.size() == 3 && v[2] < 0))
      throw InputError{path + ":" + std::to_string(line_number) +
                       ": expected x,y or x,y,weight (a weight >= 0)"};
    particles.push_back({{v[0], v[1]}, v.size() == 3 ? v[2] : 1.0});
  }
  if (particles.empty()) throw InputError{path + ": no particles"};
  try {
    return learning::RobotPoseDistribution::from_particles(std::move(particles));
  } catch (const std::exception& e) {
    throw InputError{path + ": " + e.what()};
  }
}

std::vector<learning::TableGeometry> world_tables(const std::string& path) {
#ifdef ARPLAN_HAVE_WORLD_FILES
  std::vector<learning::TableGeometry> tables;
  try {
    tables = learning::table_geometries(sim::load_world_file(path));
  } catch (const std::exception& e) {
    throw InputError{e.what()};
  }
  if (tables.empty()) throw InputError{path + ": the world has no tables"};
  return tables;
#else
  throw InputError{path + ": this rpl was built without world files (ARPLAN_BUILD_SIM=OFF)"};
#endif
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", x);
  return text;
}

std::string quoted_arm(Arm a) { return std::string("\"") + learning::arm_name(a) + "\""; }

int run(const std::vector<std::string>& args) {
  std::vector<learning::ObjectBelief> cups;
  std::vector<std::string> gsm_files;
  std::string arm = "both", particles_file, world_file, csv_file, png_file;
  bool arm_given = false;
  std::optional<double> robot_sigma;
  uint64_t samples = 100, seed = 1;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kArplaceUsage;
      return 0;
    } else if (a == "--cup") {
      cups.push_back(parse_cup(value()));
    } else if (a == "--arm") {
      arm = value();
      arm_given = true;
      if (arm != "left" && arm != "right" && arm != "both")
        throw UsageError{"--arm needs left, right or both"};
    } else if (a == "--gsm") {
      gsm_files.push_back(value());
    } else if (a == "--robot-sigma") {
      double s = 0;
      if (!parse_number(value(), s) || s < 0)
        throw UsageError{"--robot-sigma needs a standard deviation >= 0 in metres"};
      robot_sigma = s;
    } else if (a == "--robot-particles") {
      particles_file = value();
    } else if (a == "--samples") {
      if (!parse_whole(value(), samples) || samples == 0 || samples > 1'000'000)
        throw InputError{"--samples " + args[i] +
                         ": expected a number of samples from 1 to 1000000"};
    } else if (a == "--seed") {
      if (!parse_whole(value(), seed)) throw UsageError{"--seed needs a whole number"};
    } else if (a == "--world") {
      world_file = value();
    } else if (a == "--csv") {
      csv_file = value();
    } else if (a == "--png") {
      png_file = value();
    } else {
      throw UsageError{"unknown option " + a};
    }
  }
  if (cups.empty()) throw UsageError{"give at least one --cup X,Y"};
  if (robot_sigma && !particles_file.empty())
    throw UsageError{"give --robot-sigma or --robot-particles, not both"};
  if (cups.size() > 2) throw InputError{"more cups than arms: the robot has two"};
  if (cups.size() > 1 && arm != "both")
    throw UsageError{"--arm is for one cup; several cups get the best arm assignment"};

  std::vector<std::unique_ptr<learning::Gsm>> models;
  learning::PlaceQuery query;
  for (const std::string& path : gsm_files) {
    try {
      models.push_back(std::make_unique<learning::Gsm>(learning::read_gsm(path)));
    } catch (const std::exception& e) {
      throw InputError{e.what()};
    }
    const learning::Gsm*& slot =
        models.back()->arm == Arm::Left ? query.models.left : query.models.right;
    if (slot)
      throw InputError{path + ": a second GSM for the " +
                       std::string(learning::arm_name(models.back()->arm)) + " arm"};
    slot = models.back().get();
  }
  // A model given for the other arm only is a mistake, not a wish for the shipped one.
  if (!models.empty() && (arm == "left" || arm == "right") &&
      !(arm == "left" ? query.models.left : query.models.right))
    throw InputError{gsm_files.front() + ": the GSM is for the " +
                     std::string(learning::arm_name(models.front()->arm)) + " arm, but --arm is " +
                     arm};
  if (robot_sigma)
    query.robot = learning::RobotPoseDistribution::gaussian(Eigen::Matrix2d::Identity() *
                                                            (*robot_sigma * *robot_sigma));
  if (!particles_file.empty()) query.robot = read_particles(particles_file);
  query.samples = static_cast<int>(samples);
  query.seed = seed;
  try {
    query.tables =
        world_file.empty()
            ? std::vector{query.models.of(arm == "right" ? Arm::Right : Arm::Left).training_table}
            : world_tables(world_file);
  } catch (const learning::GsmError& e) {
    throw InputError{e.what()};
  }

  const learning::PicturesModule* pictures = nullptr;
  if (!png_file.empty()) {
    std::string error;
    pictures = load_pictures_module(error);
    if (!pictures) throw InputError{error};
  }

  learning::ProbabilityMap map;
  std::string arms;
  // The maps the picture shows beside the answer (see kArplaceUsage).
  std::vector<learning::ProbabilityMap> shown;
  std::vector<std::string> titles;
  try {
    if (cups.size() == 1) {
      std::optional<Arm> chosen;
      if (arm == "left") chosen = Arm::Left;
      if (arm == "right") chosen = Arm::Right;
      learning::Arplace place = learning::object_place(query, cups[0], chosen);
      for (const std::string& w : place.warnings)
        std::cerr << "rpl arplace: warning: " << w << "\n";
      map = std::move(place.map);
      arms = quoted_arm(place.arm);
      if (pictures && arm_given && arm == "both") {
        for (Arm a : {Arm::Left, Arm::Right}) {
          shown.push_back(learning::object_place(query, cups[0], a).map);
          titles.push_back(std::string(learning::arm_name(a)) + " arm" +
                           (a == place.arm ? " (chosen)" : ""));
        }
      } else if (pictures) {
        shown.push_back(map);
        titles.push_back("ARPLACE, " + std::string(learning::arm_name(place.arm)) + " arm");
      }
    } else {
      learning::JointPlaceResult joint = learning::joint_place(query, cups);
      map = std::move(joint.place.map);
      arms = "[" + quoted_arm(joint.place.arms[0]) + ", " + quoted_arm(joint.place.arms[1]) + "]";
      if (pictures) {
        for (size_t c = 0; c < cups.size(); ++c) {
          const Arm a = joint.place.arms[c];
          shown.push_back(learning::object_place(query, cups[c], a).map);
          titles.push_back("cup " + std::to_string(c + 1) + ", " + learning::arm_name(a) + " arm");
        }
        shown.push_back(map);
        titles.push_back("joint");
      }
    }
  } catch (const std::exception& e) {
    throw InputError{e.what()};
  }
  const learning::MapCell best = map.argmax();
  if (pictures) {
    learning::MapScene scene;
    scene.tables = query.tables;
    for (size_t c = 0; c < cups.size(); ++c) {
      learning::CupMark mark;
      mark.position = cups[c].mean;
      mark.covariance = cups[c].covariance;
      if (cups.size() > 1) mark.label = "cup " + std::to_string(c + 1);
      scene.cups.push_back(mark);
    }
    std::vector<learning::MapPanel> panels;
    for (size_t i = 0; i < shown.size(); ++i) panels.push_back({&shown[i], scene, titles[i]});
    std::string error;
    learning::MapPictureOptions options;
    options.fit = true;  // the 3 x 3 m grid is mostly empty: show the places and the cups
    if (!pictures->write_arplace_picture(panels, options, png_file, error))
      throw InputError{error.find(png_file) == std::string::npos ? png_file + ": " + error : error};
  }
  if (!csv_file.empty()) {
    try {
      map.write_csv(csv_file);
    } catch (const std::exception& e) {
      if (pictures) std::remove(png_file.c_str());  // all or nothing
      throw InputError{e.what()};
    }
  }
  std::cout << "{\"best\": [" << number(best.position.x()) << ", " << number(best.position.y())
            << ", " << number(map.heading) << "], \"probability\": " << number(best.probability)
            << ", \"arms\": " << arms << "}\n";
  return 0;
}

}  // namespace

int arplace_command(const std::vector<std::string>& args) {
  try {
    return run(args);
  } catch (const UsageError& e) {
    std::cerr << "rpl arplace: " << e.message << "\n" << kArplaceUsage;
    return 2;
  } catch (const InputError& e) {
    std::cerr << "rpl arplace: " << e.message << "\n";
    return 1;
  }
}

}  // namespace arplan::cli
