// The plain geometry the online half works in: world-frame tables and the frame of a table's
// edge. No simulator types: a real robot feeds these from its own map.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace arplan::learning {

enum class Arm { Left, Right };

inline const char* arm_name(Arm a) { return a == Arm::Left ? "left" : "right"; }

// A table as the robot's map knows it: the centre of its top, its yaw, `length` along its own
// x axis, `width` across, and the height of its top.
struct TableGeometry {
  std::string name;
  Eigen::Vector2d centre{0, 0};
  double yaw = 0;
  double length = 1.6, width = 0.8, height = 0.75;
};

// The GSM's frame: the origin at the middle of one edge of a table top, x along the edge
// (counter-clockwise round the table seen from above) and y into the table. The kitchen's front
// edge lies on the world's y = 0 with the table to the north, so there the frame is the world's.
struct TableEdgeFrame {
  Eigen::Vector2d origin{0, 0};
  Eigen::Vector2d along{1, 0};  // unit vector of the frame's x axis, in the world

  Eigen::Vector2d into() const { return {-along.y(), along.x()}; }
  Eigen::Matrix2d rotation() const;  // columns: along, into; local to world
  Eigen::Vector2d to_world(const Eigen::Vector2d& local) const;
  Eigen::Vector2d to_local(const Eigen::Vector2d& world) const;
  // The base heading that faces the edge squarely from in front of it.
  double facing_heading() const;
  // The edge's half length, for the training range along it.
  double half_length = 0.8;
};

// The frame of the table's front edge, on its own -y side (the kitchen's, where the shipped
// GSMs were learned).
TableEdgeFrame front_edge_frame(const TableGeometry& table);

// The frame of the edge of `table` nearest to `point` (a cup on the table top).
TableEdgeFrame nearest_edge_frame(const TableGeometry& table, const Eigen::Vector2d& point);

// Whether `point` lies on the top of `table`, at least `margin` inside its edges.
bool on_table_top(const TableGeometry& table, const Eigen::Vector2d& point, double margin = 0);

// The point of the top of `table`, at least `margin` inside its edges, nearest to `point`: where
// a belief about an object standing on the table belongs when its noise put it off the top.
Eigen::Vector2d clamp_to_table_top(const TableGeometry& table, const Eigen::Vector2d& point,
                                   double margin = 0);

// The table whose top holds `point`, or nothing when it is off every table.
std::optional<TableGeometry> supporting_table(const std::vector<TableGeometry>& tables,
                                              const Eigen::Vector2d& point);

}  // namespace arplan::learning
