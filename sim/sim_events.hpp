// The world events the process modules emit, each stamped with the simulated clock. They feed
// the execution trace of a projection (location changes, collisions, perceptions, grasps).
#pragma once

#include <string>
#include <vector>

#include "sim/geometry.hpp"
#include "sim/outcome.hpp"

namespace arplan::sim {

enum class EventKind {
  LocationChanged,   // subject moved to `pose`
  NavigationFailed,  // reason says why
  Collision,         // subject (a robot part) touched `other`
  ObjectPerceived,   // subject seen at `position` with `covariance`
  GraspSucceeded,    // subject picked up by arm `other`; `position` is where it really stood
  GraspFailed,       // subject not picked up by arm `other`; reason says why; `position` as above
  ObjectLifted,
  ObjectPutDown,      // subject now stands at `position`
  ActionInterrupted,  // subject ("robot" or an arm) stopped part-way, acting on `other`; the
                      // gripper of an arm at `position`
};

const char* event_kind_name(EventKind k);

struct SimEvent {
  double time = 0;
  EventKind kind = EventKind::LocationChanged;
  std::string subject;
  std::string other;
  Reason reason = Reason::None;
  Pose2 pose;
  Vec3 position;
  double covariance[3] = {0, 0, 0};  // xx, xy, yy
};

}  // namespace arplan::sim
