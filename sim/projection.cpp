#include "sim/projection.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "plans/plan_runtime.hpp"
#include "runtime/errors.hpp"
#include "runtime/fiber.hpp"
#include "sim/interruption.hpp"
#include "sim/manipulation.hpp"
#include "sim/navigation.hpp"
#include "sim/perception.hpp"
#include "sim/sim_world.hpp"

namespace arplan::sim {

namespace {

struct Projection {
  WorldSpec spec;
  uint64_t seed;
  std::unique_ptr<SimWorld> world;
};

const ForeignClass kProjectionClass{"projection", [](void*, Marker&) {},
                                    [](void* data) { delete static_cast<Projection*>(data); }};

constexpr const char* kProjectionSymbol = "%projection";

Projection& projection_of(Ctx& cx) {
  Value v = cx.rt.intern(kProjectionSymbol)->value;
  if (!v.is(Type::Foreign) || v.as<Foreign>()->cls != &kProjectionClass)
    simple_error(cx, "no projection world is installed");
  return *static_cast<Projection*>(v.as<Foreign>()->data);
}

Value call(Ctx& cx, const char* function, std::initializer_list<Value> args) {
  return cx.call(Value::object(cx.rt.intern(function)), args);
}

Value prop(Ctx& cx, Value designator, const char* key) {
  return call(cx, "desig-prop-value", {designator, Value::object(cx.rt.intern(key))});
}

double number(Ctx& cx, Value v, const char* what) {
  if (v.is_fixnum()) return static_cast<double>(v.as_fixnum());
  if (v.is(Type::Float) && std::isfinite(v.as<Float>()->value)) return v.as<Float>()->value;
  type_error(cx, v, what);
}

std::vector<double> numbers(Ctx& cx, Value list, size_t min, size_t max, const char* what) {
  std::vector<double> out;
  Value p = list;
  for (; p.is_cons() && out.size() < max; p = cdr(p)) out.push_back(number(cx, car(p), what));
  if (!p.is_nil() || out.size() < min) type_error(cx, list, what);
  return out;
}

Value number_list(Runtime& rt, std::initializer_list<double> xs) {
  Value list = Value::nil();
  for (auto it = std::rbegin(xs); it != std::rend(xs); ++it)
    list = rt.cons(rt.make_float(*it), list);
  return list;
}

Arm arm_of(Ctx& cx, Value action) {
  Value a = prop(cx, action, "arm");
  const std::string_view name = symbol_name(a);
  if (a.is(Type::Symbol) && name == "left") return Arm::Left;
  if (a.is(Type::Symbol) && name == "right") return Arm::Right;
  type_error(cx, a, "an arm, :left or :right");
}

// Signals a plan failure of `type` carrying the sim's reason.
[[noreturn]] void fail(Ctx& cx, const char* type, Reason reason, const std::string& message) {
  Runtime& rt = cx.rt;
  call(cx, "fail",
       {Value::object(rt.intern(type)), rt.keyword("reason"),
        Value::object(rt.intern(reason_name(reason))), rt.keyword("format-control"),
        rt.make_string(message), rt.keyword("format-arguments"), Value::nil()});
  simple_error(cx, message);  // fail never returns
}

// A grasp's position is the object's truth, which only a projection knows; its trace says so
// by the key, so a trace without it (an older one, a real robot's) has no truth to misread.
void record_world_event(Ctx& cx, const SimEvent& e) {
  const bool grasp = e.kind == EventKind::GraspSucceeded || e.kind == EventKind::GraspFailed;
  plans::PlanRuntime::of(cx.rt).record(
      cx, "world",
      {{"event", event_kind_name(e.kind)},
       {"subject", e.subject},
       {"other", e.other},
       {"reason", e.reason == Reason::None ? "" : reason_name(e.reason)},
       {"pose", std::vector<double>{e.pose.x, e.pose.y, e.pose.theta}},
       {grasp ? "truth" : "position",
        std::vector<double>{e.position.x, e.position.y, e.position.z}},
       {"covariance", std::vector<double>{e.covariance[0], e.covariance[1], e.covariance[2]}}});
}

// (:pose (x y theta) :covariance (xx xy yy)): what the robot believes about its base pose.
Value belief_plist(Ctx& cx, const PoseBelief& b) {
  Runtime& rt = cx.rt;
  StackMark mark(cx);
  cx.push(number_list(rt, {b.pose.x, b.pose.y, b.pose.theta}));
  cx.push(number_list(rt, {b.covariance[0], b.covariance[1], b.covariance[2]}));
  return rt.list({rt.keyword("pose"), cx.sp[-2], rt.keyword("covariance"), cx.sp[-1]});
}

// Hands the world's belief about the base pose to the plans (*robot-pose* and its covariance).
void tell_robot_pose(Ctx& cx, const PoseBelief& b) {
  Runtime& rt = cx.rt;
  StackMark mark(cx);
  cx.push(number_list(rt, {b.pose.x, b.pose.y, b.pose.theta}));
  cx.push(number_list(rt, {b.covariance[0], b.covariance[1], b.covariance[2]}));
  call(cx, "%set-robot-pose", {cx.sp[-2], cx.sp[-1]});
}

// Brings the world's clock to the plan's, runs `act` on the world, then replays what happened:
// the plan's clock advances to each world event in turn, which enters the trace at its time,
// and then to the end of the action. When the plan evaporates the action on the way, the world
// goes back to where the action had got at that instant, and the robot's belief about its pose
// follows the base (part-way along a path, the belief is where the base got to).
template <typename Act>
void act_in_time(Ctx& cx, Projection& p, const Actor& actor, Act act) {
  SimWorld& w = *p.world;
  const double start = plans::plan_time(cx);
  w.advance(start - w.now());
  ActionRecording recording(w);
  act(w);
  recording.finish();
  const double end = w.now();
  const std::vector<SimEvent> happened = w.take_events();
  auto advance_to = [&](double t) {
    if (t > plans::plan_time(cx)) plans::advance_time(cx, t - plans::plan_time(cx));
  };
  size_t replayed = 0;
  // Evaporation comes as an exception out of a wait; it is handled after the catch block,
  // since nothing may switch fibers inside one.
  std::exception_ptr cut;
  try {
    for (; replayed < happened.size(); ++replayed) {
      advance_to(happened[replayed].time);
      record_world_event(cx, happened[replayed]);
    }
    advance_to(end);
  } catch (...) {
    cut = std::current_exception();
  }
  if (!cut) return;
  recording.cut_short(plans::plan_time(cx),
                      {happened.begin(), happened.begin() + static_cast<long>(replayed)}, actor);
  bool moved = false;
  for (const SimEvent& e : w.take_events()) {
    record_world_event(cx, e);
    moved |= e.kind == EventKind::LocationChanged;
  }
  if (moved) tell_robot_pose(cx, w.robot_belief());
  std::rethrow_exception(cut);
}

Value navigation(Ctx& cx, Value action) {
  Projection& p = projection_of(cx);
  const std::vector<double> g =
      numbers(cx, prop(cx, action, "goal-pose"), 3, 3, "a goal pose (x y theta) of finite numbers");
  NavigationResult r;
  act_in_time(cx, p, {}, [&](SimWorld& w) { r = navigate(w, {g[0], g[1], g[2]}); });
  if (!r.ok())
    fail(cx, "navigation-failure", r.reason,
         std::string("cannot reach (") + std::to_string(g[0]) + " " + std::to_string(g[1]) +
             "): " + reason_name(r.reason) + (r.blocked_by.empty() ? "" : " by " + r.blocked_by));
  return belief_plist(cx, r.belief);
}

// What perception is asked for: the object's name if the designator has one, else its type.
std::string query_of(Ctx& cx, Value object) {
  Value name = prop(cx, object, "name");
  if (name.is_nil()) name = prop(cx, object, "type");
  if (!name.is(Type::Symbol) || name.is_nil())
    type_error(cx, object, "an object designator with a (name N) or a (type T)");
  return std::string(symbol_name(name));
}

Value perception(Ctx& cx, Value action) {
  Projection& p = projection_of(cx);
  const std::string query = query_of(cx, prop(cx, action, "object"));
  PerceptionResult r;
  act_in_time(cx, p, {std::nullopt, query}, [&](SimWorld& w) { r = perceive(w, query); });
  if (!r.ok() || r.detections.empty())
    fail(cx, "perception-failure", r.ok() ? Reason::NotVisible : r.reason,
         "cannot see " + query + ": " + reason_name(r.ok() ? Reason::NotVisible : r.reason));
  const auto nearest =
      std::min_element(r.detections.begin(), r.detections.end(),
                       [](const Detection& a, const Detection& b) { return a.range < b.range; });
  Runtime& rt = cx.rt;
  StackMark mark(cx);
  cx.push(number_list(rt, {nearest->position.x, nearest->position.y, nearest->position.z}));
  cx.push(
      number_list(rt, {nearest->covariance[0], nearest->covariance[1], nearest->covariance[2]}));
  return rt.list({rt.keyword("name"), Value::object(rt.intern(nearest->object)),
                  rt.keyword("position"), cx.sp[-2], rt.keyword("covariance"), cx.sp[-1]});
}

std::string held_by(Projection& p, Arm arm) { return p.world->arm(arm).holding; }

[[noreturn]] void manipulation_failed(Ctx& cx, const char* what, const ManipulationResult& r) {
  fail(cx, "manipulation-failure", r.reason,
       std::string(what) + " failed: " + reason_name(r.reason) +
           (r.collided_with.empty() ? "" : " with " + r.collided_with));
}

Value manipulation(Ctx& cx, Value action) {
  Projection& p = projection_of(cx);
  const std::string_view type = symbol_name(prop(cx, action, "type"));
  const Arm arm = arm_of(cx, action);
  ManipulationResult r;
  if (type == "grasp") {
    Value object = prop(cx, action, "object");
    const std::string name = query_of(cx, object);
    Value data = call(cx, "designator-data", {call(cx, "current-desig", {object})});
    Value position = call(cx, "getf", {data, cx.rt.keyword("position")});
    if (position.is_nil()) simple_error(cx, "grasp: " + name + " has not been perceived");
    const std::vector<double> e = numbers(cx, position, 2, 3, "a position (x y z)");
    act_in_time(cx, p, {arm, name}, [&](SimWorld& w) {
      r = reach_and_grasp(w, arm, name, {e[0], e[1], e.size() > 2 ? e[2] : 0.0});
    });
    if (!r.ok()) manipulation_failed(cx, "grasping", r);
  } else if (type == "lift") {
    act_in_time(cx, p, {arm, held_by(p, arm)}, [&](SimWorld& w) { r = lift(w, arm); });
    if (!r.ok()) manipulation_failed(cx, "lifting", r);
  } else if (type == "put-down") {
    const std::vector<double> at =
        numbers(cx, prop(cx, action, "position"), 2, 3, "a position (x y) on a table");
    act_in_time(cx, p, {arm, held_by(p, arm)}, [&](SimWorld& w) {
      r = put_down(w, arm, {at[0], at[1]});
    });
    if (!r.ok()) manipulation_failed(cx, "putting down", r);
  } else {
    type_error(cx, prop(cx, action, "type"), "a manipulation action type: grasp, lift or put-down");
  }
  return Value::object(cx.rt.sym.t);
}

// Before every top-level plan: the world as described, the seed's random source, and the
// robot's belief about its pose matching where it really starts, with no covariance.
Value reset_projection(Ctx& cx, const Value*, int) {
  Projection& p = projection_of(cx);
  p.world->reset(p.seed);
  tell_robot_pose(cx, p.world->robot_belief());
  return Value::nil();
}

// (projection-seed [N]): the seed later top-level plans start from; with N, sets it, so a
// planner projects one plan under several seeds without reading the world again.
Value projection_seed(Ctx& cx, const Value* a, int n) {
  Projection& p = projection_of(cx);
  if (n == 1) {
    const int64_t seed = as_fixnum(cx, a[0]);
    if (seed < 0) type_error(cx, a[0], "a seed of at least 0");
    p.seed = static_cast<uint64_t>(seed);
    plans::PlanRuntime::of(cx.rt).run_header()["seed"] = seed;
  }
  return Value::fixnum(static_cast<int64_t>(p.seed));
}

// The world's tables as the plan layer's *supporting-planes* (plans/lisp/50-goals.lisp), written
// as Lisp text and read back, which keeps every value rooted while the list is built.
std::string lisp_float(double x) {
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  std::string s(text, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string supporting_planes_text(const WorldSpec& world) {
  std::string out = "(";
  for (const Table& t : world.tables)
    out += "(:name " + t.name + " :centre (" + lisp_float(t.pose.x) + " " + lisp_float(t.pose.y) +
           ") :yaw " + lisp_float(t.pose.theta) + " :length " + lisp_float(t.length) + " :width " +
           lisp_float(t.width) + " :height " + lisp_float(t.height) + ")";
  return out + ")";
}

}  // namespace

void install_projection(Runtime& rt, const WorldSpec& world, uint64_t seed) {
  auto* p = new Projection{world, seed, std::make_unique<SimWorld>(world, seed)};
  rt.define_global(kProjectionSymbol, rt.make_foreign(&kProjectionClass, p));
  plans::PlanRuntime& plans = plans::PlanRuntime::of(rt);
  plans.register_process_module("navigation", navigation);
  plans.register_process_module("perception", perception);
  plans.register_process_module("manipulation", manipulation);
  plans.run_header()["world"] = world.name;
  plans.run_header()["seed"] = static_cast<int64_t>(seed);
  Value reset = rt.define_native("%reset-projection", reset_projection, 0,
                                 "Puts the projection world back as its file describes it.");
  rt.define_native("projection-seed", projection_seed, Arity(0, 1),
                   "(projection-seed [N]): the seed later top-level plans start from; with N, "
                   "sets it.");
  run_on_main_stack(rt, [&] {
    Ctx& cx = rt.main();
    cx.call(Value::object(rt.intern("add-run-start-hook")), {reset});
    Value planes = cx.call(Value::object(rt.intern("read-from-string")),
                           {rt.make_string(supporting_planes_text(world))});
    rt.intern("*supporting-planes*")->value = planes;
  });
}

}  // namespace arplan::sim
