// The prelude (stdlib/prelude.lisp): the Common Lisp macros plans rely on, compiled into the
// library and evaluated into each new interpreter.
#pragma once

#include "runtime/runtime.hpp"

namespace arplan {

void load_prelude(Ctx& cx);

}  // namespace arplan
