// motor_watchdog.h: the one way a real robot's motors are driven, with a thread of its own
// that stops them when anything fails, whatever the control loop is doing. A drive command
// goes out only while the robot is healthy: a camera frame arrived within frame_timeout and no
// unusable image came after it (frame_refused), the server answered the report in flight
// within answer_timeout, the server is not lost (watch_server: its DDS liveliness, so a killed
// server stops the motors mid-action, before any answer is due), and nothing tripped it (the
// operator's signal, an error). The thread checks every period_s and sends "M S S" the
// moment one of these fails; it repeats the line in force every heartbeat_s, so a robot
// whose own watchdog stops it when lines stop (docs/PROTOCOL.md, "Motor lines") runs on only
// while this process is alive and healthy. Used by real_body.cpp and real_loop.cpp.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "robot_agent/real/motor_sink.h"

namespace vbrl {

struct WatchdogConfig {
  double frame_timeout_s = 0.09;   // no frame for this long: stop (with period_s, within 0.1 s)
  double answer_timeout_s = 0.5;   // the report in flight unanswered for this long: stop
  double heartbeat_s = 0.1;        // the line in force is sent again at least this often
  double period_s = 0.005;         // how often the thread looks
  const std::atomic<bool>* stop_signal = nullptr;  // the operator's SIGINT / SIGTERM
};

class MotorWatchdog {
 public:
  using Clock = std::chrono::steady_clock;
  MotorWatchdog(MotorSink& sink, const WatchdogConfig& config);
  ~MotorWatchdog();  // stops the thread; the motors get "M S S"
  MotorWatchdog(const MotorWatchdog&) = delete;
  MotorWatchdog& operator=(const MotorWatchdog&) = delete;

  void drive(WheelCommand command);  // sent at once if healthy, "M S S" if not; throws MotorError
  void stop();                       // "M S S" now; held until the next drive()
  void trip();                       // a failure: "M S S" now, and every drive() from now on is a stop
  void frame_arrived();              // from the frame grabber's thread
  // From the frame grabber's thread: the camera sent an image that is no usable frame (a ROS 2
  // camera's, ros2_image.h). A stop now, and every drive() is one until the next frame arrives.
  void frame_refused();
  void report_sent();                // a report now waits for its answer
  void answered();                   // ... and has it
  // From now on the motors stop while server_lost() is true (asked every period_s, from this
  // thread too; thread-safe, cheap). An empty function stops asking: call it before whatever
  // server_lost uses is destroyed.
  void watch_server(std::function<bool()> server_lost);

  long long watchdog_stops() const { return watchdog_stops_; }  // stops the thread itself sent

 private:
  bool healthy_locked(Clock::time_point now) const;
  void write_locked(WheelCommand command);
  void watch();

  MotorSink& sink_;
  WatchdogConfig config_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  WheelCommand line_{MotorCommand::kStop, MotorCommand::kStop};  // the line in force
  bool tripped_ = false, awaiting_ = false, quitting_ = false;
  bool refused_ = false;  // the camera's last image was refused: no drive until a frame arrives
  std::function<bool()> server_lost_;  // empty: not asked
  Clock::time_point last_frame_ = Clock::now(), report_at_, written_at_;
  std::atomic<long long> watchdog_stops_{0};
  std::thread thread_;  // last: it uses everything above
};

}  // namespace vbrl
