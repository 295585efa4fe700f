#include "learning/arplace_lisp.hpp"

#include <sys/stat.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <random>

#include "learning/arplace_prolog.hpp"
#include "runtime/eval.hpp"
#include "runtime/printer.hpp"

namespace arplan::learning {

extern const char* const kArplaceLispSource;  // learning/arplace.lisp, embedded by CMake

namespace {

// A map as Lisp sees it: the grid, the arm it is for (none for a product) and its own random
// source for arplace-sample, seeded from the query, so the same plan samples the same poses.
struct MapObject {
  ProbabilityMap map;
  std::optional<Arm> arm;
  std::vector<std::string> warnings;
  std::mt19937_64 rng;
};

const ForeignClass kMapClass{"arplace", [](void*, Marker&) {},
                             [](void* data) { delete static_cast<MapObject*>(data); }};

[[noreturn]] void bad(Ctx& cx, const char* who, Value datum, const std::string& expected) {
  simple_error(cx, std::string(who) + ": " + print_to_string(cx, datum) + " is not " + expected);
}

MapObject& map_of(Ctx& cx, Value v, const char* who) {
  if (!v.is(Type::Foreign) || v.as<Foreign>()->cls != &kMapClass) bad(cx, who, v, "an ARPLACE map");
  return *static_cast<MapObject*>(v.as<Foreign>()->data);
}

// The grid lives outside the heap, so the collector is told of it: uncounted, maps tens of KB
// each would pile up between collections that their few heap bytes do not bring on.
Value wrap(Ctx& cx, MapObject* m) {
  cx.rt.heap().note_external(sizeof(MapObject) + m->map.cells().size() * sizeof(float));
  return cx.rt.make_foreign(&kMapClass, m);
}

double real(Ctx& cx, Value v, const char* who, const char* what) {
  double x = NAN;
  if (v.is_fixnum()) x = static_cast<double>(v.as_fixnum());
  if (v.is(Type::Float)) x = v.as<Float>()->value;
  if (!std::isfinite(x)) bad(cx, who, v, what);
  return x;
}

// A proper list of `min`..`max` finite numbers.
std::vector<double> reals(Ctx& cx, Value list, size_t min, size_t max, const char* who,
                          const char* what) {
  std::vector<double> out;
  Value p = list;
  for (; p.is_cons() && out.size() < max; p = cdr(p)) {
    Value x = car(p);
    if (!x.is_fixnum() && !x.is(Type::Float)) bad(cx, who, list, what);
    out.push_back(real(cx, x, who, what));
  }
  if (!p.is_nil() || out.size() < min) bad(cx, who, list, what);
  return out;
}

// The value after :key in a property list, or nil.
Value getf(Value plist, std::string_view key) {
  for (Value p = plist; p.is_cons() && cdr(p).is_cons(); p = cdr(cdr(p)))
    if (car(p).is(Type::Symbol) && symbol_name(car(p)) == key) return car(cdr(p));
  return Value::nil();
}

Value floats(Ctx& cx, std::initializer_list<double> xs) {
  StackMark mark(cx);
  Value& list = cx.push(Value::nil());
  for (auto it = std::rbegin(xs); it != std::rend(xs); ++it)
    list = cx.rt.cons(cx.rt.make_float(*it), list);
  return list;
}

Value arm_keyword(Ctx& cx, Arm arm) { return cx.rt.keyword(arm_name(arm)); }

std::optional<Arm> arm_from(Ctx& cx, Value v, const char* who) {
  if (v.is_nil()) return std::nullopt;
  if (v.is(Type::Symbol) && symbol_name(v) == "left") return Arm::Left;
  if (v.is(Type::Symbol) && symbol_name(v) == "right") return Arm::Right;
  bad(cx, who, v, "an arm: :left, :right, or nil for the better one");
}

ObjectBelief belief_from(Ctx& cx, Value position, Value covariance, const char* who) {
  ObjectBelief b;
  const std::vector<double> p = reals(cx, position, 2, 3, who, "a position (x y) or (x y z)");
  b.mean = {p[0], p[1]};
  if (!covariance.is_nil())
    b.covariance = covariance_from_list(cx, covariance, who, "an object covariance (xx xy yy)");
  return b;
}

// GSM files by path, read again only when the file changes. Shared, so that a query still
// answering (a Prolog predicate's lazy answers) keeps the model it started with; locked, so
// that interpreters on several threads (rpl experiment two-cups) can share it.
std::shared_ptr<const Gsm> gsm_file(Ctx& cx, const std::string& path, Arm arm, const char* who) {
  struct Cached {
    timespec modified{};
    std::shared_ptr<const Gsm> gsm;
  };
  static std::map<std::string, Cached> cache;
  static std::mutex cache_lock;
  // Only the shipped models, compiled in, are open to sandboxed code.
  if (cx.rt.sandboxed) refuse_file_access(cx, who);
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    simple_error(cx, std::string(who) + ": " + path + ": no such GSM file");
  std::shared_ptr<const Gsm> gsm;
  {
    const std::lock_guard<std::mutex> hold(cache_lock);
    Cached& c = cache[path];
    if (c.gsm && c.modified.tv_sec == st.st_mtim.tv_sec &&
        c.modified.tv_nsec == st.st_mtim.tv_nsec) {
      gsm = c.gsm;
    }
  }
  if (!gsm) {
    // Read outside the lock: a bad file raises a Lisp error, which must not leave it held.
    gsm = with_lisp_errors(cx, who, [&] { return std::make_shared<const Gsm>(read_gsm(path)); });
    const std::lock_guard<std::mutex> hold(cache_lock);
    cache[path] = {st.st_mtim, gsm};
  }
  if (gsm->arm != arm)
    simple_error(cx, std::string(who) + ": " + path + " is a GSM for the " + arm_name(gsm->arm) +
                         " arm, given for the " + arm_name(arm) + " arm");
  return gsm;
}

// (%arplace POSITION COVARIANCE ARM OPTIONS): the map for one object.
Value arplace_native(Ctx& cx, const Value* a, int) {
  const char* who = "arplace";
  const ObjectBelief belief = belief_from(cx, a[0], a[1], who);
  const std::optional<Arm> arm = arm_from(cx, a[2], who);
  const PlaceQuery query = place_query_from_options(cx, a[3], who);
  auto* m = new MapObject;
  std::unique_ptr<MapObject> owned(m);
  Arplace place = with_lisp_errors(cx, who, [&] { return object_place(query, belief, arm); });
  m->map = std::move(place.map);
  m->arm = place.arm;
  m->warnings = std::move(place.warnings);
  m->rng.seed(query.seed);
  return wrap(cx, owned.release());
}

// (%arplace-joint ((POSITION COVARIANCE) ...) OPTIONS): (MAP ARM ...), an arm per object.
Value arplace_joint(Ctx& cx, const Value* a, int) {
  const char* who = "arplace-joint";
  std::vector<ObjectBelief> beliefs;
  for (Value p = a[0]; p.is_cons(); p = cdr(p)) {
    Value entry = car(p);
    if (!entry.is_cons() || !cdr(entry).is_cons())
      bad(cx, who, entry, "an object belief (position covariance)");
    beliefs.push_back(belief_from(cx, car(entry), car(cdr(entry)), who));
  }
  if (beliefs.empty()) bad(cx, who, a[0], "a non-empty list of object beliefs");
  const PlaceQuery query = place_query_from_options(cx, a[1], who);
  JointPlaceResult joint = with_lisp_errors(cx, who, [&] { return joint_place(query, beliefs); });
  auto owned = std::make_unique<MapObject>();
  owned->map = std::move(joint.place.map);
  owned->warnings = std::move(joint.warnings);
  owned->rng.seed(query.seed);
  StackMark mark(cx);
  Value& arms = cx.push(Value::nil());
  for (auto it = joint.place.arms.rbegin(); it != joint.place.arms.rend(); ++it)
    arms = cx.rt.cons(arm_keyword(cx, *it), arms);
  Value map = wrap(cx, owned.release());
  return cx.rt.cons(map, arms);
}

Value arplace_merge(Ctx& cx, const Value* a, int n) {
  const char* who = "arplace-merge";
  std::vector<const ProbabilityMap*> maps;
  for (int i = 0; i < n; ++i) maps.push_back(&map_of(cx, a[i], who).map);
  auto owned = std::make_unique<MapObject>();
  owned->map = with_lisp_errors(cx, who, [&] { return product(maps); });
  owned->rng = map_of(cx, a[0], who).rng;
  return wrap(cx, owned.release());
}

// (%arplace-best MAP): ((x y theta) probability).
Value arplace_best(Ctx& cx, const Value* a, int) {
  const MapObject& m = map_of(cx, a[0], "arplace-best");
  const MapCell best = m.map.argmax();
  StackMark mark(cx);
  Value& pose = cx.push(floats(cx, {rounded_coordinate(best.position.x()),
                                    rounded_coordinate(best.position.y()), m.map.heading}));
  return cx.rt.list({pose, cx.rt.make_float(decimal_probability(best.probability))});
}

Value arplace_sample(Ctx& cx, const Value* a, int) {
  const char* who = "arplace-sample";
  MapObject& m = map_of(cx, a[0], who);
  const Eigen::Vector2d p = with_lisp_errors(cx, who, [&] { return m.map.sample(m.rng); });
  return floats(cx, {rounded_coordinate(p.x()), rounded_coordinate(p.y()), m.map.heading});
}

Value arplace_probability(Ctx& cx, const Value* a, int) {
  const char* who = "arplace-probability";
  const MapObject& m = map_of(cx, a[0], who);
  const Eigen::Vector2d p(real(cx, a[1], who, "a coordinate x (a finite number)"),
                          real(cx, a[2], who, "a coordinate y (a finite number)"));
  return cx.rt.make_float(decimal_probability(static_cast<float>(m.map.probability(p))));
}

Value arplace_arm(Ctx& cx, const Value* a, int) {
  const MapObject& m = map_of(cx, a[0], "arplace-arm");
  return m.arm ? arm_keyword(cx, *m.arm) : Value::nil();
}

Value arplace_warnings(Ctx& cx, const Value* a, int) {
  const MapObject& m = map_of(cx, a[0], "arplace-warnings");
  StackMark mark(cx);
  Value& list = cx.push(Value::nil());
  for (auto it = m.warnings.rbegin(); it != m.warnings.rend(); ++it)
    list = cx.rt.cons(cx.rt.make_string(*it), list);
  return list;
}

Value arplace_p(Ctx& cx, const Value* a, int) {
  const bool is_map = a[0].is(Type::Foreign) && a[0].as<Foreign>()->cls == &kMapClass;
  return is_map ? Value::object(cx.rt.sym.t) : Value::nil();
}

}  // namespace

Eigen::Matrix2d covariance_from_list(Ctx& cx, Value list, const char* who, const char* what) {
  const std::vector<double> c = reals(cx, list, 3, 3, who, what);
  Eigen::Matrix2d m;
  m << c[0], c[1], c[1], c[2];
  // Positive semi-definite: both diagonal terms and the determinant non-negative (a little
  // rounding allowed, as printed covariances carry).
  const double tolerance = 1e-12 * std::max(1.0, std::abs(c[0]) + std::abs(c[2]));
  if (c[0] < -tolerance || c[2] < -tolerance || c[0] * c[2] - c[1] * c[1] < -tolerance)
    bad(cx, who, list, std::string(what) + " that is positive semi-definite");
  return m;
}

std::vector<TableGeometry> tables_from_planes(Ctx& cx, Value planes, const char* who) {
  std::vector<TableGeometry> tables;
  for (Value p = planes; p.is_cons(); p = cdr(p)) {
    Value plane = car(p);
    const char* what =
        "a supporting plane (:name n :centre (x y) :yaw r :length l :width w :height h)";
    TableGeometry t;
    Value name = getf(plane, "name");
    if (!name.is(Type::Symbol) && !name.is(Type::String)) bad(cx, who, plane, what);
    t.name = name.is(Type::String) ? name.as<String>()->data : std::string(symbol_name(name));
    // A faulty field is reported with its whole plane, so the plane can be found.
    auto field = [&](const char* key) {
      Value v = getf(plane, key);
      if (!v.is_fixnum() && !v.is(Type::Float)) bad(cx, who, plane, what);
      return real(cx, v, who, what);
    };
    Value centre = getf(plane, "centre");
    if (!centre.is_cons() || !cdr(centre).is_cons() || !cdr(cdr(centre)).is_nil())
      bad(cx, who, plane, what);
    const std::vector<double> xy = reals(cx, centre, 2, 2, who, what);
    t.centre = {xy[0], xy[1]};
    t.yaw = field("yaw");
    t.length = field("length");
    t.width = field("width");
    t.height = field("height");
    if (t.length <= 0 || t.width <= 0) bad(cx, who, plane, what);
    tables.push_back(std::move(t));
  }
  if (!planes.is_nil() && !planes.is_cons()) bad(cx, who, planes, "a list of supporting planes");
  return tables;
}

PlaceQuery place_query_from_options(Ctx& cx, Value options, const char* who) {
  PlaceQuery q;
  q.tables = tables_from_planes(cx, getf(options, "planes"), who);
  Value robot = getf(options, "robot-covariance");
  if (!robot.is_nil())
    q.robot = RobotPoseDistribution::gaussian(
        covariance_from_list(cx, robot, who, "a robot pose covariance (xx xy yy)"));
  Value models = getf(options, "models");
  for (Arm arm : {Arm::Left, Arm::Right}) {
    Value path = getf(models, arm_name(arm));
    if (path.is_nil()) continue;
    if (!path.is(Type::String)) bad(cx, who, path, "a GSM file name (a string)");
    std::shared_ptr<const Gsm> gsm = gsm_file(cx, path.as<String>()->data, arm, who);
    (arm == Arm::Left ? q.models.left : q.models.right) = gsm.get();
    q.keep_alive.push_back(std::move(gsm));
  }
  Value samples = getf(options, "samples");
  if (!samples.is_fixnum() || samples.as_fixnum() < 1 || samples.as_fixnum() > 1'000'000)
    bad(cx, who, samples, "a number of samples from 1 to 1000000 (*arplace-samples*)");
  q.samples = static_cast<int>(samples.as_fixnum());
  Value seed = getf(options, "seed");
  if (!seed.is_fixnum() || seed.as_fixnum() < 0) bad(cx, who, seed, "a seed, a whole number >= 0");
  q.seed = static_cast<uint64_t>(seed.as_fixnum());
  q.allow_extrapolation = !getf(options, "extrapolate").is_nil();
  return q;
}

void install_arplace_lisp(Runtime& rt) {
  rt.define_native("%arplace", arplace_native, 4,
                   "(%arplace POSITION COVARIANCE ARM OPTIONS): behind arplace.");
  rt.define_native("%arplace-joint", arplace_joint, 2,
                   "(%arplace-joint ((POSITION COVARIANCE) ...) OPTIONS): behind arplace-joint.");
  rt.define_native("arplace-merge", arplace_merge, Arity::at_least(1),
                   "(arplace-merge MAP ...): the cell-by-cell product of ARPLACE maps, over the "
                   "cells they share.");
  rt.define_native("%arplace-best", arplace_best, 1, "(%arplace-best MAP): behind arplace-best.");
  rt.define_native("arplace-sample", arplace_sample, 1,
                   "(arplace-sample MAP): a pose (x y theta) drawn in proportion to probability.");
  rt.define_native("arplace-probability", arplace_probability, 3,
                   "(arplace-probability MAP X Y): the probability of success standing at (X Y).");
  rt.define_native("arplace-arm", arplace_arm, 1,
                   "(arplace-arm MAP): the arm MAP is for, :left or :right; nil for a product.");
  rt.define_native("arplace-warnings", arplace_warnings, 1,
                   "(arplace-warnings MAP): what the computation warned of (extrapolation).");
  rt.define_native("arplace-p", arplace_p, 1, "True when the argument is an ARPLACE map.");
  install_arplace_prolog(rt);
  rt.defer_library("the ARPLACE bindings", [](Ctx& cx) {
    eval_library_source(cx, kArplaceLispSource, "learning/arplace.lisp");
  });
}

}  // namespace arplan::learning
