// The questions the plan layer, the Prolog engine and `rpl arplace` ask of ARPLACE, in world
// terms: where to stand to grasp one object, with a given arm or the better one, and where to
// stand to grasp several at once. Each finds the table under each object among the robot's
// known tables, so the callers need no GSM frames; errors are ArplaceError naming the input.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learning/arplace.hpp"

namespace arplan::learning {

// The models a query uses: one GSM per arm (by default the shipped ones).
struct ArmModels {
  const Gsm* left = nullptr;
  const Gsm* right = nullptr;
  const Gsm& of(Arm arm) const;  // the shipped model where none is given
};

struct PlaceQuery {
  std::vector<TableGeometry> tables;  // the tables objects may stand on
  RobotPoseDistribution robot;
  ArmModels models;
  int samples = 100;
  uint64_t seed = 1;
  bool allow_extrapolation = false;
  std::vector<std::shared_ptr<const void>> keep_alive;  // owners of `models`, if any
};

// The map for grasping `object` with `arm`, or with the arm whose map has the larger maximum
// when `arm` is empty. ArplaceError when the object stands on no known table.
Arplace object_place(const PlaceQuery& query, const ObjectBelief& object, std::optional<Arm> arm);

// The best joint place for several objects, one arm each (merge_objects), with every object's
// warnings.
struct JointPlaceResult {
  JointPlace place;
  std::vector<std::string> warnings;
};
JointPlaceResult joint_place(const PlaceQuery& query, const std::vector<ObjectBelief>& objects);

// The table whose top holds `position`; ArplaceError naming the position when there is none.
TableGeometry table_under(const std::vector<TableGeometry>& tables,
                          const Eigen::Vector2d& position);

// How the Lisp and Prolog bindings hand numbers of a map to plans: a cell's probability as the
// decimal its float stands for (0.97, not 0.9700000286102295), and a cell centre to the
// nanometre (-0.475, not -0.4750000000000001).
double decimal_probability(float p);
double rounded_coordinate(double x);

}  // namespace arplan::learning
