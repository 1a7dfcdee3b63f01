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
// When two participants publish status under one id, for this long more: a server publishes
// again every tick (at most 1 s apart by default), a dead one (killed, its lease still running)
// does not, so the live one is told from the dead one.
constexpr auto kDuplicateSettle = std::chrono::milliseconds(2500);

struct Heard {
  AttachedServer server;
  std::uint32_t layout_code;
  int samples = 1;  // statuses heard from this participant
};

// Of the participants that published status under one id, the one that went on publishing.
// Throws when several did: another participant claims the server's id (docs/PROTOCOL.md
// "Attaching to a server").
std::vector<Heard> one_per_id(const std::vector<Heard>& heard) {
  std::vector<Heard> kept;
  for (const Heard& h : heard) {
    std::vector<const Heard*> same;
    for (const Heard& o : heard) if (o.server.server_id == h.server.server_id) same.push_back(&o);
    if (same.size() > 1 && h.samples < 2) continue;  // silent since its first status: gone
    bool kept_already = false;
    for (const Heard& k : kept) kept_already |= k.server.server_id == h.server.server_id;
    if (kept_already) {
      throw std::runtime_error("two participants publish status as qserver '" + h.server.server_id +
                               "' (one is not that server); not attaching");
    }
    kept.push_back(h);
  }
  if (kept.empty() && !heard.empty()) kept.push_back(heard.back());  // all silent: the newest
  return kept;
}

}  // namespace

AttachedServer attach_to_server(const std::string& states_spec, const std::string& server_id, const dds::Participant& participant,
                                std::chrono::milliseconds timeout) {
  dds::Reader<vbrl_msg_ServerStatus> status(participant, topics::kStatus, topics::status_qos());
  dds::WriterIdentities senders(status.get());
  const auto started = std::chrono::steady_clock::now();
  auto deadline = started + timeout;
  std::vector<Heard> heard;
  while (std::chrono::steady_clock::now() < deadline) {
    status.take_each_with_info([&](const vbrl_msg_ServerStatus* s, const vbrl_msg_ServerStatus&, const dds_sample_info_t& info) {
      if (!s) return;
      const std::string id = from_wire(s->server_id);
      if (!server_id.empty() && id != server_id) return;
      const std::optional<dds::ParticipantKey> p = senders.participant(info.publication_handle);
      if (!p) return;
      const auto now = std::chrono::steady_clock::now();
      bool duplicate = false;
      for (Heard& h : heard) {
        if (h.server.participant == *p) {
          ++h.samples;
          return;
        }
        duplicate |= h.server.server_id == id;
      }
      if (heard.empty()) deadline = std::min(deadline, now + kSettle);
      if (duplicate) deadline = std::max(deadline, now + kDuplicateSettle);
      heard.push_back({AttachedServer{StateLayout::paper(), id, *p}, s->state_layout});
    });
    dds_sleepfor(DDS_MSECS(10));
  }
  heard = one_per_id(heard);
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
