// libFuzzer harness for world files (`rpl run --world`, `rpl sim`): the input is read, converted
// and validated as a world file; a world that validates is built as the simulator builds it
// (collision scene, arm kinematics, navigation grid), and in a kitchen-sized room the robot is
// driven from its start to each table, the work a projection first gives a world. A
// WorldFileError is an expected outcome; only a crash, a leak, undefined behaviour, a hang
// or an allocation beyond the limit is a finding.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/nav_grid.hpp"
#include "sim/navigation.hpp"
#include "sim/sim_world.hpp"
#include "sim/world_file.hpp"
#include "sim/world_reader.hpp"

namespace {

constexpr double kLargestMappedSide = 12.0;  // m

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  arplan::sim::WorldSpec spec;
  try {
    spec = arplan::sim::world_from_datums(arplan::sim::read_datums(text, "<fuzz>"), "<fuzz>");
  } catch (const arplan::sim::WorldFileError&) {
    return 0;
  }
  // What validates must build: SimWorld throws only for a spec that does not validate.
  arplan::sim::SimWorld world(std::move(spec), 7);
  // The grid's cost grows with the floor (a 30 m room takes seconds under ASan, past the
  // fuzzer's timeout). A larger room is mapped at a coarser resolution instead, which runs the
  // same code over at most as many cells as a kitchen-sized one; only those are driven in.
  const arplan::sim::Room& room = world.spec().room;
  const double side = std::max(room.max.x - room.min.x, room.max.y - room.min.y);
  if (side > kLargestMappedSide) {
    const arplan::sim::RobotSpec& robot = world.robot_spec();
    (void)arplan::sim::NavGrid::build(world.scene(), room, robot.base_radius, robot.base_height,
                                      side / (kLargestMappedSide / 0.05));
    return 0;
  }
  (void)world.nav_grid();  // navigation builds it on first use; build it for every world
  for (const arplan::sim::Table& table : world.spec().tables) {
    const arplan::sim::Vec2 front = {table.pose.x, table.pose.y - table.width / 2 - 0.4};
    const arplan::sim::Pose2 goal = {front.x, front.y,
                                     arplan::sim::heading_facing_table(table, front)};
    (void)arplan::sim::navigate(world, goal);
  }
  return 0;
}
