// FCL narrow-phase tests behind an axis-aligned box filter. Most link/object pairs are far
// apart, and the filter costs a few comparisons where FCL's GJK costs about a microsecond.
#include "sim/collision_scene.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>

namespace arplan::sim {

namespace {

struct Aabb {
  Eigen::Vector3d lo, hi;
  bool overlaps(const Aabb& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

Aabb aabb_of(const Eigen::Matrix3d& R, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  const Eigen::Vector3d e = R.cwiseAbs() * half;
  return {centre - e, centre + e};
}

fcl::Transform3d to_fcl(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = R;
  t.translation() = p;
  return t;
}

}  // namespace

struct CollisionScene::Impl {
  struct Object {
    std::string name;
    ObjectClass cls;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    fcl::Transform3d pose;
    Aabb box;
    double half_height = 0;  // cylinders: from centre to a face
    double radius = 0;
    bool enabled = true;
  };
  std::vector<Object> objects;
  mutable long tests = 0;

  template <class Shape>
  std::optional<int> hit(const Shape& shape, const fcl::Transform3d& pose, const Aabb& box,
                         ClassMask mask, int ignore) const {
    fcl::CollisionRequestd request;
    for (int i = 0; i < static_cast<int>(objects.size()); ++i) {
      const Object& o = objects[i];
      if (!o.enabled || i == ignore || !(mask & static_cast<ClassMask>(o.cls))) continue;
      if (!box.overlaps(o.box)) continue;
      ++tests;
      fcl::CollisionResultd result;
      if (fcl::collide(&shape, pose, o.geometry.get(), o.pose, request, result) > 0) return i;
    }
    return std::nullopt;
  }
};

CollisionScene::CollisionScene() : impl_(std::make_unique<Impl>()) {}
CollisionScene::~CollisionScene() = default;

int CollisionScene::add_box(std::string name, ObjectClass cls, const Box& b) {
  Impl::Object o;
  o.name = std::move(name);
  o.cls = cls;
  o.geometry = std::make_shared<fcl::Boxd>(b.size);
  o.pose = to_fcl(b.pose.R, b.pose.p);
  o.box = aabb_of(b.pose.R, b.pose.p, b.size / 2);
  impl_->objects.push_back(std::move(o));
  return size() - 1;
}

int CollisionScene::add_cylinder(std::string name, ObjectClass cls, const Cylinder& c) {
  Impl::Object o;
  o.name = std::move(name);
  o.cls = cls;
  o.geometry = std::make_shared<fcl::Cylinderd>(c.radius, c.height);
  o.half_height = c.height / 2;
  o.radius = c.radius;
  impl_->objects.push_back(std::move(o));
  const int id = size() - 1;
  move_cylinder(id, c.base);
  return id;
}

void CollisionScene::move_cylinder(int id, const Eigen::Vector3d& base) {
  Impl::Object& o = impl_->objects.at(id);
  const Eigen::Vector3d centre = base + Eigen::Vector3d(0, 0, o.half_height);
  o.pose = to_fcl(Eigen::Matrix3d::Identity(), centre);
  const Eigen::Vector3d half(o.radius, o.radius, o.half_height);
  o.box = {centre - half, centre + half};
}

void CollisionScene::set_enabled(int id, bool enabled) { impl_->objects.at(id).enabled = enabled; }

std::optional<int> CollisionScene::first_hit(const Capsule& c, ClassMask mask, int ignore) const {
  const Eigen::Vector3d axis = c.b - c.a;
  const double length = axis.norm();
  const Eigen::Matrix3d R =
      length > 1e-12
          ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix()
          : Eigen::Matrix3d::Identity();
  const fcl::Capsuled shape(c.radius, length);
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(c.radius);
  const Aabb box{c.a.cwiseMin(c.b) - r, c.a.cwiseMax(c.b) + r};
  return impl_->hit(shape, to_fcl(R, 0.5 * (c.a + c.b)), box, mask, ignore);
}

std::optional<int> CollisionScene::first_hit(const Box& b, ClassMask mask, int ignore) const {
  const fcl::Boxd shape(b.size);
  return impl_->hit(shape, to_fcl(b.pose.R, b.pose.p), aabb_of(b.pose.R, b.pose.p, b.size / 2),
                    mask, ignore);
}

std::optional<int> CollisionScene::first_hit(const Cylinder& c, ClassMask mask, int ignore) const {
  const fcl::Cylinderd shape(c.radius, c.height);
  const Eigen::Vector3d centre = c.base + Eigen::Vector3d(0, 0, c.height / 2);
  const Eigen::Vector3d half(c.radius, c.radius, c.height / 2);
  return impl_->hit(shape, to_fcl(Eigen::Matrix3d::Identity(), centre),
                    {centre - half, centre + half}, mask, ignore);
}

const std::string& CollisionScene::name(int id) const { return impl_->objects.at(id).name; }
ObjectClass CollisionScene::object_class(int id) const { return impl_->objects.at(id).cls; }
int CollisionScene::size() const { return static_cast<int>(impl_->objects.size()); }
long CollisionScene::narrow_phase_tests() const { return impl_->tests; }

}  // namespace arplan::sim
