// outcome.h: how a robot's episode stands after a primitive, the one vocabulary of episode ends
// shared by the simulator (sim_world.h judges it from the true poses), the real robot (a
// referee calls it: referee_call.h), the agent loop (body.h, action_repeater.h) and the
// evaluation (trainer/spec_evaluation.h), and the rewards each role takes from it. The end rules
// are docs/EVALUATION.md's.
#pragma once

namespace vbrl {

enum class Outcome {
  kRunning,
  kGoal,       // the ball centre crossed the goal line between the posts: reward 1
  kBallOut,    // the ball centre left the field anywhere else
  kRobotOut,   // the robot centre left the field
  kTruncated,  // 1800 primitives (60 s) without an end
};

// "running", "goal", "ball_out", "robot_out", "truncated": the names logs and JSON use.
const char* outcome_name(Outcome o);

// The rewards of an episode's end, in [0, 1]. The shooter's: 1 for a goal. The goalkeeper's
// (issue 29; docs/DESIGN.md "The learning goalkeeper"), for the shooter's episode ending in
// `shooter_outcome`: 1 when it ends without a goal for a reason the keeper caused or outlasted:
// the ball out (a block or a deflection sends it out; so does a miss, which a keeper in the
// way forces) and the time up (60 s without a goal); 0 for a goal and for the shooter leaving
// the field (its own error, which no keeper move on the goal line causes). Not for kRunning
// (std::invalid_argument).
double shooter_reward(Outcome o);
double keeper_reward(Outcome shooter_outcome);

}  // namespace vbrl
