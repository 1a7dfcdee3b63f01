// agent_link.cpp: the numbering and matching rules of docs/PROTOCOL.md, agent side.
#include "robot_agent/link/agent_link.h"

#include <spdlog/spdlog.h>

#include <cstring>
#include <stdexcept>

#include "common/action_space.h"
#include "common/dds.h"
#include "common/wire_string.h"
#include "robot_agent/link/agent_id.h"

namespace vbrl {

AgentLink::AgentLink(const AgentLinkConfig& config) : config_(config) {
  rename(config.agent_id);
  to_wire(report_.reply_partition, config.reply_partition);
  to_wire(request_.reply_partition, config.reply_partition);
  to_wire(report_.role, config.role);
  to_wire(request_.role, config.role);
  report_.body = std::uint8_t(config.body);
  report_.state_layout = config.layout.code();
  report_.mode = static_cast<std::uint8_t>(config.mode);
}

void AgentLink::rename(const std::string& agent_id) {
  if (agent_id.empty() || agent_id.size() >= sizeof report_.agent_id) {
    throw std::invalid_argument("agent id '" + agent_id + "' must have 1 to 63 characters");
  }
  config_.agent_id = agent_id;
  to_wire(report_.agent_id, agent_id);
  to_wire(request_.agent_id, agent_id);
  unanswered_resends_ = 0;
}

bool AgentLink::opening_unanswered() const {
  const bool opening = waiting_ == Waiting::kMission || (waiting_ == Waiting::kAction && report_.seq == 0);
  return opening && unanswered_resends_ >= kResendsBeforeFreshId;
}

const vbrl_msg_MissionRequest& AgentLink::request_mission(std::uint32_t episode, Clock::time_point now) {
  request_.episode = episode;
  unanswered_resends_ = 0;
  waiting_ = Waiting::kMission;
  sent_at_ = now;
  return request_;
}

bool AgentLink::mine(const char* agent_id) const {
  return std::strncmp(agent_id, report_.agent_id, sizeof report_.agent_id) == 0;
}

std::optional<StartConfig> AgentLink::take_mission(const vbrl_msg_Mission& m) {
  if (waiting_ != Waiting::kMission || m.episode != request_.episode || !mine(m.agent_id)) return std::nullopt;
  waiting_ = Waiting::kNothing;
  StartConfig start;
  start.robot = {m.robot_x, m.robot_y, m.robot_heading_deg};
  start.ball_x = m.ball_x;
  start.ball_y = m.ball_y;
  return start;
}

const vbrl_msg_StateReport& AgentLink::open(std::uint32_t episode, int first_state, Clock::time_point now) {
  report_.episode = episode;
  report_.seq = 0;
  report_.state = first_state;
  report_.reward = 0.0;
  report_.terminated = report_.truncated = report_.capped = false;
  report_.primitives = 0;
  unanswered_resends_ = 0;
  waiting_ = Waiting::kAction;
  sent_at_ = now;
  return report_;
}

AgentLink::Taken AgentLink::take_action(const vbrl_msg_ActionCommand& a) {
  if (waiting_ != Waiting::kAction || a.episode != report_.episode || a.seq != report_.seq || !mine(a.agent_id)) return {};
  waiting_ = Waiting::kNothing;
  if (!valid_action_index(a.action)) {
    ++bad_actions_;
    spdlog::warn("agent {}: action {} out of range answered episode {} seq {}; the episode ends", config_.agent_id, a.action,
                 a.episode, a.seq);
    return {Answered::kOutOfRange, -1};
  }
  return {Answered::kAction, a.action};
}

const vbrl_msg_StateReport& AgentLink::end_episode(Clock::time_point now) {
  ActionResult r;
  r.state = report_.state;
  r.truncated = true;
  return report(r, now);
}

const vbrl_msg_StateReport& AgentLink::report(const ActionResult& r, Clock::time_point now) {
  report_.seq += 1;
  report_.state = r.state;
  report_.reward = r.reward;
  report_.terminated = r.terminated;
  report_.truncated = r.truncated;
  report_.capped = r.capped;
  report_.primitives = r.primitives;
  unanswered_resends_ = 0;
  const bool ended = r.terminated || r.truncated;
  waiting_ = ended ? Waiting::kNothing : Waiting::kAction;
  sent_at_ = now;
  return report_;
}

bool AgentLink::overdue(Clock::time_point now) const {
  return waiting_ != Waiting::kNothing && now - sent_at_ >= std::chrono::duration<double>(config_.resend_after_s);
}

}  // namespace vbrl
