// Why a process module failed, as one closed set of reasons. The names are what traces, JSON
// and CSV files carry, so plans and Prolog queries can match on them.
#pragma once

#include <string>

namespace arplan::sim {

enum class Reason {
  None,
  IkFailure,      // no joint configuration within limits reaches the planned grasp
  Collision,      // the arm or base would hit something on the way
  MissedObject,   // the gripper closed but the true object was not between the jaws
  Blocked,        // the robot's base cannot stand at the requested pose
  NoPath,         // navigation: no collision-free path to the goal
  OutOfBounds,    // a pose off the room's floor
  InvalidInput,   // NaN, infinities and the like
  UnknownObject,  // no object of that name in the world
  ArmBusy,        // the arm already holds something
  NotHolding,     // lift or put-down with an empty gripper
  NoSupport,      // put-down over a place with nothing to stand on
  NotVisible,     // perception found nothing matching the query
};

const char* reason_name(Reason r);

}  // namespace arplan::sim
