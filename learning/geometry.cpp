// Table-edge frames: the GSM is learned in the frame of one table edge, so a cup on any table
// of the same height is mapped through the frame of the edge nearest to it.
#include "learning/geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace arplan::learning {

Eigen::Matrix2d TableEdgeFrame::rotation() const {
  Eigen::Matrix2d r;
  r.col(0) = along;
  r.col(1) = into();
  return r;
}

Eigen::Vector2d TableEdgeFrame::to_world(const Eigen::Vector2d& local) const {
  return origin + local.x() * along + local.y() * into();
}

Eigen::Vector2d TableEdgeFrame::to_local(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d d = world - origin;
  return {d.dot(along), d.dot(into())};
}

double TableEdgeFrame::facing_heading() const {
  const Eigen::Vector2d i = into();
  return std::atan2(i.y(), i.x());
}

namespace {

Eigen::Matrix2d yaw_rotation(double yaw) { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }

}  // namespace

TableEdgeFrame nearest_edge_frame(const TableGeometry& table, const Eigen::Vector2d& point) {
  const Eigen::Matrix2d r = yaw_rotation(table.yaw);
  const Eigen::Vector2d p = r.transpose() * (point - table.centre);
  const double hl = table.length / 2, hw = table.width / 2;
  // Front, right, back, left: each walked counter-clockwise, so the table lies to its left.
  struct Edge {
    Eigen::Vector2d origin, along;
    double half_length;
  };
  const Edge edges[4] = {{{0, -hw}, {1, 0}, hl},
                         {{hl, 0}, {0, 1}, hw},
                         {{0, hw}, {-1, 0}, hl},
                         {{-hl, 0}, {0, -1}, hw}};
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d d = p - edges[i].origin;
    const double s = std::clamp(d.dot(edges[i].along), -edges[i].half_length, edges[i].half_length);
    const double distance = (d - s * edges[i].along).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  TableEdgeFrame frame;
  frame.origin = table.centre + r * edges[best].origin;
  frame.along = r * edges[best].along;
  frame.half_length = edges[best].half_length;
  return frame;
}

TableEdgeFrame front_edge_frame(const TableGeometry& table) {
  const Eigen::Matrix2d r = yaw_rotation(table.yaw);
  TableEdgeFrame frame;
  frame.origin = table.centre + r * Eigen::Vector2d(0, -table.width / 2);
  frame.along = r * Eigen::Vector2d(1, 0);
  frame.half_length = table.length / 2;
  return frame;
}

bool on_table_top(const TableGeometry& table, const Eigen::Vector2d& point, double margin) {
  const Eigen::Vector2d p = yaw_rotation(table.yaw).transpose() * (point - table.centre);
  return std::abs(p.x()) <= table.length / 2 - margin &&
         std::abs(p.y()) <= table.width / 2 - margin;
}

Eigen::Vector2d clamp_to_table_top(const TableGeometry& table, const Eigen::Vector2d& point,
                                   double margin) {
  const Eigen::Matrix2d r = yaw_rotation(table.yaw);
  const Eigen::Vector2d p = r.transpose() * (point - table.centre);
  const double hl = std::max(0.0, table.length / 2 - margin);
  const double hw = std::max(0.0, table.width / 2 - margin);
  return table.centre + r * Eigen::Vector2d(std::clamp(p.x(), -hl, hl), std::clamp(p.y(), -hw, hw));
}

std::optional<TableGeometry> supporting_table(const std::vector<TableGeometry>& tables,
                                              const Eigen::Vector2d& point) {
  for (const TableGeometry& t : tables)
    if (on_table_top(t, point)) return t;
  return std::nullopt;
}

}  // namespace arplan::learning
