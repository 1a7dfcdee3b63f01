// line_latency.h: robot_emulator's measure of the remote brain's speed as the robot feels
// it: for each camera frame sent, the wall time from the frame's last byte leaving the MJPEG
// server to the first good motor line that arrives after it (real_agent's decode, vision,
// server round trip and send, with the network both ways). A frame followed by the next one
// before any line is counted unanswered (dropped as stale by the agent, or an agent waiting
// for its server or its referee). Thread-safe: the camera thread sends, the motor thread
// receives. Milliseconds.
#pragma once

#include <chrono>
#include <mutex>
#include <vector>

namespace vbrl {

class LineLatency {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kMaxSamples = 1 << 20;  // beyond, latencies are counted but not kept

  void frame_sent(Clock::time_point t);
  void line_received(Clock::time_point t);

  struct Figures {
    long long answered = 0, unanswered = 0;
    double p50_ms = 0, p99_ms = 0, max_ms = 0;  // over the answered frames (0 when none)
  };
  Figures figures() const;

 private:
  mutable std::mutex mutex_;
  Clock::time_point last_sent_{};
  bool pending_ = false;  // the last frame sent has no line yet
  long long answered_ = 0, unanswered_ = 0;
  std::vector<double> samples_ms_;
};

}  // namespace vbrl
