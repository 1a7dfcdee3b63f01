// action_repeater.cpp: frames to states, and what one repeated action amounted to.
#include "robot_agent/link/action_repeater.h"

namespace vbrl {

ActionRepeater::ActionRepeater(const DiscretiserConfig& discretiser, const CameraConfig& camera, int repeat_cap)
    : discretiser_(discretiser, camera), repeat_cap_(repeat_cap) {}

int ActionRepeater::begin(const ImageFeatures& first) {
  discretiser_.reset();
  state_ = discretiser_.index(first);
  return state_;
}

// The memory of lost objects follows the robot's own motion first (measured, or else the
// command's), then the frame updates it.
void ActionRepeater::see(const WheelCommand& command, const Sight& sight) {
  if (sight.moved) discretiser_.move(*sight.moved, command, sight.held_s);
  else if (sight.held_s) discretiser_.move(command, *sight.held_s);
  else discretiser_.move(command);
  state_ = discretiser_.index(sight.features);
}

ActionResult ActionRepeater::result(ActionResult r, Outcome outcome, int before) const {
  r.state = state_;
  r.outcome = outcome;
  if (discretiser_.goalie()) {  // a goalkeeper's episode ends with the shooter's, whatever ended it
    r.reward = outcome == Outcome::kRunning ? 0.0 : keeper_reward(outcome);
    r.terminated = outcome != Outcome::kRunning;
  } else {
    r.reward = outcome == Outcome::kRunning ? 0.0 : shooter_reward(outcome);
    r.terminated = outcome == Outcome::kGoal || outcome == Outcome::kBallOut || outcome == Outcome::kRobotOut;
    r.truncated = outcome == Outcome::kTruncated;
  }
  r.capped = outcome == Outcome::kRunning && state_ == before;
  return r;
}

}  // namespace vbrl
