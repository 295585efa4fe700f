// Top-down pictures, drawn with draw::Plot: the world with its furniture (and a planned path),
// and the success map of a sweep with the table and cup drawn to scale, axes in metres and a
// legend. The caller saves them as PNG or SVG.
#pragma once

#include <vector>

#include "draw/plot.hpp"
#include "sim/robot_spec.hpp"
#include "sim/sweep.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

// The room, walls, tables, cups, obstacles and the robot's footprint and heading at `robot`;
// `path` as a polyline ending at its goal.
draw::Plot render_world(const WorldSpec& world, const Pose2& robot,
                        const std::vector<Vec2>& path = {}, const RobotSpec& spec = {});

// The cells of the sweep over the world's furniture, with one successful base pose drawn as
// the robot's footprint.
draw::Plot render_success_map(const WorldSpec& world, const SuccessMap& map,
                              const RobotSpec& spec = {});

// The colour a cell of the given outcome is painted in the success map.
draw::Colour outcome_colour(Reason r);

// The colour of one cell of the map: the one place that decides how a cell is painted. From
// the colour of its most frequent failure (none failed: green) towards green in proportion to
// its success rate.
draw::Colour cell_colour(const SuccessMap& map, int ix, int iy);

}  // namespace arplan::sim
