// expert_controller.h: a hand-coded shooter that sees the true geometry (robot pose and
// ball position in the field frame), not the camera. It is a yardstick for issue 3's "what
// limits d = 1": docs/EVALUATION.md section 5 reports such a controller scoring about 92% from d = 1 in
// another replica (this one: 100 / 96.3 / 95.7 / 94.3% at d = 0 / 0.3 / 0.6 / 1 over 1000
// starts each), and copying its most frequent action in each image state into a table
// (learn_in_process --clone-expert) measures how much of that skill a state layout can hold.
//
// One decision per action primitive (1/30 s), one of the 9 actions:
//   push:  the robot stands behind the ball on the goal-ball line (within push_lateral of it):
//          drive at the ball;
//   orbit: the robot is within orbit_radius of the ball but not behind it: circle the ball
//          towards the behind side, aiming orbit_step_deg further round it;
//   go:    otherwise: head for the point `behind` behind the ball on that line.
// Targets stay 12 inside the field lines. Steering turns the heading error into an action:
// spin beyond spin_deg, arc beyond arc_deg, else straight on. The defaults were chosen by a
// small scan of these six values for the best d = 1 success.
#pragma once

#include <cstdint>
#include <functional>

#include "common/pose.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl {

struct ExpertConfig {
  double behind = 18.0;         // field units behind the ball's centre where a push starts
  double push_lateral = 4.0;    // field units off the goal-ball line that still push
  double orbit_radius = 24.0;   // field units: closer than this and not behind, circle
  double orbit_step_deg = 50.0; // degrees round the ball between the robot and its target
  double spin_deg = 60.0;       // heading error beyond which the robot spins in place
  double arc_deg = 4.0;         // heading error beyond which the robot arcs (one wheel stopped)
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
