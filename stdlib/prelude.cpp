// Evaluates the embedded prelude source; CMake generates kPreludeSource from prelude.lisp.
#include "stdlib/prelude.hpp"

#include "runtime/eval.hpp"

namespace arplan {

extern const char* const kPreludeSource;

void load_prelude(Ctx& cx) { eval_library_source(cx, kPreludeSource, "stdlib/prelude.lisp"); }

}  // namespace arplan
