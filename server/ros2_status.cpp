// ros2_status.cpp: a ServerStatus sample as a vbrl_msgs/msg/Status, written on rt/vbrl/status.
#include "server/ros2_status.h"

#include <chrono>
#include <string>
#include <vector>

#include "common/state_layout.h"

namespace vbrl {
namespace {

dds::Qos status_qos() {
  dds::Qos q;
  q.reliable().keep_last(1).transient_local();
  return q;
}

const dds::Participant& participant_for(const dds::Participant& server, std::optional<dds::Participant>& own) {
  return own ? *own : server;
}

std::string layout_name(std::uint32_t code) {
  const std::optional<StateLayout> layout = StateLayout::from_code(code);
  return layout ? layout->name() : "unknown layout " + std::to_string(code);
}

// The strings a sample points into, alive while it is written.
struct Texts {
  std::string layout;
  std::vector<std::string> role_names, role_layouts;
};

vbrl_msgs_msg_dds__RoleStatus_ role_message(const vbrl_msg_RoleStatus& r, std::string& name, std::string& layout) {
  vbrl_msgs_msg_dds__RoleStatus_ m{};
  name = r.name;
  layout = layout_name(r.state_layout);
  m.name = name.data();
  m.state_layout = layout.data();
  m.state_layout_code = r.state_layout;
  m.state_count = r.state_count;
  m.learn_episodes = r.learn_episodes;
  m.learn_goals = r.learn_goals;
  m.stage = r.stage;
  m.stage_count = r.stage_count;
  m.stage_success = r.stage_success;
  m.epsilon = r.epsilon;
  m.agents = r.agents;
  return m;
}

void stamp_now(std_msgs_msg_dds__Header_& header) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  header.stamp.sec = std::int32_t(ns / 1000000000LL);
  header.stamp.nanosec = std::uint32_t(ns % 1000000000LL);
}

}  // namespace

Ros2Status::Ros2Status(const dds::Participant& server, int server_domain, std::optional<int> ros2_domain)
    : own_(ros2_domain && *ros2_domain != server_domain ? std::optional<dds::Participant>(std::in_place, *ros2_domain, std::nullopt) : std::nullopt),
      domain_(ros2_domain.value_or(server_domain)),
      writer_(participant_for(server, own_), kRos2StatusTopic, status_qos()) {}

void Ros2Status::publish(const vbrl_msg_ServerStatus& s) const {
  vbrl_msgs_msg_dds__Status_ m{};
  std::string server_id = s.server_id, frame_id;
  Texts texts{layout_name(s.state_layout), std::vector<std::string>(s.roles._length), std::vector<std::string>(s.roles._length)};
  std::vector<vbrl_msgs_msg_dds__RoleStatus_> roles;
  for (std::uint32_t i = 0; i < s.roles._length; ++i) roles.push_back(role_message(s.roles._buffer[i], texts.role_names[i], texts.role_layouts[i]));
  stamp_now(m.header);
  m.header.frame_id = frame_id.data();
  m.server_id = server_id.data();
  m.uptime_s = s.uptime_s;
  m.learn_episodes = s.learn_episodes;
  m.learn_goals = s.learn_goals;
  m.eval_episodes = s.eval_episodes;
  m.eval_goals = s.eval_goals;
  m.updates = s.updates;
  m.stage = s.stage;
  m.stage_count = s.stage_count;
  m.stage_difficulty = s.stage_difficulty;
  m.stage_success = s.stage_success;
  m.epsilon = s.epsilon;
  m.agents = s.agents;
  m.real_agents = s.real_agents;
  m.real_episodes = s.real_episodes;
  m.real_goals = s.real_goals;
  m.rejected = s.rejected;
  m.state_layout = texts.layout.data();
  m.state_layout_code = s.state_layout;
  m.state_count = s.state_count;
  m.roles._buffer = roles.data();
  m.roles._length = m.roles._maximum = std::uint32_t(roles.size());
  m.roles._release = false;
  writer_.write(m);
}

}  // namespace vbrl
