// Cutting an action short. A process module computes an action's effect in full when it
// starts, and a projection then replays its events on the plan's clock; when the plan
// evaporates the action part-way (a pursue's deadline, a monitor), the world must be as it was
// at that instant: the base part-way along its path, an arm part-way along its motion, a grasp
// whose gripper had not closed holding nothing and the cup where it stood.
//
// While the action runs, the world notes its state at every advance of its clock. The modules
// advance the clock over a motion before they set the state it ends in, so between two notes
// the base turns in place or drives straight, and an arm moves on a straight line in joint
// space, each at a constant rate; what changes at an instant (a gripper closing on a cup,
// letting it go) has changed once that instant is past.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/sim_world.hpp"

namespace arplan::sim {

// Who was acting, for the action-interrupted event: the base (no arm) or one arm, and the
// object the action was about ("" for none).
struct Actor {
  std::optional<Arm> arm;
  std::string object;
};

class ActionRecording {
 public:
  // Starts noting the world's state; the action runs next.
  explicit ActionRecording(SimWorld& world);
  ~ActionRecording();
  ActionRecording(const ActionRecording&) = delete;
  ActionRecording& operator=(const ActionRecording&) = delete;

  // Notes the state the action ended in and stops noting. Call once the action returned.
  void finish();

  // Puts what the action changed (the base, an arm, a cup) back as it was at time `t` of the
  // action, leaving the rest of the world alone, and sets the world's clock to `t`. `replayed`
  // are the action's events the plan has seen: what happened at `t` itself counts when one of
  // them is at `t`. Emits the stop's events: location-changed when the base stands elsewhere
  // than the last replayed location-changed (or its start) put it, then action-interrupted.
  void cut_short(double t, const std::vector<SimEvent>& replayed, const Actor& actor);

 private:
  SimWorld& world_;
  std::vector<Keyframe> frames_;
  bool noting_ = true;
};

// The state the recorded motion had at time `t` (the world's own with nothing recorded);
// `through` counts what happened at `t` itself.
WorldState state_at(const SimWorld& world, const std::vector<Keyframe>& frames, double t,
                    bool through);

}  // namespace arplan::sim
