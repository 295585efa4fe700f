// The collision world: named boxes and cylinders in FCL, tested against the robot's base and
// arm links. FCL stays behind this header. Every object carries a class so a query can say
// what it may hit (an arm may touch the cup it grasps, but not the table).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/arm_chain.hpp"

namespace arplan::sim {

enum class ObjectClass : unsigned { Wall = 1, Table = 2, Obstacle = 4, Cup = 8, RobotBase = 16 };

using ClassMask = unsigned;
constexpr ClassMask kAllClasses = 31;
constexpr ClassMask mask_of(ObjectClass c) { return static_cast<ClassMask>(c); }

// A link as a swept sphere between two points.
struct Capsule {
  Eigen::Vector3d a, b;
  double radius;
};

// A box of full extents `size` centred on `pose`.
struct Box {
  Frame3 pose;
  Eigen::Vector3d size;
};

// An upright cylinder: `base` is the centre of its bottom face.
struct Cylinder {
  Eigen::Vector3d base;
  double radius, height;
};

class CollisionScene {
 public:
  CollisionScene();
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  int add_box(std::string name, ObjectClass cls, const Box& box);
  int add_cylinder(std::string name, ObjectClass cls, const Cylinder& cylinder);
  // Moves a cylinder (a cup carried, or the robot's base driving).
  void move_cylinder(int id, const Eigen::Vector3d& base);
  // A disabled object is skipped by every query: a cup in the gripper is not an obstacle.
  void set_enabled(int id, bool enabled);

  // The first enabled object of a class in `mask` (other than `ignore`) that the shape
  // touches, or nothing when it is free.
  std::optional<int> first_hit(const Capsule& c, ClassMask mask, int ignore = -1) const;
  std::optional<int> first_hit(const Box& b, ClassMask mask, int ignore = -1) const;
  std::optional<int> first_hit(const Cylinder& c, ClassMask mask, int ignore = -1) const;

  const std::string& name(int id) const;
  ObjectClass object_class(int id) const;
  int size() const;
  // Number of narrow-phase tests run so far (the box-overlap filter rejects the rest).
  long narrow_phase_tests() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace arplan::sim
