// refereed_body.h: the real body (real_body.h) with the referee's word on how the episode
// stands. A real robot has no goal sensor, so the referee (referee_listener.h) ends its
// episodes: an ending call heard after a primitive ends the action in progress with that
// call's outcome; "ready" in mid-episode (the robot was placed again) ends it truncated, and
// call() tells the loop which call it was. Without a referee it is the real body as it is.
// Used by real_loop.h.
#pragma once

#include <optional>

#include "robot_agent/link/body.h"
#include "robot_agent/referee/referee_listener.h"

namespace vbrl {

class RefereedBody final : public Body {
 public:
  // referee may be null (no referee: episodes end only when the run does); both outlive this.
  RefereedBody(Body& body, RefereeListener* referee) : body_(body), referee_(referee) {}

  Sight primitive(const WheelCommand& command) override;

  void new_episode() { call_.reset(); }  // forgets the last episode's ending call
  // The call that ended the episode in flight; nullopt while it runs, or when it ended
  // otherwise (the camera's end, the operator's signal).
  const std::optional<RefereeSignal>& call() const { return call_; }

 private:
  Body& body_;
  RefereeListener* referee_;
  std::optional<RefereeSignal> call_;
};

}  // namespace vbrl
