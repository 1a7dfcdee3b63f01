// motor_sink.h: where a real robot's wheel commands go, behind one interface: motor lines over
// a serial port or a socket (line_motor_sink.h) or a ROS 2 robot's velocity command topic
// (twist_sink.h). The motor watchdog (motor_watchdog.h) is the one caller: it sends a command
// every primitive, repeats the one in force as a heartbeat and stops the wheels whenever
// anything fails. real_agent's body (real_body.h) picks the sink.
#pragma once

#include <stdexcept>
#include <string>

#include "common/action_space.h"

namespace vbrl {

struct MotorError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MotorSink {
 public:
  virtual ~MotorSink() = default;
  virtual void send(WheelCommand command) = 0;  // throws MotorError when the sink fails
  virtual void stop() noexcept = 0;             // best effort: both wheels stopped
  virtual const std::string& name() const = 0;
};

}  // namespace vbrl
