// outcome.h: how a robot's episode stands after a primitive, the one vocabulary of episode ends
// shared by the simulator (sim_world.h judges it from the true poses), the real robot (a
// referee calls it: referee_call.h), the agent loop (body.h, action_repeater.h) and the
// evaluation (trainer/spec_evaluation.h). The end rules are docs/EVALUATION.md's.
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

}  // namespace vbrl
