// The plan layer's Lisp sources (plans/lisp/*.lisp), compiled in as strings and loaded in the
// order of their numeric prefixes by install_plans.
#pragma once

namespace arplan::plans {

struct LispSource {
  const char* name;
  const char* text;
};

extern const LispSource kPlanLispSources[];  // ends with {nullptr, nullptr}

}  // namespace arplan::plans
