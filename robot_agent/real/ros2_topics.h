// ros2_topics.h: how a ROS 2 robot's topics look on the DDS wire, as rmw_cyclonedds maps them
// (docs/PROTOCOL.md "ROS 2 topics"): the DDS topic of a ROS 2 name, the generated types
// (idl/ros2, vbrl_ros2_wire) as dds.h readers and writers take them, and the QoS ROS 2's own
// profiles give each topic. Used by the ROS 2 camera (ros2_camera.h), the Twist sink
// (twist_sink.h) and robot_emulator --ros2 (emulator/ros2_robot.h).
#pragma once

#include <string>

#include "common/dds.h"
#include "ros2_types.h"

namespace vbrl::dds {
template <> struct TypeTraits<sensor_msgs_msg_dds__Image_> {
  static const dds_topic_descriptor_t* descriptor() { return &sensor_msgs_msg_dds__Image__desc; }
};
template <> struct TypeTraits<sensor_msgs_msg_dds__CompressedImage_> {
  static const dds_topic_descriptor_t* descriptor() { return &sensor_msgs_msg_dds__CompressedImage__desc; }
};
template <> struct TypeTraits<geometry_msgs_msg_dds__Twist_> {
  static const dds_topic_descriptor_t* descriptor() { return &geometry_msgs_msg_dds__Twist__desc; }
};
template <> struct TypeTraits<geometry_msgs_msg_dds__TwistStamped_> {
  static const dds_topic_descriptor_t* descriptor() { return &geometry_msgs_msg_dds__TwistStamped__desc; }
};
template <> struct TypeTraits<nav_msgs_msg_dds__Odometry_> {
  static const dds_topic_descriptor_t* descriptor() { return &nav_msgs_msg_dds__Odometry__desc; }
};
}  // namespace vbrl::dds

namespace vbrl::ros2 {

using Image = sensor_msgs_msg_dds__Image_;
using CompressedImage = sensor_msgs_msg_dds__CompressedImage_;
using Twist = geometry_msgs_msg_dds__Twist_;
using TwistStamped = geometry_msgs_msg_dds__TwistStamped_;  // Header and Twist (ROS 2 Jazzy's default cmd_vel for some controllers)
using Odometry = nav_msgs_msg_dds__Odometry_;

// A ROS domain id is a DDS domain id; ROS 2 uses 0..232 (on Linux 0..101 and 215..232 keep
// clear of the ephemeral ports with the default port mapping, as ROS 2's docs say).
inline constexpr int kMaxDomain = 232;

// The DDS topic of a fully qualified ROS 2 topic name: "/camera/image_raw" -> "rt/camera/image_raw".
// A name without its leading '/' is taken as relative to the root namespace. Throws
// std::invalid_argument saying why when `name` is not a valid ROS 2 topic name (empty, a token
// that is empty or starts with a digit, a character other than letters, digits, '_' and '/',
// "__", or a '~' or '{' substitution, which only a ROS node could resolve).
std::string dds_topic(const std::string& name);

// Sensor data (rmw_qos_profile_sensor_data, what ROS 2 cameras publish with): best effort,
// because a late frame is worthless and a retransmission only delays the next one; volatile;
// keep last 1 on our side, because only the newest frame is ever used. A best-effort reader
// matches a camera's best-effort and reliable writers alike.
dds::Qos sensor_data_qos();

// The stamp of a message sent now: the system clock, as ROS 2's default time source.
builtin_interfaces_msg_dds__Time_ stamp_now();

// Commands (cmd_vel) and odometry: reliable, because ROS 2's default profile, which a
// robot's base controller subscribes with, is reliable, and a reliable reader matches no
// best-effort writer; volatile (the default profile's), so a controller that starts later is
// not driven by an old command; keep last 1, because only the newest command stands.
dds::Qos command_qos();

}  // namespace vbrl::ros2
