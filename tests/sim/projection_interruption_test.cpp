// Plans that cut their actions short: a pursue whose other branch ends first evaporates a
// navigation, a grasp or a lift part-way, and the projection's world, trace and beliefs must
// match the plan's clock from then on.
#include <gtest/gtest.h>

#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "sim/projection.hpp"
#include "sim/robot_spec.hpp"
#include "sim_test_worlds.hpp"

namespace arplan::sim {
namespace {

// Where the plan library stands to grasp cup-1 in the kitchen.
constexpr const char* kGoToCup1 = "(achieve '(robot-at (-0.078318 -0.433893 1.5708)))";

class Projector {
 public:
  Projector() {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
    install_projection(lisp.runtime(), testing::kitchen(), 4);
  }
  std::string eval(const std::string& form) { return lisp.print(lisp.eval(form)); }
  double number(const std::string& form) {
    return std::stod(lisp.print(lisp.eval("(float " + form + ")")));
  }
  double duration() { return plans::PlanRuntime::of(lisp.runtime()).scheduler().now(); }
  // The values `variable` takes in the answers of a trace query, as a list.
  std::string values(const std::string& variable, const std::string& query) {
    return eval("(mapcar (lambda (b) (cdr (assoc '" + variable + " b))) (force-ll (prolog '" +
                query + ")))");
  }
  // The last world event of the live trace named `event`, or null.
  const plans::TraceEvent* world_event(const std::string& event) {
    const plans::TraceEvent* found = nullptr;
    for (const plans::TraceEvent& e : plans::PlanRuntime::of(lisp.runtime()).live_trace().events)
      if (e.kind == "world" && std::get<std::string>(e.fields.at("event")) == event) found = &e;
    return found;
  }
  Interpreter lisp;
};

std::vector<double> floats(const plans::TraceEvent& e, const std::string& key) {
  return std::get<std::vector<double>>(e.fields.at(key));
}

TEST(ProjectionInterruption, ANavigationCutShortStopsTheRobotWhereItWas) {
  Projector p;
  p.eval(std::string("(top-level ") + kGoToCup1 + ")");
  const double alone = p.duration();  // the overhead, a turn, the drive, a turn: 18.4 s
  // Cut at 14 s, in the middle of the drive: one location change, at the cut, and the
  // robot's belief puts it there too.
  p.eval(std::string("(top-level (pursue ") + kGoToCup1 + " (wait-duration 14)))");
  EXPECT_EQ(p.values("?t", "(occurs (location-changed robot ?pose) ?t)"), "(14.0)");
  EXPECT_EQ(p.values("?t", "(occurs (action-interrupted robot nil) ?t)"), "(14.0)");
  const plans::TraceEvent* stop = p.world_event("location-changed");
  ASSERT_TRUE(stop);
  const std::vector<double> at = floats(*stop, "pose");
  EXPECT_GT(at[0], -1.8);
  EXPECT_LT(at[0], -0.078318);
  EXPECT_GT(at[1], -1.6);
  EXPECT_LT(at[1], -0.433893);
  EXPECT_NEAR(p.number("(first (value *robot-pose*))"), at[0], 1e-6);
  EXPECT_NEAR(p.number("(second (value *robot-pose*))"), at[1], 1e-6);

  // Going on from there costs the overhead and the rest of the drive, not the overhead alone.
  p.eval(std::string("(top-level (pursue ") + kGoToCup1 + " (wait-duration 14)) " + kGoToCup1 +
         ")");
  const double rest = p.duration() - 14.0;
  EXPECT_GT(rest, 10.6 + 2.0);
  EXPECT_GT(14.0 + rest, alone);
  // It arrives near the goal, and believes itself near it too (a few centimetres each way).
  EXPECT_NEAR(p.number("(second (value *robot-pose*))"), -0.433893, 0.15);
}

// At cup-1's table with cup-1 perceived, FORM raced by a deadline of SECONDS, then a second
// look at cup-1 (which perception no longer finds on the table once a hand holds it).
std::string at_the_table(const std::string& form, double seconds) {
  return std::string("(top-level ") + kGoToCup1 +
         " (let ((?cup (perceive (an object (type cup) (name cup-1))))) (pursue " + form +
         " (wait-duration " + std::to_string(seconds) + ")) (perceive ?cup)))";
}

constexpr const char* kGrasp =
    "(pm-execute 'manipulation (an action (type grasp) (object ?cup) (arm :left)))";
constexpr const char* kGraspAndLift =
    "(progn (pm-execute 'manipulation (an action (type grasp) (object ?cup) (arm :left)))"
    " (pm-execute 'manipulation (an action (type lift) (arm :left))))";

// Seconds from the grasp's start to its gripper having closed, from a run uncut.
double time_to_close(Projector& p) {
  EXPECT_THROW(p.eval(at_the_table(kGrasp, 100)), Error) << "the second look finds no cup";
  const plans::TraceEvent* seen = p.world_event("object-perceived");
  const plans::TraceEvent* closed = p.world_event("grasp-succeeded");
  if (!seen || !closed) {
    ADD_FAILURE() << "no perception or grasp in the uncut run";
    return 0;
  }
  return closed->time - seen->time;
}

TEST(ProjectionInterruption, AGraspCutBeforeTheGripperClosedLeavesTheCupOnTheTable) {
  Projector p;
  const double close = time_to_close(p);
  // Cut while the gripper closes: the hand holds nothing, and the second look finds the cup
  // where it stood.
  EXPECT_NO_THROW(p.eval(at_the_table(kGrasp, close - 0.5)));
  EXPECT_EQ(p.values("?t", "(occurs (grasp-succeeded ?o ?arm) ?t)"), "nil");
  EXPECT_EQ(p.values("?o", "(occurs (action-interrupted left-arm ?o) ?t)"), "(cup-1)");
  EXPECT_EQ(p.values("?o", "(occurs (object-perceived ?o ?p) ?t)"), "(cup-1 cup-1)");
}

TEST(ProjectionInterruption, ALiftCutShortLeavesTheArmAndTheCupPartWayUp) {
  Projector p;
  const double close = time_to_close(p);
  // Uncut, the lift raises the cup's base from the table top (0.75 m) to its carry height.
  EXPECT_THROW(p.eval(at_the_table(kGraspAndLift, 100)), Error) << "the cup is held";
  const plans::TraceEvent* lifted = p.world_event("object-lifted");
  ASSERT_TRUE(lifted);
  const double carried = floats(*lifted, "position")[2];
  // Cut 0.05 s into the lift, early in the motion that raises the gripper: still held, never
  // lifted, the gripper part-way up.
  EXPECT_THROW(p.eval(at_the_table(kGraspAndLift, close + 0.05)), Error) << "the cup is held";
  EXPECT_EQ(p.values("?o", "(occurs (object-lifted ?o) ?t)"), "nil");
  const plans::TraceEvent* stop = p.world_event("action-interrupted");
  ASSERT_TRUE(stop);
  EXPECT_EQ(std::get<std::string>(stop->fields.at("subject")), "left-arm");
  // The lift raises the gripper by the robot's lift height, then brings it in, lower, to carry.
  const double grasped_at = 0.75 + 0.10 / 2, gripper = floats(*stop, "position")[2];
  EXPECT_GT(gripper, grasped_at + 0.005) << "the gripper rose from the grasp";
  EXPECT_LT(gripper, grasped_at + RobotSpec{}.lift_height - 0.005) << "but not to the top";
  EXPECT_GT(std::abs(gripper - (carried + 0.10 / 2)), 0.005) << "nor is it where it carries";
}

}  // namespace
}  // namespace arplan::sim
