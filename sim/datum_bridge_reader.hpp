// TEMPORARY BRIDGE: a minimal s-expression parser for world files only, until the runtime's
// Lisp reader (runtime/reader.hpp) is available to sim/. It reads lists, symbols, numbers,
// strings and ; comments, nothing else. Replace it with an adapter from the runtime reader's
// values to Datum; world_file.cpp needs no change when that happens.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/datum.hpp"

namespace arplan::sim {

struct DatumSyntaxError : std::runtime_error {
  DatumSyntaxError(const std::string& message, int line, int col)
      : std::runtime_error(message), line(line), col(col) {}
  int line, col;
};

// Every top-level datum of `text`. Throws DatumSyntaxError at the first malformed spot.
std::vector<Datum> bridge_read_datums(std::string_view text);

}  // namespace arplan::sim
