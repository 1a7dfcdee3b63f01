// outcome_tally.cpp: one ended episode into the counts.
#include "robot_agent/link/outcome_tally.h"

#include <cassert>

namespace vbrl {

void OutcomeTally::add(Outcome outcome) {
  assert(outcome != Outcome::kRunning && "an episode that still runs has not ended");
  ++episodes;
  goals += outcome == Outcome::kGoal;
  ball_out += outcome == Outcome::kBallOut;
  robot_out += outcome == Outcome::kRobotOut;
  truncated += outcome == Outcome::kTruncated;
}

void OutcomeTally::add_cut() {
  add(Outcome::kTruncated);
  ++cut;
}

nlohmann::json OutcomeTally::to_json() const {
  return {{"episodes", episodes}, {"goals", goals}, {"ball_out", ball_out}, {"robot_out", robot_out}};
}

}  // namespace vbrl
