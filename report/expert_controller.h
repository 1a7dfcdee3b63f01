// expert_controller.h: a hand-coded shooter that sees the true geometry (robot pose and
// ball position in the field frame), not the camera. It is a yardstick for issue 3's "what
// limits d = 1": SPEC section 2 reports such a controller scoring about 92% from d = 1 in
// another replica, and copying its most frequent action in each image state into a table
// (learn_in_process --clone-expert) measures how much of that skill a state layout can hold.
//
// One decision per action primitive (1/30 s), one of the 9 actions:
//   push:  the robot stands behind the ball on the goal-ball line (within kPushLateral of it,
//          behind the ball): drive at the ball;
//   orbit: the robot is close to the ball but not behind it: circle the ball at kOrbitRadius
//          towards the behind side, turning kOrbitStep degrees round the ball per target;
//   go:    otherwise: head for the point kBehind behind the ball on that line.
// Steering turns a heading error into an action: spin beyond kSpinDeg, arc beyond kArcDeg,
// else straight on.
#pragma once

#include <cstdint>
#include <functional>

#include "pose.h"
#include "sim_world.h"

namespace vbrl {

struct ExpertConfig {
  double behind = 18.0;         // field units behind the ball's centre where a push starts
  double push_lateral = 4.0;    // field units off the goal-ball line that still push
  double orbit_radius = 24.0;   // field units: closer than this and not behind, circle
  double orbit_step_deg = 50.0; // degrees round the ball between the robot and its target
  double spin_deg = 30.0;       // heading error beyond which the robot spins in place
  double arc_deg = 6.0;         // heading error beyond which the robot arcs (one wheel stopped)
};

// The action (action_space.h index) for this pose and ball position.
int expert_action(const ExpertConfig& config, const RobotPose& robot, double ball_x, double ball_y);

struct ExpertRun {
  Outcome outcome = Outcome::kRunning;
  int primitives = 0;
};

// Called before each primitive with the world as it is and the action the expert takes.
using ExpertObserver = std::function<void(const SimWorld& world, int action)>;

// One episode of the expert alone from `start`, to its end (goal, out, or 60 s).
ExpertRun run_expert_episode(const ExpertConfig& config, const StartConfig& start,
                             const ExpertObserver& observe = {});

}  // namespace vbrl
