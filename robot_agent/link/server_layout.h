// server_layout.h: the server an agent attaches to, and the state layout it discretises in.
// Every qserver publishes a vbrl/status sample (transient-local, so a new agent gets it at
// once) naming itself (server_id) and its layout. The agent attaches to the server named by
// --server, or to the first one it hears; from then on it takes actions and missions only
// from that server's participant (agent_channel.h), so no other peer can steer its robot. The
// layout is the server's for "auto", else the named layout or key=value spec as given (the
// server rejects reports in a layout other than its own). Used by sim_agent's fleet and
// real_agent. When two participants publish status under one id, the one that goes on
// publishing is the server (the other a killed one whose lease runs on); while both do, the
// agent listens on, and when both still do at the timeout, the id is claimed by an impostor
// and the agent refuses to attach. Without DDS Security a peer
// can still pose as a server of another id before the real one is heard; --server names the
// real one.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "common/state_layout.h"

namespace vbrl {

struct AttachedServer {
  StateLayout layout = StateLayout::paper();  // the bins the agent's role discretises in
  std::uint32_t status_layout_code = 0;       // the layout its status names (its first role's): how a restart of it is known
  std::string server_id;             // as in its status: qserver-<host>-<store hash>
  dds::ParticipantKey participant{};  // whose writers the agent listens to
};

// Throws std::runtime_error naming the domain when no status (of the named server) is heard
// within timeout, the layout code is unknown, or the server has no role `role` ("": its
// first role; with "auto" the layout is that role's, ServerStatus.roles); std::invalid_argument
// for a bad spec.
AttachedServer attach_to_server(const std::string& states_spec, const std::string& server_id, const dds::Participant& participant,
                                std::chrono::milliseconds timeout, const std::string& role = "");

}  // namespace vbrl
