// The description of a world as the simulator is given it: a walled room, tables, cups and
// obstacles, each with a name, a true pose, a size and the thing it stands on. Validation
// names every fault by object, so a world file can report it with its source position.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/geometry.hpp"

namespace arplan::sim {

// The floor is the rectangle [min, max]; walls of the given thickness stand just outside it.
// Its sides are at least 1 m and at most kMaxRoomSide: the navigation grid maps the floor in
// 5 cm cells, so a 50 m room is 1,000 x 1,000 of them (about a second to build).
constexpr double kMaxRoomSide = 50.0;
struct Room {
  Vec2 min{-3, -3}, max{3, 3};
  double wall_thickness = 0.1;
  double wall_height = 2.0;
};

// A table is a solid block for the base (the B21r cannot drive under it) whose top is the
// supporting plane for cups. `length` runs along the table's own x axis.
struct Table {
  std::string name;
  Pose2 pose;
  double length = 1.6, width = 0.8, height = 0.75;
};

enum class ObstacleKind { Box, Chair };

struct Obstacle {
  std::string name;
  ObstacleKind kind = ObstacleKind::Box;
  Pose2 pose;
  Vec3 size{0.4, 0.4, 0.4};
};

// A cup stands upright on a table or box (`on`); its true position is the centre of its base.
struct Cup {
  std::string name;
  std::string on;
  Vec2 position;
  double radius = 0.04, height = 0.10;
};

// A named list of cup positions on a support, e.g. the paper's 12 training positions (Fig. 4);
// data for the learning layer, not objects in the world.
struct CupPositionSet {
  std::string name;
  std::string on;
  std::vector<Vec2> positions;
};

struct WorldSpec {
  std::string name = "world";
  Room room;
  std::vector<Table> tables;
  std::vector<Obstacle> obstacles;
  std::vector<Cup> cups;
  std::vector<CupPositionSet> cup_position_sets;
  Pose2 robot_start{0, 0, 0};

  const Table* find_table(const std::string& name) const;
  const Cup* find_cup(const std::string& name) const;
  const Obstacle* find_obstacle(const std::string& name) const;
  // The height of the top surface of a table or box, or nothing when `name` cannot support.
  std::optional<double> support_height(const std::string& name) const;
  // Whether a floor point lies on the top of support `name` with at least `margin` to spare.
  bool on_support(const std::string& name, Vec2 p, double margin) const;
};

struct WorldFault {
  std::string object;  // the offending object's name, or "" for the world as a whole
  std::string message;
};

// Every fault in the description; empty when the world is usable.
std::vector<WorldFault> validate(const WorldSpec& world);

// The edge of `table` nearest to `p` and the heading that faces it squarely from `p`
// (the paper collected its data with the robot facing the table's edge).
double heading_facing_table(const Table& table, Vec2 p);

// The table whose top lies nearest to `p`, or null when there are none.
const Table* nearest_table(const WorldSpec& world, Vec2 p);

}  // namespace arplan::sim
