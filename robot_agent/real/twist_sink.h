// twist_sink.h: wheel commands as a ROS 2 robot's velocity command: geometry_msgs/msg/Twist
// (twist_drive.h's mapping), or the same in a geometry_msgs/msg/TwistStamped (stamped now, in
// the robot's base_link frame) for controllers that take that, on its cmd_vel topic, by the topic's ROS 2 name, on the robot's ROS
// domain, reliable as a base controller subscribes (ros2_topics.h). The motor watchdog decides
// when a Twist goes out: at every primitive, and the one in force again every heartbeat (the
// rate real_agent's --ros2-cmd-rate sets); a stop is the zero Twist. No ROS is needed (the names
// are rmw_cyclonedds', docs/PROTOCOL.md "ROS 2 topics"). Used by real_agent (--ros2-cmd-vel).
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "robot_agent/real/motor_sink.h"
#include "robot_agent/real/twist_drive.h"

namespace vbrl {

struct TwistSinkConfig {
  std::string topic = "/cmd_vel";  // the ROS 2 topic name
  int domain = 0;                  // the robot's ROS_DOMAIN_ID
  TwistConfig twist;               // wheel base and top speed
  bool stamped = false;            // TwistStamped instead of Twist
};

inline constexpr const char* kTwistFrame = "base_link";  // a TwistStamped's header.frame_id (REP 105's robot frame)

class TwistSink final : public MotorSink {
 public:
  // Joins the domain and creates the writer; throws MotorError naming the topic when a DDS call
  // fails, the name is not a ROS 2 topic name or the kinematics are not positive numbers.
  explicit TwistSink(const TwistSinkConfig& config);
  ~TwistSink() override;  // a last zero Twist

  void send(WheelCommand command) override;  // throws MotorError when the write fails
  void stop() noexcept override;             // the zero Twist, best effort
  const std::string& name() const override { return name_; }

  long long published() const { return published_; }  // Twists written, zero ones included

 private:
  void write(const ros2::Twist& twist);

  struct Endpoint;
  TwistSinkConfig config_;
  std::string name_;  // "ros2:<topic> (geometry_msgs/msg/Twist or TwistStamped, domain <n>)"
  std::unique_ptr<Endpoint> endpoint_;
  std::atomic<long long> published_{0};
};

}  // namespace vbrl
