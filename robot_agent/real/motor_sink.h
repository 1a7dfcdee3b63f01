// motor_sink.h: where a real robot's wheel commands go, and the motor protocol they use.
//
// Protocol (documented in README "Driving a real robot"; the grammar in motor_line.h): one ASCII
// line per action primitive, "M <left> <right>\n", each of left / right one of F (forward), S (stop),
// B (back), for example "M F B\n" = spin right. The robot applies a line until the next
// one; vbrl sends a line every primitive (1/30 s) and "M S S\n" when it stops or loses the
// camera or the server. Sinks:
//   /dev/ttyUSB0 (any path under /dev/): a serial port, 115200 baud 8N1, raw;
//   udp://HOST:PORT: one datagram per line; tcp://HOST:PORT: a byte stream of lines.
#pragma once

#include <stdexcept>
#include <string>

#include "common/action_space.h"
#include "robot_agent/real/motor_line.h"

namespace vbrl {

struct MotorError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MotorSink {
 public:
  explicit MotorSink(const std::string& sink);  // throws MotorError naming the sink
  ~MotorSink();
  MotorSink(const MotorSink&) = delete;
  MotorSink& operator=(const MotorSink&) = delete;

  void send(WheelCommand command);  // throws MotorError when the sink fails
  void stop() noexcept;             // best effort "M S S"
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  int fd_ = -1;
};

}  // namespace vbrl
