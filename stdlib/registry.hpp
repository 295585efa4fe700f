// Internal wiring of the stdlib: one register function per topic file, and the few natives that
// other files recognise by address so that `:test #'equal` or `:key #'identity` run inline.
#pragma once

#include "runtime/runtime.hpp"

namespace arplan {

void register_equality(Runtime& rt);
void register_numbers(Runtime& rt);
void register_lists(Runtime& rt);
void register_sequences(Runtime& rt);
void register_sequence_order(Runtime& rt);
void register_strings(Runtime& rt);
void register_hash_tables(Runtime& rt);
void register_vectors(Runtime& rt);
void register_symbols(Runtime& rt);
void register_structures(Runtime& rt);

namespace natives {
Value eq(Ctx& cx, const Value* args, int nargs);
Value eql(Ctx& cx, const Value* args, int nargs);
Value equal(Ctx& cx, const Value* args, int nargs);
Value equalp(Ctx& cx, const Value* args, int nargs);
Value identity(Ctx& cx, const Value* args, int nargs);
}  // namespace natives

}  // namespace arplan
