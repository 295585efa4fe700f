// Worlds the sim tests share: the shipped kitchen, and small hand-built rooms for cases the
// kitchen does not have.
#pragma once

#include <string>

#include "sim/world_file.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim::testing {

inline std::string kitchen_path() {
  return std::string(ARPLAN_SOURCE_DIR) + "/examples/worlds/kitchen.rpl";
}

inline WorldSpec kitchen() { return load_world_file(kitchen_path()); }

// A 4 x 4 m room with one table whose front edge lies on y = 0 and one cup 10 cm into it.
inline WorldSpec one_table_room() {
  WorldSpec w;
  w.name = "test-room";
  w.room.min = {-2, -2};
  w.room.max = {2, 2};
  w.tables.push_back({"table", {0, 0.4, 0}, 1.6, 0.8, 0.75});
  w.cups.push_back({"cup", "table", {0, 0.1}, 0.04, 0.10});
  w.robot_start = {0, -1.2, kPi / 2};
  return w;
}

}  // namespace arplan::sim::testing
