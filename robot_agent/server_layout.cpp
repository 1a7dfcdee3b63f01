// server_layout.cpp: the layout from the spec, or from the server's status sample.
#include "robot_agent/server_layout.h"

#include <optional>
#include <stdexcept>

#include "common/topics.h"

namespace vbrl {

StateLayout resolve_state_layout(const std::string& spec, const dds::Participant& participant,
                                 std::chrono::milliseconds timeout) {
  if (spec != "auto") return StateLayout::parse(spec);
  dds::Reader<vbrl_msg_ServerStatus> status(participant, topics::kStatus, topics::status_qos());
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::optional<std::uint32_t> code;
  while (!code && std::chrono::steady_clock::now() < deadline) {
    status.take_each([&](const vbrl_msg_ServerStatus& s) { code = s.state_layout; });
    if (!code) dds_sleepfor(DDS_MSECS(10));
  }
  if (!code) throw std::runtime_error("no qserver status heard, so the state layout is unknown (give --states)");
  const std::optional<StateLayout> layout = StateLayout::from_code(*code);
  if (!layout) throw std::runtime_error("qserver announced an unknown state layout code " + std::to_string(*code));
  return *layout;
}

}  // namespace vbrl
