// twist_sink.cpp: the cmd_vel writer.
#include "robot_agent/real/twist_sink.h"

#include <optional>

namespace vbrl {

struct TwistSink::Endpoint {
  explicit Endpoint(const TwistSinkConfig& c) : participant(c.domain, std::nullopt),
      writer(participant, ros2::dds_topic(c.topic).c_str(), ros2::command_qos()) {}
  dds::Participant participant;  // unsecured: a ROS 2 robot's domain is not vbrl's secured one
  dds::Writer<ros2::Twist> writer;
};

TwistSink::TwistSink(const TwistSinkConfig& config) : config_(config) {
  name_ = "ros2:" + config.topic + " (geometry_msgs/msg/Twist, domain " + std::to_string(config.domain) + ")";
  try {
    check_twist_config(config.twist);
    endpoint_ = std::make_unique<Endpoint>(config);
  } catch (const std::exception& e) {  // a bad name or kinematics (std::invalid_argument), a DDS call (DdsError)
    throw MotorError("motor sink " + name_ + ": " + e.what());
  }
}

TwistSink::~TwistSink() { stop(); }

void TwistSink::write(const ros2::Twist& twist) {
  try {
    endpoint_->writer.write(twist);
    ++published_;
  } catch (const dds::DdsError& e) {
    throw MotorError("motor sink " + name_ + ": " + e.what());
  }
}

void TwistSink::send(WheelCommand command) { write(twist_for(command, config_.twist)); }

void TwistSink::stop() noexcept {
  try {
    write(ros2::Twist{});
  } catch (const MotorError&) {
  }
}

}  // namespace vbrl
