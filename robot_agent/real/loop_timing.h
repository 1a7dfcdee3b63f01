// loop_timing.h: what a real robot's loop costs, as real_agent shows it on the console: per
// window of a few seconds, frames per second, each frame's age when the agent took it, the
// vision time per frame (blob detection) and the server's round trip (report -> answer),
// mean and max, milliseconds. Also the optional per-frame CSV (real_agent --frames-csv) with
// the paper's Table 1 quantities: what the camera saw of ball and goal, the state, the action.
#pragma once

#include <chrono>
#include <fstream>
#include <string>

#include "common/image_features.h"
#include "common/state_layout.h"

namespace vbrl {

// Mean and max of one quantity over a window, milliseconds.
struct MsStat {
  double sum_ms = 0, max_ms = 0;
  long long n = 0;
  void add(double ms) {
    sum_ms += ms;
    max_ms = ms > max_ms ? ms : max_ms;
    ++n;
  }
  double mean_ms() const { return n ? sum_ms / double(n) : 0.0; }
};

class LoopTiming {
 public:
  using Clock = std::chrono::steady_clock;
  explicit LoopTiming(double every_s) : every_s_(every_s) {}

  void frame(double age_ms, double vision_ms) {
    age_.add(age_ms);
    vision_.add(vision_ms);
  }
  void round_trip(double ms) { rtt_.add(ms); }
  // The window's line when it is over (then a new window starts), else empty.
  std::string line_if_due(Clock::time_point now = Clock::now());

 private:
  double every_s_;
  Clock::time_point window_start_ = Clock::now();
  MsStat age_, vision_, rtt_;
};

// One CSV row per frame: t_s, frame, the ball's and goal's blob (visible, centroid x/y px,
// area px^2), the frame's state (index and label), the action in force, age and vision ms.
class FrameLog {
 public:
  FrameLog(const std::string& path, const StateLayout& layout);  // throws std::runtime_error naming the file
  void row(double t_s, long long frame, const ImageFeatures& seen, int state, int action, double age_ms, double vision_ms);

 private:
  std::ofstream out_;
  StateLayout layout_;
};

}  // namespace vbrl
