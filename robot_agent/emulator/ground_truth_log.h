// ground_truth_log.h: robot_emulator --log FILE.csv, one row per emulated frame: what no
// agent can see, to hold a run's behaviour against (columns in the header row):
//   t_s          emulated seconds since the emulator started (or its first client, --wait-client)
//                at the end of the frame's primitives: the time of the world it shows
//   episode      1, 2, ...
//   robot_x, robot_y, robot_heading_deg   the true pose (field units, degrees)
//   ball_x, ball_y                        the true ball centre (field units)
//   true_state   the state index of the noise-free geometric view (emulated_field.h)
//   motor        the motor line in force, as "M L R" (the watchdog's stop included)
//   outcome      running, goal, ball_out, robot_out or truncated
//   sent         1 when the frame was queued for the camera stream, 0 dropped or stalled
#pragma once

#include <fstream>
#include <string>

#include "common/action_space.h"
#include "robot_agent/emulator/emulated_field.h"

namespace vbrl {

class GroundTruthLog {
 public:
  explicit GroundTruthLog(const std::string& path);  // throws std::runtime_error naming the file
  void row(double t_s, const EmulatedField& field, WheelCommand in_force, bool sent);

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace vbrl
