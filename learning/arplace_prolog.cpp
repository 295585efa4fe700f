#include "learning/arplace_prolog.hpp"

#include <cmath>
#include <map>

#include "learning/arplace_lisp.hpp"
#include "learning/place_query.hpp"
#include "plans/plan_runtime.hpp"
#include "reasoning/prolog/native_predicates.hpp"
#include "runtime/printer.hpp"
#include "runtime/reader.hpp"

namespace arplan::learning {

namespace {

using plans::Trace;
using plans::TraceEvent;
using plans::TraceValue;
using prolog::Answers;
using prolog::PredicateCall;

constexpr const char* kWho = "optimized-action-location";

template <class T>
const T* field_as(const std::map<std::string, TraceValue>& fields, const char* key) {
  auto it = fields.find(key);
  return it == fields.end() ? nullptr : std::get_if<T>(&it->second);
}

Value sexp(Ctx& cx, const std::string& text) { return read_from_string(cx, text, 0, nullptr); }

struct TracedBelief {
  std::string object;  // as printed, the key the trace predicates use too
  ObjectBelief belief;
};

// The latest belief per object, in the order the objects were first perceived.
std::vector<TracedBelief> latest_beliefs(Ctx& cx, const Trace& trace) {
  std::vector<TracedBelief> out;
  std::map<std::string, size_t> at;
  for (const TraceEvent& e : trace.events) {
    if (e.kind != "belief") continue;
    const auto* object = field_as<std::string>(e.fields, "object");
    const auto* position = field_as<std::vector<double>>(e.fields, "position");
    const auto* covariance = field_as<std::vector<double>>(e.fields, "covariance");
    if (!object || !position || position->size() < 2) continue;
    TracedBelief b;
    b.object = print_to_string(cx, sexp(cx, *object));
    b.belief.mean = {(*position)[0], (*position)[1]};
    if (covariance && covariance->size() == 3)
      b.belief.covariance << (*covariance)[0], (*covariance)[1], (*covariance)[1], (*covariance)[2];
    auto [it, fresh] = at.emplace(b.object, out.size());
    if (fresh)
      out.push_back(std::move(b));
    else
      out[it->second] = std::move(b);
  }
  return out;
}

// The indices of the beliefs argument `i` allows: the named object's, or all.
std::vector<size_t> allowed(PredicateCall& call, int i, const std::vector<TracedBelief>& beliefs) {
  std::vector<size_t> out;
  const bool named = call.ground(i);
  const std::string key = named ? print_to_string(call.cx(), call.arg(i)) : "";
  for (size_t k = 0; k < beliefs.size(); ++k)
    if (!named || beliefs[k].object == key) out.push_back(k);
  return out;
}

// The query as the trace describes the world, Lisp's parameters for the rest.
PlaceQuery trace_query(Ctx& cx, const Trace& trace, Value options) {
  PlaceQuery q = place_query_from_options(cx, options, kWho);
  if (const auto* planes = field_as<std::string>(trace.header, "supporting-planes"))
    q.tables = tables_from_planes(cx, sexp(cx, *planes), kWho);
  q.robot = RobotPoseDistribution::exact();
  for (auto it = trace.events.rbegin(); it != trace.events.rend(); ++it) {
    if (it->kind != "fluent") continue;
    const auto* name = field_as<std::string>(it->fields, "name");
    const auto* value = field_as<std::string>(it->fields, "value");
    if (!name || *name != "robot-pose-covariance" || !value) continue;
    Value covariance = sexp(cx, *value);
    if (!covariance.is_nil())
      q.robot = RobotPoseDistribution::gaussian(covariance_from_list(
          cx, covariance, kWho, "a robot pose covariance (xx xy yy) in the trace"));
    break;
  }
  return q;
}

// The threshold the options carry (*optimized-location-threshold*, as bound where the query runs).
double threshold(Ctx& cx, Value options) {
  Value t = Value::nil();
  for (Value p = options; p.is_cons() && cdr(p).is_cons(); p = cdr(cdr(p)))
    if (car(p).is(Type::Symbol) && symbol_name(car(p)) == "threshold") t = car(cdr(p));
  const double p = t.is_fixnum()       ? static_cast<double>(t.as_fixnum())
                   : t.is(Type::Float) ? t.as<Float>()->value
                                       : NAN;
  if (p >= 0 && p <= 1) return p;
  simple_error(cx, std::string(kWho) + ": *optimized-location-threshold* is " +
                       print_to_string(cx, t) + ", not a probability from 0 to 1");
}

Value location_term(Ctx& cx, const JointPlace& place, const TracedBelief& a,
                    const TracedBelief& b) {
  Runtime& rt = cx.rt;
  const MapCell best = place.map.argmax();
  StackMark mark(cx);
  Value& pose = cx.push(Value::nil());
  for (double x : {place.map.heading, rounded_coordinate(best.position.y()),
                   rounded_coordinate(best.position.x())})
    pose = rt.cons(rt.make_float(x), pose);
  Value& arms =
      cx.push(rt.list({rt.list({sexp(cx, a.object), rt.keyword(arm_name(place.arms[0]))}),
                       rt.list({sexp(cx, b.object), rt.keyword(arm_name(place.arms[1]))})}));
  return rt.list({rt.keyword("pose"), pose, rt.keyword("probability"),
                  rt.make_float(decimal_probability(best.probability)), rt.keyword("arms"), arms});
}

Answers optimized_action_location(PredicateCall& call) {
  Ctx& cx = call.cx();
  const Trace* trace = plans::PlanRuntime::of(cx.rt).current_trace();
  if (!trace) return nullptr;
  auto beliefs = std::make_shared<std::vector<TracedBelief>>(latest_beliefs(cx, *trace));
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i : allowed(call, 0, *beliefs))
    for (size_t j : allowed(call, 1, *beliefs))
      if (i != j) pairs.emplace_back(i, j);
  if (pairs.empty()) return nullptr;
  StackMark mark(cx);
  Value& options = cx.push(cx.call(Value::object(cx.rt.intern("%optimized-location-options")), {}));
  const double least = threshold(cx, options);
  const PlaceQuery query = trace_query(cx, *trace, options);
  return [beliefs, pairs, query, least, next = size_t{0}](PredicateCall& c) mutable {
    Ctx& cx = c.cx();
    while (next < pairs.size()) {
      const auto [i, j] = pairs[next++];
      const TracedBelief &a = (*beliefs)[i], &b = (*beliefs)[j];
      JointPlaceResult joint = with_lisp_errors(cx, kWho, [&] {
        return joint_place(query, {a.belief, b.belief});
      });
      if (joint.place.map.max() <= least) continue;
      if (c.unify(0, sexp(cx, a.object)) && c.unify(1, sexp(cx, b.object)) &&
          c.unify(2, location_term(cx, joint.place, a, b)))
        return true;
    }
    return false;
  };
}

}  // namespace

void install_arplace_prolog(Runtime& rt) {
  prolog::define_native_predicate(rt, "optimized-action-location", 3, optimized_action_location);
}

}  // namespace arplan::learning
