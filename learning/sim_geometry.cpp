#include "learning/sim_geometry.hpp"

namespace arplan::learning {

TableGeometry table_geometry(const sim::Table& t) {
  TableGeometry g;
  g.name = t.name;
  g.centre = {t.pose.x, t.pose.y};
  g.yaw = t.pose.theta;
  g.length = t.length;
  g.width = t.width;
  g.height = t.height;
  return g;
}

std::vector<TableGeometry> table_geometries(const sim::WorldSpec& world) {
  std::vector<TableGeometry> out;
  for (const sim::Table& t : world.tables) out.push_back(table_geometry(t));
  return out;
}

}  // namespace arplan::learning
