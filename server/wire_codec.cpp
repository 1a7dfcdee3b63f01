// wire_codec.cpp: field by field, as docs/PROTOCOL.md lists them.
#include "common/wire_string.h"
#include "server/wire_codec.h"

namespace vbrl {

std::optional<StateMsg> decode(const vbrl_msg_StateReport& m) {
  Mode mode;
  if (m.mode == vbrl_msg_MODE_LEARN) mode = Mode::kLearn;
  else if (m.mode == vbrl_msg_MODE_EVAL) mode = Mode::kEval;
  else return std::nullopt;
  const BodyKind body = m.body == vbrl_msg_BODY_SIM ? BodyKind::kSim : m.body == vbrl_msg_BODY_REAL ? BodyKind::kReal : BodyKind::kOther;
  return StateMsg{from_wire(m.agent_id), m.episode, m.seq,      m.state, m.reward,      m.terminated,
                  m.truncated,           m.capped,  m.primitives, mode,  m.state_layout, body, {}};
}

vbrl_msg_ActionCommand action_command(const vbrl_msg_StateReport& m, int action) {
  vbrl_msg_ActionCommand cmd{};
  std::memcpy(cmd.agent_id, m.agent_id, sizeof cmd.agent_id);
  cmd.agent_id[sizeof cmd.agent_id - 1] = '\0';
  cmd.episode = m.episode;
  cmd.seq = m.seq;
  cmd.action = static_cast<std::uint8_t>(action);
  return cmd;
}

vbrl_msg_Mission mission_message(const vbrl_msg_MissionRequest& m, const MissionAnswer& mission) {
  vbrl_msg_Mission out{};
  std::memcpy(out.agent_id, m.agent_id, sizeof out.agent_id);
  out.agent_id[sizeof out.agent_id - 1] = '\0';
  out.episode = m.episode;
  out.stage = static_cast<std::uint16_t>(mission.stage);
  out.difficulty = mission.difficulty;
  out.robot_x = mission.start.robot.x;
  out.robot_y = mission.start.robot.y;
  out.robot_heading_deg = mission.start.robot.heading_deg;
  out.ball_x = mission.start.ball_x;
  out.ball_y = mission.start.ball_y;
  return out;
}

}  // namespace vbrl
