// The built-in function library (layer 1, above the evaluator): lists, sequences, numbers,
// strings, hash tables, vectors, symbols and text I/O. A host calls install_stdlib once on a
// fresh Runtime, before loading the prelude.
#pragma once

#include "runtime/runtime.hpp"

namespace arplan {

void install_stdlib(Runtime& rt);

// Text I/O (reader and printer natives, format, streams); implemented in stdlib/io.cpp.
void register_text_io(Runtime& rt);

}  // namespace arplan
