// Appends events to the live trace of a run (plans/trace.hpp has the schema). Lisp data is
// printed readably; designators and other plan objects first pass through the Lisp function
// %trace-form, so the trace names them (cup-1) instead of dumping their insides.
#pragma once

#include <string>
#include <string_view>

#include "plans/trace.hpp"
#include "runtime/runtime.hpp"

namespace arplan::plans {

class TraceRecorder {
 public:
  explicit TraceRecorder(Trace& trace) : trace_(trace) {}

  Trace& trace() { return trace_; }
  void clear(std::map<std::string, TraceValue> header);

  // Adds an event at `time`; `fields` excludes "ev" and "t".
  void record(double time, std::string kind, std::map<std::string, TraceValue> fields);

  // v printed for a "sexp" field.
  static std::string sexp(Ctx& cx, Value v);
  // A field from any Lisp value: nil is null, t true, integers, floats and strings as such,
  // a list of numbers a vector of floats, anything else a printed sexp.
  static TraceValue field(Ctx& cx, Value v);

 private:
  Trace& trace_;
};

}  // namespace arplan::plans
