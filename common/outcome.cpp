// outcome.cpp: the names and rewards of outcome.h's episode ends.
#include "common/outcome.h"

#include <stdexcept>

namespace vbrl {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kGoal: return "goal";
    case Outcome::kBallOut: return "ball_out";
    case Outcome::kRobotOut: return "robot_out";
    case Outcome::kTruncated: return "truncated";
  }
  return "unknown";
}

double shooter_reward(Outcome o) {
  if (o == Outcome::kRunning) throw std::invalid_argument("shooter_reward: the episode has not ended");
  return o == Outcome::kGoal ? 1.0 : 0.0;
}

double keeper_reward(Outcome shooter_outcome) {
  switch (shooter_outcome) {
    case Outcome::kBallOut:
    case Outcome::kTruncated: return 1.0;
    case Outcome::kGoal:
    case Outcome::kRobotOut: return 0.0;
    case Outcome::kRunning: break;
  }
  throw std::invalid_argument("keeper_reward: the shooter's episode has not ended");
}

}  // namespace vbrl
