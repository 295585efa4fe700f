// ARPLACE in the plan language: maps as Lisp objects, the `arplace` family of functions, the
// location resolver that stands the robot where a grasp is most likely to succeed, and the
// Prolog predicate optimized-action-location. Needs the Prolog engine and the plan layer
// installed first; its Lisp half (learning/lisp/arplace.lisp) loads with the plan layer's, on
// first need.
//
//   arplan::install_prolog(rt);
//   arplan::install_plans(rt);
//   arplan::learning::install_arplace_lisp(rt);
#pragma once

#include <optional>
#include <string>

#include "learning/place_query.hpp"
#include "runtime/runtime.hpp"

namespace arplan::learning {

void install_arplace_lisp(Runtime& rt);

// For the Prolog predicate: the query the Lisp options plist describes (%arplace-options in
// arplace.lisp), errors named after `who`. GSM files are read once per path and modification.
PlaceQuery place_query_from_options(Ctx& cx, Value options, const char* who);
// *supporting-planes*' form as tables.
std::vector<TableGeometry> tables_from_planes(Ctx& cx, Value planes, const char* who);
// A covariance (xx xy yy) as a matrix, checked to be positive semi-definite.
Eigen::Matrix2d covariance_from_list(Ctx& cx, Value list, const char* who, const char* what);

// Runs `f`, turning the learning layer's exceptions into Lisp errors prefixed by `who`.
template <typename F>
auto with_lisp_errors(Ctx& cx, const char* who, F f) -> decltype(f()) {
  std::string message;
  try {
    return f();
  } catch (const std::exception& e) {  // ArplaceError, GsmError, the map's argument errors
    const std::string what = e.what(), prefix = std::string(who) + ": ";
    message = what.rfind(prefix, 0) == 0 ? what : prefix + what;  // the online half's own prefix
  }
  simple_error(cx, message);  // outside the handler: signalling may run Lisp handlers
}

}  // namespace arplan::learning
