// line_latency.cpp: frame-sent to motor-line latencies and their percentiles (line_latency.h).
#include "robot_agent/emulator/line_latency.h"

#include <algorithm>

#include "common/percentile.h"

namespace vbrl {

void LineLatency::frame_sent(Clock::time_point t) {
  std::lock_guard lock(mutex_);
  if (pending_) ++unanswered_;
  last_sent_ = t;
  pending_ = true;
}

void LineLatency::line_received(Clock::time_point t) {
  std::lock_guard lock(mutex_);
  if (!pending_) return;  // a repeat line for a frame already answered, or before any frame
  pending_ = false;
  ++answered_;
  if (samples_ms_.size() < kMaxSamples) samples_ms_.push_back(std::chrono::duration<double, std::milli>(t - last_sent_).count());
}

LineLatency::Figures LineLatency::figures() const {
  std::vector<double> s;
  Figures f;
  {
    std::lock_guard lock(mutex_);
    s = samples_ms_;
    f.answered = answered_;
    f.unanswered = unanswered_;
  }
  if (s.empty()) return f;
  std::sort(s.begin(), s.end());
  f.p50_ms = percentile(s, 50);
  f.p99_ms = percentile(s, 99);
  f.max_ms = s.back();
  return f;
}

}  // namespace vbrl
