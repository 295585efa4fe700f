#include "learning/experience.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "learning/atomic_file.hpp"

namespace arplan::learning {

int ExperienceSet::positions() const {
  int n = 0;
  for (const Episode& e : episodes) n = std::max(n, e.position + 1);
  return n;
}

std::string experience_csv(const ExperienceSet& set) {
  std::string out = "# rpl learn experience set\n";
  out += "# world " + set.world + "\n";
  out += std::string("# arm ") + arm_name(set.arm) + "\n";
  out += "# seed " + std::to_string(set.seed) + "\n";
  out += kExperienceColumns;
  out += '\n';
  // Shortest round-trip numbers, so a model re-learned from the file is the one learned.
  auto number = [&out](double v) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    out.append(text, end);
    out += ',';
  };
  for (const Episode& e : set.episodes) {
    out += std::to_string(e.position);
    out += ',';
    for (const Eigen::Vector2d* p : {&e.cup_world, &e.robot_world, &e.cup_edge, &e.robot_edge}) {
      number(p->x());
      number(p->y());
    }
    out += e.success ? "1\n" : "0\n";
  }
  return out;
}

namespace {

constexpr int kFields = 10;
constexpr const char* kFieldNames[kFields] = {
    "position",   "cup_x",      "cup_y",        "robot_x",      "robot_y",
    "cup_edge_x", "cup_edge_y", "robot_edge_x", "robot_edge_y", "success"};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

struct LineParser {
  const std::string& source;
  int line;

  [[noreturn]] void fail(const std::string& what) const {
    throw ExperienceError(source + ":" + std::to_string(line) + ": " + what);
  }
  double number(std::string_view text, int field) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
      fail(std::string("expected a finite number for ") + kFieldNames[field] + ", found '" +
           std::string(text) + "'");
    }
    return v;
  }
  long integer(std::string_view text, int field, long max) const {
    long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < 0 || v > max) {
      fail(std::string("expected an integer from 0 to ") + std::to_string(max) + " for " +
           kFieldNames[field] + ", found '" + std::string(text) + "'");
    }
    return v;
  }
};

void read_metadata(std::string_view line, ExperienceSet& set, const LineParser& p) {
  line.remove_prefix(1);
  while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
  const size_t space = line.find(' ');
  const std::string_view key = line.substr(0, space);
  const std::string_view value = space == std::string_view::npos ? "" : line.substr(space + 1);
  if (key == "world") {
    set.world = std::string(value);
  } else if (key == "arm") {
    if (value == "left") {
      set.arm = Arm::Left;
    } else if (value == "right") {
      set.arm = Arm::Right;
    } else {
      p.fail("expected the arm to be left or right, found '" + std::string(value) + "'");
    }
  } else if (key == "seed") {
    uint64_t seed = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
    if (ec != std::errc() || end != value.data() + value.size()) {
      p.fail("expected the seed to be a non-negative integer, found '" + std::string(value) + "'");
    }
    set.seed = seed;
  }
}

}  // namespace

ExperienceSet parse_experience_csv(const std::string& text, const std::string& source) {
  ExperienceSet set;
  std::istringstream in(text);
  std::string raw;
  bool columns_seen = false;
  for (int line = 1; std::getline(in, raw); ++line) {
    std::string_view l = raw;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const LineParser p{source, line};
    if (l.empty()) continue;
    if (l.front() == '#') {
      if (!columns_seen) read_metadata(l, set, p);
      continue;
    }
    if (!columns_seen) {
      if (l != kExperienceColumns) {
        p.fail(std::string("expected the column line '") + kExperienceColumns + "'");
      }
      columns_seen = true;
      continue;
    }
    const std::vector<std::string_view> f = split(l);
    if (f.size() != kFields) {
      p.fail("expected " + std::to_string(kFields) + " comma-separated fields, found " +
             std::to_string(f.size()));
    }
    Episode e;
    e.position = static_cast<int>(p.integer(f[0], 0, 100'000));
    e.cup_world = {p.number(f[1], 1), p.number(f[2], 2)};
    e.robot_world = {p.number(f[3], 3), p.number(f[4], 4)};
    e.cup_edge = {p.number(f[5], 5), p.number(f[6], 6)};
    e.robot_edge = {p.number(f[7], 7), p.number(f[8], 8)};
    e.success = p.integer(f[9], 9, 1) == 1;
    set.episodes.push_back(e);
  }
  if (!columns_seen) {
    throw ExperienceError(source + ":1: expected the column line '" +
                          std::string(kExperienceColumns) + "'");
  }
  return set;
}

ExperienceSet read_experience(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ExperienceError(path + ": cannot open the experience set");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_experience_csv(text.str(), path);
}

void write_experience(const ExperienceSet& set, const std::string& path) {
  try {
    write_file_atomically(path, experience_csv(set));
  } catch (const std::runtime_error& e) {
    throw ExperienceError(std::string(e.what()) + " (the experience set)");
  }
}

}  // namespace arplan::learning
