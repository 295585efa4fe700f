// Top-down pictures: the world with its furniture (and a planned path), and the success map of
// a sweep as a heat map with the table and cup drawn to scale, axes in metres and a legend.
#pragma once

#include <optional>
#include <vector>

#include "sim/raster_image.hpp"
#include "sim/sweep.hpp"
#include "sim/world_spec.hpp"

namespace arplan::sim {

// The room, walls, tables, cups, obstacles and the robot at `robot`; `path` as a polyline.
RasterImage render_world(const WorldSpec& world, const Pose2& robot,
                         const std::vector<Vec2>& path = {}, const RobotSpec& spec = {});

RasterImage render_success_map(const WorldSpec& world, const SuccessMap& map);

// The colour of an outcome in the success map's legend.
Rgb outcome_colour(Reason r);
// A cell's colour: from its most frequent failure's colour (none failed: green) towards green
// in proportion to its success rate.
Rgb rate_colour(const SuccessMap& map, int ix, int iy);

}  // namespace arplan::sim
