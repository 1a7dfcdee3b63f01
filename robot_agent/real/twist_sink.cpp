// twist_sink.cpp: the cmd_vel writer.
#include "robot_agent/real/twist_sink.h"

#include <optional>
#include <string>

namespace vbrl {

// The domain and one writer, of Twist or of TwistStamped.
struct TwistSink::Endpoint {
  explicit Endpoint(const TwistSinkConfig& c) : participant(c.domain, std::nullopt) {
    const std::string topic = ros2::dds_topic(c.topic);
    if (c.stamped) stamped.emplace(participant, topic.c_str(), ros2::command_qos());
    else plain.emplace(participant, topic.c_str(), ros2::command_qos());
  }
  void write(const ros2::Twist& twist) {
    if (plain) {
      plain->write(twist);
      return;
    }
    std::string frame = kTwistFrame;
    ros2::TwistStamped t{};
    t.header.stamp = ros2::stamp_now();
    t.header.frame_id = frame.data();
    t.twist = twist;
    stamped->write(t);
  }
  dds::Participant participant;  // unsecured: a ROS 2 robot's domain is not vbrl's secured one
  std::optional<dds::Writer<ros2::Twist>> plain;
  std::optional<dds::Writer<ros2::TwistStamped>> stamped;
};

TwistSink::TwistSink(const TwistSinkConfig& config) : config_(config) {
  name_ = "ros2:" + config.topic + " (geometry_msgs/msg/" + (config.stamped ? "TwistStamped" : "Twist") + ", domain " +
          std::to_string(config.domain) + ")";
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
    endpoint_->write(twist);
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
