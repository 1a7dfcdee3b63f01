// wire_codec.h: the server's side of the wire types (idl/vbrl.idl): a StateReport decoded
// into the Learner's StateMsg, and the Learner's answers encoded as the ActionCommand and
// Mission the server publishes. Used by qserver (server_node.cpp) and by the in-process
// channel (trainer/in_process_channel.h), so both hear and answer agents alike.
#pragma once

#include <cstring>
#include <optional>
#include <string>

#include "common/wire_string.h"
#include "server/learner.h"
#include "server/state_report.h"
#include "vbrl.h"

namespace vbrl {

// nullopt when the mode byte names neither MODE_LEARN nor MODE_EVAL (RejectReason::kUnknownMode).
std::optional<StateMsg> decode(const vbrl_msg_StateReport& m);
// The command answering report `m` with `action` (0..8).
vbrl_msg_ActionCommand action_command(const vbrl_msg_StateReport& m, int action);
// The mission answering request `m`.
vbrl_msg_Mission mission_message(const vbrl_msg_MissionRequest& m, const MissionAnswer& mission);

}  // namespace vbrl
