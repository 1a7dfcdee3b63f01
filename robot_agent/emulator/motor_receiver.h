// motor_receiver.h: robot_emulator's motor controller input: the motor lines of motor_line.h
// ("M <L> <R>\n") over UDP on loopback (one datagram per line, as motor_sink.h sends them)
// and, optionally, over a pseudo-terminal that real_agent opens as a serial device. Only an
// exact line is applied; a malformed, truncated or oversized one (a datagram that is not
// exactly one line, bytes of a pty line beyond kMaxLineBytes before its LF) is counted and
// ignored. The receiver's own thread reads both; the emulator asks for the line in force.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/action_space.h"

namespace vbrl {

struct MotorInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MotorReceiver {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kMaxLineBytes = 64;  // a pty line longer than this is oversized

  using LineHook = std::function<void(Clock::time_point)>;  // called on the receiver's thread
  // udp_port 0: a free port the kernel picks. with_pty: also open a pseudo-terminal. on_line,
  // when given, hears each good line arrive (line_latency.h). Throws MotorInputError saying
  // which input could not be opened.
  MotorReceiver(int udp_port, bool with_pty, LineHook on_line = {});
  ~MotorReceiver();
  MotorReceiver(const MotorReceiver&) = delete;
  MotorReceiver& operator=(const MotorReceiver&) = delete;

  int udp_port() const { return udp_port_; }
  const std::string& pty_path() const { return pty_path_; }  // empty without a pty

  struct InForce {
    WheelCommand command{MotorCommand::kStop, MotorCommand::kStop};
    Clock::time_point received{};  // when the last good line came; epoch: none yet
  };
  InForce in_force() const;
  long long applied() const { return applied_; }
  long long bad() const { return bad_; }

 private:
  void receive();
  void read_udp();
  void read_pty();
  void line(std::string_view text);  // one candidate line: applied or counted bad

  int udp_fd_ = -1, pty_master_ = -1, pty_slave_ = -1;
  int udp_port_ = 0;
  std::string pty_path_;
  std::string pty_partial_;   // bytes of the pty line so far
  bool pty_oversized_ = false;  // the current pty line passed kMaxLineBytes: bad at its LF
  mutable std::mutex mutex_;
  InForce in_force_;
  LineHook on_line_;
  std::atomic<long long> applied_{0}, bad_{0};
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace vbrl
