// The execution trace of one plan run: what the plan layer and the process modules did, in
// simulated time. A live run appends to it; a saved one loads back into the same structure,
// so the trace predicates answer the same on both.
//
// File format (JSON Lines): the first line is the header, {"arplan-trace": 1, ...} with the
// run's metadata (plan, world, seed; locations, the *location-strategy*; supporting-planes,
// the printed *supporting-planes*, when there are any); then one event per line, in order.
// Keys are sorted and floats are printed with 6 decimals, so golden files diff cleanly.
// Every event has "ev" (its kind) and "t" (simulated seconds). The other keys by kind:
//
//   task-created  task, parent (id or null), path (sexp), name (sexp: the task's path element)
//   task-status   task, status ("running" "suspended" "succeeded" "failed" "evaporated"):
//                 "running" once it starts, "suspended" and "running" again around a
//                 suspension (a suspension given a reason has reason, a string); a waiting
//                 task stays "running". A terminal status also has result (sexp or null),
//                 error (the message, a string, or null) and error-type (sexp: the condition
//                 type, or null)
//   goal          task, goal (sexp, e.g. "(achieve (entity-picked-up cup-1))"), object (sexp or
//                 null: the object designator's name the goal is about)
//   designator    task, designator (id), class ("object" "location" "action"), description
//                 (sexp), solution (sexp)
//   at-location   task, designator (id or null), resolved [x y theta], reached [x y theta]
//   fluent        task (id or null), name (sexp), value (sexp)
//   belief        task, object (sexp), position [x y z], covariance [xx xy yy]
//   world         event ("location-changed" "navigation-failed" "collision" "object-perceived"
//                 "grasp-succeeded" "grasp-failed" "object-lifted" "object-put-down"
//                 "action-interrupted"), subject,
//                 other, reason (strings, "" when absent), pose [x y theta], position [x y z],
//                 covariance [xx xy yy]
//
// "sexp" fields hold Lisp data printed readably (prin1), so they read back with the reader.
// Task and designator ids are small integers given in creation order, so they are stable
// from one projection of the same plan and seed to the next.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace arplan::plans {

// A field's value: null, a boolean, an integer, a float, a string (plain or a printed sexp,
// as the schema says for the key), or a vector of floats (poses, positions, covariances).
using TraceValue =
    std::variant<std::nullptr_t, bool, int64_t, double, std::string, std::vector<double>>;

struct TraceEvent {
  double time = 0;
  std::string kind;                          // "ev"
  std::map<std::string, TraceValue> fields;  // every key but "ev" and "t"
  bool operator==(const TraceEvent&) const = default;
};

struct Trace {
  std::map<std::string, TraceValue> header;  // plan, world, seed; "arplan-trace" is added on save
  std::vector<TraceEvent> events;
};

}  // namespace arplan::plans
