// line_motor_sink.h: wheel commands as motor lines (motor_line.h) to a serial port or a socket.
//
// Protocol (documented in README "Driving a real robot"; the grammar in motor_line.h): one ASCII
// line per action primitive, "M <left> <right>\n", each of left / right one of F (forward), S (stop),
// B (back), for example "M F B\n" = spin right. The robot applies a line until the next
// one; vbrl sends a line every primitive (1/30 s) and "M S S\n" when it stops or loses the
// camera or the server. Sinks:
//   /dev/ttyUSB0 (any path under /dev/): a serial port, 115200 baud 8N1, raw;
//   udp://HOST:PORT: one datagram per line; tcp://HOST:PORT: a byte stream of lines.
#pragma once

#include "robot_agent/real/motor_line.h"
#include "robot_agent/real/motor_sink.h"

namespace vbrl {

class LineMotorSink final : public MotorSink {
 public:
  explicit LineMotorSink(const std::string& sink);  // throws MotorError naming the sink
  ~LineMotorSink() override;
  LineMotorSink(const LineMotorSink&) = delete;
  LineMotorSink& operator=(const LineMotorSink&) = delete;

  void send(WheelCommand command) override;  // throws MotorError when the sink fails
  void stop() noexcept override;             // best effort "M S S"
  const std::string& name() const override { return name_; }

 private:
  std::string name_;
  int fd_ = -1;
};

}  // namespace vbrl
