// Installs every topic's natives. Equality comes first because the others look its natives up.
#include "stdlib/stdlib.hpp"

#include "stdlib/registry.hpp"

namespace arplan {

void install_stdlib(Runtime& rt) {
  register_equality(rt);
  register_numbers(rt);
  register_lists(rt);
  register_sequences(rt);
  register_sequence_order(rt);
  register_strings(rt);
  register_hash_tables(rt);
  register_vectors(rt);
  register_symbols(rt);
  register_structures(rt);
  register_text_io(rt);
}

}  // namespace arplan
