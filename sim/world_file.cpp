// Conversion of world-file data into a WorldSpec. Each object's source position is kept until
// validation has run, so a geometric fault (a cup off its table) is reported at the cup's line.
#include "sim/world_file.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/world_reader.hpp"

namespace arplan::sim {

WorldFileError::WorldFileError(const std::string& f, int l, int c, const std::string& m)
    : std::runtime_error(l > 0 ? f + ":" + std::to_string(l) + ":" + std::to_string(c) + ": " + m
                               : f + ": " + m),
      file(f),
      message(m),
      line(l),
      col(c) {}

namespace {

class Converter {
 public:
  explicit Converter(const std::string& file) : file_(file) {}

  WorldSpec convert(const std::vector<Datum>& forms) {
    const Datum* world = nullptr;
    for (const Datum& f : forms) {
      if (!f.is_list() || f.items.empty() || !f.items[0].is_symbol("world")) {
        fail(f, "expected a (world NAME ...) form");
      }
      if (world) fail(f, "a world file holds one (world ...) form");
      world = &f;
    }
    if (!world) throw WorldFileError(file_, 1, 1, "expected a (world NAME ...) form");
    WorldSpec w;
    const auto& items = world->items;
    if (items.size() < 2 || !items[1].is_symbol()) fail(*world, "the world needs a name");
    w.name = items[1].text;
    bool have_room = false;
    for (size_t i = 2; i < items.size(); ++i) {
      const Datum& c = items[i];
      if (!c.is_list() || c.items.empty() || !c.items[0].is_symbol()) {
        fail(c, "expected a clause such as (table NAME ...)");
      }
      const std::string& head = c.items[0].text;
      if (head == "room") {
        room(c, w.room);
        have_room = true;
      } else if (head == "table") {
        table(c, w);
      } else if (head == "cup") {
        cup(c, w);
      } else if (head == "obstacle") {
        obstacle(c, w);
      } else if (head == "cup-positions") {
        positions(c, w);
      } else if (head == "robot") {
        w.robot_start = pose(require(options(c, 1), c, ":pose"));
        where_["robot"] = &c;
      } else {
        fail(c.items[0], "unknown clause '" + head +
                             "': expected room, table, cup, obstacle, cup-positions or robot");
      }
    }
    if (!have_room) fail(*world, "the world needs a (room ...) clause");
    const std::vector<WorldFault> faults = validate(w);
    if (!faults.empty()) {
      const WorldFault& f = faults.front();
      auto at = where_.find(f.object);
      fail(at != where_.end() ? *at->second : *world, f.message);
    }
    return w;
  }

 private:
  using Options = std::map<std::string, const Datum*>;

  [[noreturn]] void fail(const Datum& d, const std::string& message) const {
    throw WorldFileError(file_, d.line, d.col, message);
  }

  // The :keyword value pairs of a clause from item `first` on.
  Options options(const Datum& clause, size_t first) const {
    Options o;
    const auto& it = clause.items;
    for (size_t i = first; i < it.size(); i += 2) {
      if (!it[i].is_keyword()) fail(it[i], "expected a :keyword");
      if (i + 1 >= it.size()) fail(it[i], "the option " + it[i].text + " has no value");
      if (!o.emplace(it[i].text, &it[i + 1]).second) fail(it[i], it[i].text + " given twice");
    }
    return o;
  }

  const Datum& require(const Options& o, const Datum& clause, const std::string& key) const {
    auto it = o.find(key);
    if (it == o.end()) fail(clause, "missing " + key);
    return *it->second;
  }

  double number(const Datum& d) const {
    if (!d.is_number()) fail(d, std::string("expected a number, found ") + datum_kind_name(d.kind));
    if (!std::isfinite(d.number)) fail(d, "expected a finite number");
    return d.number;
  }

  double number_or(const Options& o, const std::string& key, double fallback) const {
    auto it = o.find(key);
    return it == o.end() ? fallback : number(*it->second);
  }

  std::vector<double> numbers(const Datum& d, size_t n, const char* what) const {
    if (!d.is_list() || d.items.size() != n) fail(d, std::string("expected ") + what);
    std::vector<double> v;
    for (const Datum& x : d.items) v.push_back(number(x));
    return v;
  }

  Vec2 point(const Datum& d) const {
    const auto v = numbers(d, 2, "a point (x y)");
    return {v[0], v[1]};
  }
  Pose2 pose(const Datum& d) const {
    const auto v = numbers(d, 3, "a pose (x y theta)");
    return {v[0], v[1], v[2]};
  }
  Vec3 size(const Datum& d) const {
    const auto v = numbers(d, 3, "a size (x y z)");
    return {v[0], v[1], v[2]};
  }

  std::string name(const Datum& clause) {
    if (clause.items.size() < 2 || !clause.items[1].is_symbol() || clause.items[1].is_keyword()) {
      fail(clause, "expected a name after '" + clause.items[0].text + "'");
    }
    const std::string& n = clause.items[1].text;
    if (where_.count(n)) fail(clause.items[1], "the name '" + n + "' is used twice");
    where_[n] = &clause;
    return n;
  }

  void room(const Datum& c, Room& r) const {
    const Options o = options(c, 1);
    r.min = point(require(o, c, ":min"));
    r.max = point(require(o, c, ":max"));
    r.wall_thickness = number_or(o, ":wall-thickness", r.wall_thickness);
    r.wall_height = number_or(o, ":wall-height", r.wall_height);
  }

  void table(const Datum& c, WorldSpec& w) {
    Table t;
    t.name = name(c);
    const Options o = options(c, 2);
    t.pose = pose(require(o, c, ":pose"));
    const Vec3 s = size(require(o, c, ":size"));
    t.length = s.x;
    t.width = s.y;
    t.height = s.z;
    w.tables.push_back(t);
  }

  void cup(const Datum& c, WorldSpec& w) {
    Cup cp;
    cp.name = name(c);
    const Options o = options(c, 2);
    const Datum& on = require(o, c, ":on");
    if (!on.is_symbol()) fail(on, "expected the name of a table");
    cp.on = on.text;
    cp.position = point(require(o, c, ":at"));
    cp.radius = number_or(o, ":radius", cp.radius);
    cp.height = number_or(o, ":height", cp.height);
    w.cups.push_back(cp);
  }

  void obstacle(const Datum& c, WorldSpec& w) {
    Obstacle ob;
    ob.name = name(c);
    const Options o = options(c, 2);
    if (auto k = o.find(":kind"); k != o.end()) {
      if (k->second->is_symbol("box")) {
        ob.kind = ObstacleKind::Box;
      } else if (k->second->is_symbol("chair")) {
        ob.kind = ObstacleKind::Chair;
      } else {
        fail(*k->second, "expected :kind box or :kind chair");
      }
    }
    ob.pose = pose(require(o, c, ":pose"));
    ob.size = size(require(o, c, ":size"));
    w.obstacles.push_back(ob);
  }

  void positions(const Datum& c, WorldSpec& w) {
    CupPositionSet s;
    s.name = name(c);
    size_t i = 2;
    if (i + 1 < c.items.size() && c.items[i].is_symbol(":on")) {
      if (!c.items[i + 1].is_symbol()) fail(c.items[i + 1], "expected the name of a table");
      s.on = c.items[i + 1].text;
      i += 2;
    } else {
      fail(c, "expected :on TABLE after the name");
    }
    for (; i < c.items.size(); ++i) s.positions.push_back(point(c.items[i]));
    w.cup_position_sets.push_back(s);
  }

  std::string file_;
  std::map<std::string, const Datum*> where_;
};

}  // namespace

WorldSpec world_from_datums(const std::vector<Datum>& forms, const std::string& file) {
  return Converter(file).convert(forms);
}

WorldSpec load_world_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WorldFileError(path, 0, 0, "cannot open the world file");
  std::stringstream text;
  text << in.rdbuf();
  return world_from_datums(read_datums(text.str(), path), path);
}

}  // namespace arplan::sim
