// World files: the s-expression form of a WorldSpec. The converter works on a Datum tree, so
// it does not care which reader parsed the text; every error names file:line:col and the fault.
//
//   (world kitchen
//     (room :min (-3 -2.5) :max (3 2) :wall-thickness 0.1 :wall-height 2)
//     (table table-1 :pose (0 0.4 0) :size (1.6 0.8 0.75))      ; x y theta / length width height
//     (cup cup-1 :on table-1 :at (-0.2 0.1) :radius 0.04 :height 0.1)
//     (obstacle chair-1 :kind chair :pose (1.4 -0.6 0) :size (0.45 0.45 0.9))
//     (cup-positions fig-4 :on table-1 (-0.45 0.1) (-0.15 0.1) ...)
//     (robot :pose (-1.5 -1.6 0)))
//
// The room's sides are 1 m to 50 m (kMaxRoomSide); every object must fit inside it.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/datum.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

struct WorldFileError : std::runtime_error {
  // what() is "file:line:col: message", or "file: message" when no line is at fault (line 0).
  WorldFileError(const std::string& file, int line, int col, const std::string& message);
  std::string file, message;
  int line, col;
};

// Converts and validates; `file` is only used to name positions in errors.
WorldSpec world_from_datums(const std::vector<Datum>& forms, const std::string& file);

// Reads, parses, converts and validates a world file.
WorldSpec load_world_file(const std::string& path);

}  // namespace arplan::sim
