// body.h: what a robot's body is to the agent loop: it holds a wheel command for one
// primitive and then shows the camera's next frame, already reduced to image features.
// The simulated body (sim_body.h: world, camera projection or drawn image, blob detector)
// and the real one (real_body.h: frame source, blob detector, motor sink) sit behind it,
// so the action repeater (action_repeater.h), which turns frames into states and decides
// when an action is done, cannot tell them apart.
#pragma once

#include <optional>

#include "common/action_space.h"
#include "common/image_features.h"
#include "common/outcome.h"
#include "common/pose.h"

namespace vbrl {

// One frame after a primitive.
struct Sight {
  ImageFeatures features;          // the ball and the goal as the camera saw them (image pixels)
  // Seconds the command was held before this frame, for dead reckoning; absent: one
  // nominal primitive (OdometryConfig::primitive_s, 1/30 s).
  std::optional<double> held_s;
  // How the episode stands after it. A simulated body knows (goal, ball out, robot out,
  // 60 s); a real one says kRunning until its run ends (kTruncated: end of video, the
  // operator's signal, the duration).
  Outcome outcome = Outcome::kRunning;
  // The robot's own motion since the last frame as its odometry measured it (field units, its
  // frame at the last frame); absent: the dead reckoning follows the command for held_s.
  std::optional<OwnMotion> moved;
};

class Body {
 public:
  virtual ~Body() = default;
  // Holds `command` for one primitive, then returns the frame that follows it.
  virtual Sight primitive(const WheelCommand& command) = 0;
};

}  // namespace vbrl
