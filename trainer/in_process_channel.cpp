// in_process_channel.cpp: qserver's decode -> Learner -> encode, without the network.
#include "trainer/in_process_channel.h"

#include "common/wire_string.h"
#include "server/wire_codec.h"

namespace vbrl {

std::optional<vbrl_msg_ActionCommand> InProcessChannel::send(const vbrl_msg_StateReport& report) {
  const std::optional<StateMsg> m = decode(report);
  if (!m) return std::nullopt;
  const Answer a = learner_.on_state(*m);
  if (!a.action) return std::nullopt;
  return action_command(report, *a.action);
}

std::optional<vbrl_msg_Mission> InProcessChannel::send(const vbrl_msg_MissionRequest& request) {
  const auto mission = learner_.on_mission_request(from_wire(request.agent_id), request.episode, nullptr);
  if (!mission) return std::nullopt;
  return mission_message(request, *mission);
}

}  // namespace vbrl
