// server_layout.h: which state layout an agent discretises in. "auto" asks the running
// qserver (its vbrl/status sample carries the layout, transient-local so a new agent gets
// it at once); a named layout or key=value spec is used as given, and the server rejects
// reports in a layout other than its own. Used by sim_agent's fleet and real_agent.
#pragma once

#include <chrono>
#include <string>

#include "common/dds.h"
#include "common/state_layout.h"

namespace vbrl {

// Throws std::runtime_error when "auto" hears no server status within timeout, and
// std::invalid_argument for a bad spec.
StateLayout resolve_state_layout(const std::string& spec, const dds::Participant& participant,
                                 std::chrono::milliseconds timeout);

}  // namespace vbrl
