// The simulator's world description seen as the online half's geometry: its tables as the
// robot's map knows them.
#pragma once

#include <vector>

#include "learning/geometry.hpp"
#include "sim/world_spec.hpp"

namespace arplan::learning {

TableGeometry table_geometry(const sim::Table& table);
std::vector<TableGeometry> table_geometries(const sim::WorldSpec& world);

}  // namespace arplan::learning
