// ros2_status.h: qserver's status as a ROS 2 topic, /vbrl/status (DDS topic rt/vbrl/status, type
// vbrl_msgs::msg::dds_::Status_, as rmw_cyclonedds names vbrl_msgs/msg/Status), so that
// `ros2 topic echo /vbrl/status` and rqt on the robot's network show what the server learns.
// The message is vbrl's own .msg (idl/ros2/vbrl_msgs/msg/Status.msg), generated like the robot's
// types (idl/ros2/CMakeLists.txt); each sample is the ServerStatus sample qserver publishes on
// vbrl/status at the same moment, with the layouts' names added. No ROS is installed or linked.
// Owned by server_node.h, which publishes through it wherever it publishes ServerStatus.
//
// Domain: qserver's own participant (its DDS domain, and its security: a secured qserver's
// status is for secured readers only) unless ros2_domain names another: then an unsecured
// participant of its own on that domain (a robot's ROS_DOMAIN_ID, where plain ROS 2 nodes
// read it). docs/PROTOCOL.md "ROS 2 topics".
#pragma once

#include <optional>

#include "common/dds.h"
#include "ros2_types.h"
#include "vbrl.h"

namespace vbrl::dds {
template <> struct TypeTraits<vbrl_msgs_msg_dds__Status_> {
  static const dds_topic_descriptor_t* descriptor() { return &vbrl_msgs_msg_dds__Status__desc; }
};
}  // namespace vbrl::dds

namespace vbrl {

inline constexpr const char* kRos2StatusTopic = "rt/vbrl/status";  // ROS 2's /vbrl/status

class Ros2Status {
 public:
  // server: qserver's participant, on server_domain. Throws dds::DdsError naming the call.
  Ros2Status(const dds::Participant& server, int server_domain, std::optional<int> ros2_domain);
  // Writes `status` as a vbrl_msgs/msg/Status stamped now (wall clock). Throws dds::DdsError.
  void publish(const vbrl_msg_ServerStatus& status) const;
  int domain() const { return domain_; }

 private:
  std::optional<dds::Participant> own_;  // only for a ros2_domain other than the server's; unsecured
  int domain_;
  // Reliable, transient-local, keep last 1: the newest status stands (as vbrl/status), and a
  // `ros2 topic echo` started later gets it at once; a best-effort or volatile subscriber (the
  // default profile) matches it too.
  dds::Writer<vbrl_msgs_msg_dds__Status_> writer_;
};

}  // namespace vbrl
