// server_layout.cpp: the first (or the named) server's status, and its participant.
#include "robot_agent/link/server_layout.h"

#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl {

namespace {

// Statuses are heard for this long after the first one, so two servers on one domain are
// noticed rather than one picked at random.
constexpr auto kSettle = std::chrono::milliseconds(300);

struct Heard {
  AttachedServer server;
  std::uint32_t layout_code;
};

}  // namespace

AttachedServer attach_to_server(const std::string& states_spec, const std::string& server_id, const dds::Participant& participant,
                                std::chrono::milliseconds timeout) {
  dds::Reader<vbrl_msg_ServerStatus> status(participant, topics::kStatus, topics::status_qos());
  dds::WriterIdentities senders(status.get());
  auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<Heard> heard;
  while (std::chrono::steady_clock::now() < deadline) {
    status.take_each_with_info([&](const vbrl_msg_ServerStatus* s, const vbrl_msg_ServerStatus&, const dds_sample_info_t& info) {
      if (!s) return;
      const std::string id = from_wire(s->server_id);
      if (!server_id.empty() && id != server_id) return;
      const std::optional<dds::ParticipantKey> p = senders.participant(info.publication_handle);
      if (!p) return;
      for (Heard& h : heard) {
        if (h.server.participant == *p) return;
        if (h.server.server_id == id) {  // the same server restarted (an id names a host and store): the newer one
          h = {AttachedServer{StateLayout::paper(), id, *p}, s->state_layout};
          return;
        }
      }
      if (heard.empty()) deadline = std::min(deadline, std::chrono::steady_clock::now() + kSettle);
      heard.push_back({AttachedServer{StateLayout::paper(), id, *p}, s->state_layout});
    });
    dds_sleepfor(DDS_MSECS(10));
  }
  if (heard.empty()) {
    throw std::runtime_error(server_id.empty() ? "no qserver status heard" : "no status of qserver '" + server_id + "' heard");
  }
  if (heard.size() > 1) {
    std::string ids;
    for (const Heard& h : heard) ids += (ids.empty() ? "" : ", ") + h.server.server_id;
    throw std::runtime_error("several qservers publish status on this domain (" + ids + "); name one with --server");
  }
  AttachedServer found = heard.front().server;
  if (states_spec != "auto") {
    found.layout = StateLayout::parse(states_spec);
    return found;
  }
  const std::optional<StateLayout> layout = StateLayout::from_code(heard.front().layout_code);
  if (!layout) throw std::runtime_error("qserver announced an unknown state layout code " + std::to_string(heard.front().layout_code));
  found.layout = *layout;
  return found;
}

}  // namespace vbrl
