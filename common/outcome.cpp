// outcome.cpp: the names of outcome.h's episode ends.
#include "common/outcome.h"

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

}  // namespace vbrl
