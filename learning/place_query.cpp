#include "learning/place_query.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace arplan::learning {

namespace {

std::string point_text(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.3f, %.3f)", p.x(), p.y());
  return text;
}

ArplaceRequest request_for(const PlaceQuery& query, const ObjectBelief& object) {
  ArplaceRequest request;
  request.object = object;
  request.table = table_under(query.tables, object.mean);
  request.robot = query.robot;
  request.samples = query.samples;
  request.seed = query.seed;
  request.allow_extrapolation = query.allow_extrapolation;
  return request;
}

}  // namespace

const Gsm& ArmModels::of(Arm arm) const {
  const Gsm* given = arm == Arm::Left ? left : right;
  return given ? *given : shipped_gsm(arm);
}

TableGeometry table_under(const std::vector<TableGeometry>& tables,
                          const Eigen::Vector2d& position) {
  if (tables.empty())
    throw ArplaceError("no tables are known, so nothing can stand at " + point_text(position));
  std::optional<TableGeometry> table = supporting_table(tables, position);
  if (!table)
    throw ArplaceError("the object at " + point_text(position) + " is on none of the " +
                       std::to_string(tables.size()) + " known table(s)");
  return *table;
}

Arplace object_place(const PlaceQuery& query, const ObjectBelief& object, std::optional<Arm> arm) {
  const ArplaceRequest request = request_for(query, object);
  if (arm) return compute_arplace(query.models.of(*arm), request);
  return best_arm(compute_arplace(query.models.of(Arm::Left), request),
                  compute_arplace(query.models.of(Arm::Right), request));
}

JointPlaceResult joint_place(const PlaceQuery& query, const std::vector<ObjectBelief>& objects) {
  if (objects.empty()) throw ArplaceError("a joint place needs at least one object");
  JointPlaceResult result;
  std::vector<Arplace> maps;  // object i's left map at 2i, its right map at 2i + 1
  maps.reserve(2 * objects.size());
  for (const ObjectBelief& object : objects) {
    const ArplaceRequest request = request_for(query, object);
    for (Arm arm : {Arm::Left, Arm::Right}) {
      maps.push_back(compute_arplace(query.models.of(arm), request));
      for (const std::string& w : maps.back().warnings) result.warnings.push_back(w);
    }
  }
  std::vector<std::vector<const ProbabilityMap*>> per_object;
  for (size_t i = 0; i < objects.size(); ++i)
    per_object.push_back({&maps[2 * i].map, &maps[2 * i + 1].map});
  result.place = merge_objects(per_object);
  return result;
}

double decimal_probability(float p) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, p).ptr;
  double v = p;
  std::from_chars(text, end, v);
  return v;
}

double rounded_coordinate(double x) { return std::round(x * 1e9) / 1e9; }

}  // namespace arplan::learning
