// frame_grabber.h: a real camera's frames, read on a thread of their own so that the agent
// always gets the newest frame, never one that waited in a buffer (while the server was
// away, say), and so that a camera that stalls is noticed by the clock rather than by a read
// that never returns. It keeps one frame, the latest, with the time it arrived; a file is
// read at its replay pace. Each frame's arrival is also told to a callback (the motor
// watchdog, motor_watchdog.h). Used by real_body.cpp.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>

#include "robot_agent/real/frame_source.h"

namespace vbrl {

class FrameGrabber {
 public:
  using Clock = std::chrono::steady_clock;
  struct Frame {
    cv::Mat bgr;
    Clock::time_point arrived;
    long long number = 0;  // 1 for the first frame of the source
  };
  enum class Got { kFrame, kEnded, kStalled };

  // Reads `source` (owned from now on), a file at `replay_fps` frames per second (0: its own
  // rate, 30 when it names none); on_frame runs on the grabber's thread at each frame's arrival.
  // A live source that stops delivering is opened again, after 0.1 s, then 0.2, 0.4 ... at most
  // 2 s apart, for up to `reconnect_s` seconds; then it has ended.
  FrameGrabber(std::unique_ptr<FrameSource> source, double replay_fps, double reconnect_s, std::function<void()> on_frame);
  ~FrameGrabber();  // stops reading; a read that never returns is left to the process's exit
  FrameGrabber(const FrameGrabber&) = delete;
  FrameGrabber& operator=(const FrameGrabber&) = delete;

  // The newest frame after the last one taken: waits up to `stall` for it. A frame older than
  // `max_age` when taken is dropped and a newer one waited for. kEnded: the source ended (a
  // file's end, or a live stream that closed); kStalled: no frame within `stall`.
  Got next(Frame& out, Clock::duration max_age, Clock::duration stall);
  long long dropped_stale() const;  // frames never handed out: too old, or overtaken by a newer one
  long long reconnects() const;     // times a live source was opened again and delivered
  long long refused() const;        // samples the source refused as no usable image (frame_source.h)

 private:
  struct Shared;  // what the thread and the object share; outlives a detached thread
  static void read_frames(const std::shared_ptr<Shared>& s);  // the thread
  static bool reconnect(const std::shared_ptr<Shared>& s, cv::Mat& bgr);
  static bool reopen_until(const std::shared_ptr<Shared>& s, cv::Mat& bgr, Clock::time_point give_up, std::chrono::milliseconds wait);
  std::shared_ptr<Shared> shared_;
  std::thread thread_;
};

}  // namespace vbrl
