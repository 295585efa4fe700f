#include "plans/trace_recorder.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "runtime/printer.hpp"

namespace arplan::plans {

void TraceRecorder::clear(std::map<std::string, TraceValue> header) {
  trace_.header = std::move(header);
  trace_.events.clear();
}

namespace {

// A float as the trace file holds it (6 decimals) and reads it back, so that a live trace and
// the same trace saved and loaded answer every query alike.
double as_saved(double x) {
  if (!std::isfinite(x)) return x;
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", x);
  return std::strtod(text, nullptr);
}

}  // namespace

void TraceRecorder::record(double time, std::string kind,
                           std::map<std::string, TraceValue> fields) {
  for (auto& [key, value] : fields) {
    if (double* d = std::get_if<double>(&value)) *d = as_saved(*d);
    if (auto* xs = std::get_if<std::vector<double>>(&value))
      for (double& x : *xs) x = as_saved(x);
  }
  trace_.events.push_back(TraceEvent{as_saved(time), std::move(kind), std::move(fields)});
}

std::string TraceRecorder::sexp(Ctx& cx, Value v) {
  static constexpr std::string_view kTraceForm = "%trace-form";
  Symbol* simplify = cx.rt.intern(kTraceForm);
  if (!simplify->value.is_unbound() && v.is_object() && !v.is(Type::Symbol)) {
    Value fn = simplify->value;
    v = cx.call(fn, {v});
  }
  return print_to_string(cx, v, true);
}

TraceValue TraceRecorder::field(Ctx& cx, Value v) {
  if (v.is_nil()) return nullptr;
  if (v == Value::object(cx.rt.sym.t)) return true;
  if (v.is_fixnum()) return static_cast<int64_t>(v.as_fixnum());
  if (v.is(Type::Float)) return v.as<Float>()->value;
  if (v.is(Type::String)) return v.as<String>()->data;
  if (v.is_cons()) {
    std::vector<double> numbers;
    Value p = v;
    for (; p.is_cons() && car(p).is_number(); p = cdr(p))
      numbers.push_back(car(p).is_fixnum() ? static_cast<double>(car(p).as_fixnum())
                                           : car(p).as<Float>()->value);
    if (p.is_nil()) return numbers;
  }
  return sexp(cx, v);
}

}  // namespace arplan::plans
