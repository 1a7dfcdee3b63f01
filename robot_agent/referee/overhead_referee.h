// overhead_referee.h: the referee of a fixed camera above the field (referee camera). The
// operator gives, in the camera's pixels, the field's rectangle and the goal mouth's (beyond
// the goal line, between the posts); the blob detector finds the red ball and the robot's top,
// painted blue (its "goal" blob). Per frame, during an episode:
//   goal       the ball's centre inside the goal mouth,
//   ball out   the ball's centre outside the field and not in the mouth,
//   robot out  the robot's centre outside the field,
// each only after `confirm` frames in a row (a centre within edge_px of a line counts as across it) (a single misdetection calls nothing), and time up
// after episode_time_s of frames (0: never). An object not seen calls nothing. After a call:
// ready once the ball and the robot are both on the field, out of the mouth, and neither
// moved more than still_px during the last ready_s seconds: someone has placed them.
#pragma once

#include <deque>
#include <optional>
#include <opencv2/core.hpp>

#include "common/image_features.h"
#include "robot_agent/referee/referee_call.h"

namespace vbrl {

struct OverheadRefereeConfig {
  cv::Rect2d field_px;         // the field, image pixels
  cv::Rect2d goal_px;          // the goal mouth, image pixels
  int confirm = 2;             // frames in a row an ending must be seen
  double episode_time_s = 0;   // time up after this long, seconds; 0: never
  double ready_s = 0.5;        // ball and robot still this long: ready, seconds
  double still_px = 3.0;       // ... moving at most this much, pixels
  // A centre this close to a line counts as across it: an object's pixels blur the line, and
  // the simulator (or a person) calls it the moment the centre crosses, pixels.
  double edge_px = 1.5;
};

class OverheadReferee {
 public:
  explicit OverheadReferee(const OverheadRefereeConfig& config) : config_(config) {}

  // One frame's detections at time t_s (seconds, increasing); the call it makes, if any.
  std::optional<RefereeSignal> see(const ImageFeatures& seen, double t_s);
  bool in_episode() const { return playing_; }

 private:
  struct Sample {
    double t_s;
    cv::Point2d ball, robot;
  };
  std::optional<RefereeSignal> ending(const ImageFeatures& seen, double t_s);
  bool placed(const ImageFeatures& seen, double t_s);

  OverheadRefereeConfig config_;
  bool playing_ = true;          // the run starts with the robot placed, as real_agent's does
  double episode_began_s_ = -1;  // set at the first frame of an episode
  std::optional<RefereeSignal> pending_;
  int seen_in_a_row_ = 0;
  std::deque<Sample> still_;     // frames while waiting for ready
};

}  // namespace vbrl
