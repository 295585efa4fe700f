#include "plans/trace_recorder.hpp"

#include "runtime/printer.hpp"

namespace arplan::plans {

void TraceRecorder::clear(std::map<std::string, TraceValue> header) {
  trace_.header = std::move(header);
  trace_.events.clear();
}

void TraceRecorder::record(double time, std::string kind,
                           std::map<std::string, TraceValue> fields) {
  trace_.events.push_back(TraceEvent{time, std::move(kind), std::move(fields)});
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
