// World files are read with the runtime's Lisp reader, so they share its syntax (comments,
// strings, numbers) and its error positions; this adapter turns the forms it reads into Datum
// trees, which world_file.cpp converts without knowing the runtime's value representation.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sim/datum.hpp"

namespace arplan::sim {

// Every top-level datum of `text`. A syntax error, or a datum world files have no use for (a
// vector, a character), throws WorldFileError naming file:line:col.
std::vector<Datum> read_datums(std::string_view text, const std::string& file);

}  // namespace arplan::sim
