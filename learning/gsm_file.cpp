// The GSM file: versioned JSON. Reading checks every field's presence, type, finiteness and
// dimensions, so a damaged file is an error that names the file and the field, never a model
// that computes nonsense.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "learning/atomic_file.hpp"
#include "learning/gsm.hpp"

namespace arplan::learning {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "arplan-gsm";

json vector_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

json pair_json(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

// Column c of `m` as a JSON array: a mode is stored as one 40-number array.
json column_json(const Eigen::MatrixXd& m, Eigen::Index c) {
  json a = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(m(r, c));
  return a;
}

// Checks a Gsm before it is written, so that no file is made that reading would refuse.
void check_writable(const Gsm& g, const std::string& path) {
  auto fail = [&](const std::string& what) {
    throw GsmError(path + ": cannot write GSM: " + what);
  };
  if (g.mean.size() != 2 * kBoundaryPoints)
    fail("mean has " + std::to_string(g.mean.size()) + " numbers, expected 40");
  if (g.modes.rows() != 2 * kBoundaryPoints)
    fail("modes have " + std::to_string(g.modes.rows()) + " rows, expected 40");
  if (g.weights.rows() != 3 || g.weights.cols() != g.modes.cols())
    fail("weights are " + std::to_string(g.weights.rows()) + " x " +
         std::to_string(g.weights.cols()) + ", expected 3 x " + std::to_string(g.modes.cols()));
  if (!g.mean.allFinite() || !g.modes.allFinite() || !g.weights.allFinite() ||
      !g.t_min.allFinite() || !g.t_max.allFinite() || !std::isfinite(g.table_height))
    fail("a number is not finite");
}

// Field access that knows where it is in the document, for the error messages.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw GsmError(source_ + ": GSM field '" + field + "': " + what);
  }

  const json& field(const json& object, const std::string& name, const std::string& path) const {
    auto it = object.find(name);
    if (it == object.end()) fail(path, "missing");
    return *it;
  }

  double number(const json& object, const std::string& name, const std::string& path) const {
    return as_number(field(object, name, path), path);
  }

  double as_number(const json& v, const std::string& path) const {
    if (v.is_null()) fail(path, "not a finite number (null: NaN or infinity when written)");
    if (!v.is_number()) fail(path, std::string("expected a number, found ") + v.type_name());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "not a finite number");
    return d;
  }

  std::string string(const json& object, const std::string& name, const std::string& path) const {
    const json& v = field(object, name, path);
    if (!v.is_string()) fail(path, std::string("expected a string, found ") + v.type_name());
    return v.get<std::string>();
  }

  const json& object(const json& parent, const std::string& name, const std::string& path) const {
    const json& v = field(parent, name, path);
    if (!v.is_object()) fail(path, std::string("expected an object, found ") + v.type_name());
    return v;
  }

  // An array of numbers; `size` < 0 accepts any length.
  std::vector<double> numbers(const json& v, const std::string& path, long size) const {
    if (!v.is_array())
      fail(path, std::string("expected an array of numbers, found ") + v.type_name());
    if (size >= 0 && static_cast<long>(v.size()) != size)
      fail(path, "has " + std::to_string(v.size()) + " numbers, expected " + std::to_string(size));
    std::vector<double> out;
    out.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i)
      out.push_back(as_number(v[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }

  Eigen::Vector2d pair(const json& object, const std::string& name, const std::string& path) const {
    const std::vector<double> v = numbers(field(object, name, path), path, 2);
    return {v[0], v[1]};
  }

  Arm arm(const json& object, const std::string& name, const std::string& path) const {
    const std::string a = string(object, name, path);
    if (a == "left") return Arm::Left;
    if (a == "right") return Arm::Right;
    fail(path, "expected \"left\" or \"right\", found \"" + a + "\"");
  }

 private:
  const std::string& source_;
};

TableGeometry read_table(const Reader& r, const json& j, const std::string& path) {
  TableGeometry t;
  t.name = r.string(j, "name", path + ".name");
  t.centre = r.pair(j, "centre", path + ".centre");
  t.yaw = r.number(j, "yaw", path + ".yaw");
  t.length = r.number(j, "length", path + ".length");
  t.width = r.number(j, "width", path + ".width");
  t.height = r.number(j, "height", path + ".height");
  if (t.length <= 0 || t.width <= 0) r.fail(path, "a table's length and width must be positive");
  return t;
}

LearningStats read_stats(const Reader& r, const json& j) {
  LearningStats s;
  s.world = r.string(j, "world", "stats.world");
  s.position_set = r.string(j, "position_set", "stats.position_set");
  const double positions = r.number(j, "positions", "stats.positions");
  const double episodes = r.number(j, "episodes_per_position", "stats.episodes_per_position");
  if (positions < 0 || positions != std::floor(positions))
    r.fail("stats.positions", "expected a count");
  if (episodes < 0 || episodes != std::floor(episodes))
    r.fail("stats.episodes_per_position", "expected a count");
  if (!r.field(j, "seed", "stats.seed").is_number_unsigned())
    r.fail("stats.seed", "expected an unsigned integer");
  s.positions = static_cast<int>(positions);
  s.episodes_per_position = static_cast<int>(episodes);
  s.seed = r.field(j, "seed", "stats.seed").get<uint64_t>();
  s.svm_test_error = r.number(j, "svm_test_error", "stats.svm_test_error");
  s.svm_training_error = r.number(j, "svm_training_error", "stats.svm_training_error");
  s.energy_kept = r.number(j, "energy_kept", "stats.energy_kept");
  s.eigenvalues =
      r.numbers(r.field(j, "eigenvalues", "stats.eigenvalues"), "stats.eigenvalues", -1);
  s.mode_correlation = r.numbers(r.field(j, "mode_correlation", "stats.mode_correlation"),
                                 "stats.mode_correlation", -1);
  const json& notes = r.field(j, "notes", "stats.notes");
  if (!notes.is_array()) r.fail("stats.notes", "expected an array of strings");
  for (size_t i = 0; i < notes.size(); ++i) {
    if (!notes[i].is_string())
      r.fail("stats.notes[" + std::to_string(i) + "]", "expected a string");
    s.notes.push_back(notes[i].get<std::string>());
  }
  return s;
}

}  // namespace

std::string gsm_json(const Gsm& g) {
  json modes = json::array();
  for (Eigen::Index c = 0; c < g.modes.cols(); ++c) modes.push_back(column_json(g.modes, c));
  json weights = json::array();
  for (Eigen::Index r = 0; r < g.weights.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < g.weights.cols(); ++c) row.push_back(g.weights(r, c));
    weights.push_back(row);
  }
  const TableGeometry& t = g.training_table;
  const LearningStats& s = g.stats;
  json doc = {
      {"format", kFormat},
      {"version", g.version},
      {"robot", g.robot},
      {"arm", arm_name(g.arm)},
      {"table_height", g.table_height},
      {"training_table",
       {{"name", t.name},
        {"centre", pair_json(t.centre)},
        {"yaw", t.yaw},
        {"length", t.length},
        {"width", t.width},
        {"height", t.height}}},
      {"mean", vector_json(g.mean)},
      {"modes", modes},
      {"weights", weights},
      {"t_min", pair_json(g.t_min)},
      {"t_max", pair_json(g.t_max)},
      {"stats",
       {{"world", s.world},
        {"position_set", s.position_set},
        {"positions", s.positions},
        {"episodes_per_position", s.episodes_per_position},
        {"seed", s.seed},
        {"svm_test_error", s.svm_test_error},
        {"svm_training_error", s.svm_training_error},
        {"energy_kept", s.energy_kept},
        {"eigenvalues", s.eigenvalues},
        {"mode_correlation", s.mode_correlation},
        {"notes", s.notes}}},
  };
  if (g.has_fixed_offset) {
    doc["fixed_offset"] = {{"offset", pair_json(g.fixed_offset)},
                           {"success_rate", g.fixed_offset_success_rate}};
  }
  return doc.dump(1) + "\n";
}

Gsm parse_gsm(std::string_view text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const bool at_end =
        e.byte >= text.size() || std::string(e.what()).find("end of input") != std::string::npos;
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
      throw GsmError(source + ": not a GSM file: it is empty");
    throw GsmError(source +
                   (at_end ? ": truncated GSM file: the JSON ends early (byte "
                           : ": corrupt GSM file: not valid JSON at byte ") +
                   std::to_string(e.byte) + (at_end ? ")" : ""));
  }
  const Reader r(source);
  if (!doc.is_object()) throw GsmError(source + ": not a GSM file: expected a JSON object");
  const auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || *format != kFormat)
    throw GsmError(source + ": not a GSM file: 'format' is not \"" + kFormat + "\"");
  const json& version = r.field(doc, "version", "version");
  if (!version.is_number_integer()) r.fail("version", "expected an integer");
  if (version.get<long>() != kGsmVersion)
    throw GsmError(source + ": GSM version " + std::to_string(version.get<long>()) +
                   ", this build reads version " + std::to_string(kGsmVersion));
  Gsm g;
  g.version = kGsmVersion;
  g.robot = r.string(doc, "robot", "robot");
  g.arm = r.arm(doc, "arm", "arm");
  g.table_height = r.number(doc, "table_height", "table_height");
  g.training_table =
      read_table(r, r.object(doc, "training_table", "training_table"), "training_table");
  const std::vector<double> mean =
      r.numbers(r.field(doc, "mean", "mean"), "mean", 2 * kBoundaryPoints);
  g.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), 2 * kBoundaryPoints);

  const json& modes = r.field(doc, "modes", "modes");
  if (!modes.is_array()) r.fail("modes", "expected an array of modes (40 numbers each)");
  const auto k = static_cast<Eigen::Index>(modes.size());
  g.modes.resize(2 * kBoundaryPoints, k);
  for (Eigen::Index c = 0; c < k; ++c) {
    const std::vector<double> m =
        r.numbers(modes[c], "modes[" + std::to_string(c) + "]", 2 * kBoundaryPoints);
    g.modes.col(c) = Eigen::Map<const Eigen::VectorXd>(m.data(), 2 * kBoundaryPoints);
  }
  const json& weights = r.field(doc, "weights", "weights");
  if (!weights.is_array() || weights.size() != 3)
    r.fail("weights", "expected 3 rows (for 1, tx, ty) of " + std::to_string(k) + " numbers");
  g.weights.resize(3, k);
  for (int row = 0; row < 3; ++row) {
    const std::vector<double> w =
        r.numbers(weights[row], "weights[" + std::to_string(row) + "]", k);
    for (Eigen::Index c = 0; c < k; ++c) g.weights(row, c) = w[c];
  }
  g.t_min = r.pair(doc, "t_min", "t_min");
  g.t_max = r.pair(doc, "t_max", "t_max");
  if ((g.t_min.array() > g.t_max.array()).any()) r.fail("t_min", "exceeds t_max");
  if (doc.contains("fixed_offset")) {
    const json& f = r.object(doc, "fixed_offset", "fixed_offset");
    g.has_fixed_offset = true;
    g.fixed_offset = r.pair(f, "offset", "fixed_offset.offset");
    g.fixed_offset_success_rate = r.number(f, "success_rate", "fixed_offset.success_rate");
    if (!(g.fixed_offset_success_rate >= 0 && g.fixed_offset_success_rate <= 1))
      r.fail("fixed_offset.success_rate", "expected a rate from 0 to 1");
  }
  g.stats = read_stats(r, r.object(doc, "stats", "stats"));
  return g;
}

Gsm read_gsm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GsmError(path + ": cannot open GSM file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw GsmError(path + ": cannot read GSM file");
  return parse_gsm(text.str(), path);
}

void write_gsm(const Gsm& gsm, const std::string& path) {
  check_writable(gsm, path);
  try {
    write_file_atomically(path, gsm_json(gsm));
  } catch (const std::runtime_error& e) {
    throw GsmError(e.what());
  }
}

}  // namespace arplan::learning
