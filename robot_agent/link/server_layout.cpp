// server_layout.cpp: the first (or the named) server's status, and its participant.
#include "robot_agent/link/server_layout.h"

#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "common/role_name.h"
#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl {

namespace {

using Clock = std::chrono::steady_clock;

// Statuses are heard for this long after the first one, so two servers on one domain are
// noticed rather than one picked at random.
constexpr auto kSettle = std::chrono::milliseconds(300);

struct Heard {
  AttachedServer server;
  std::uint32_t layout_code;                   // its first role's
  std::map<std::string, std::uint32_t> roles;  // every role's layout code, by name
  Clock::time_point last, before;  // its last two statuses (before: none yet)
};

std::map<std::string, std::uint32_t> role_layouts(const vbrl_msg_ServerStatus& s) {
  std::map<std::string, std::uint32_t> roles;
  for (std::uint32_t i = 0; i < s.roles._length && s.roles._buffer; ++i) roles[from_wire(s.roles._buffer[i].name)] = s.roles._buffer[i].state_layout;
  return roles;
}

// The layout code of the agent's role on the server heard: "" is the first role (a server from
// before roles names none and has only that one).
std::uint32_t role_layout_code(const Heard& h, const std::string& role) {
  if (role.empty() || (h.roles.empty() && role == kShooterRole)) return h.layout_code;
  const auto it = h.roles.find(role);
  if (it != h.roles.end()) return it->second;
  std::string names;
  for (const auto& [name, code] : h.roles) names += (names.empty() ? "" : ", ") + name;
  throw std::runtime_error("qserver '" + h.server.server_id + "' has no role '" + role + "' (it has: " +
                           (names.empty() ? std::string(kShooterRole) : names) + ")");
}

// Still publishing: its last status is at most two of its periods old (the gap between its
// last two; 1 s until two are heard). A killed server's lease runs on, its ticks do not.
bool publishing(const Heard& h, Clock::time_point now) {
  const Clock::duration period = h.before == Clock::time_point{} ? std::chrono::seconds(1) : h.last - h.before;
  return now - h.last <= 2 * period + std::chrono::milliseconds(50);
}

// Of the participants that published status under one id, the one still publishing; nullopt
// while two are (another participant claims the server's id, or a restart not yet settled).
std::optional<std::vector<Heard>> one_per_id(const std::vector<Heard>& heard, Clock::time_point now) {
  std::vector<Heard> kept;
  for (const Heard& h : heard) {
    int same = 0;
    for (const Heard& o : heard) same += o.server.server_id == h.server.server_id;
    if (same > 1 && !publishing(h, now)) continue;
    for (const Heard& k : kept) {
      if (k.server.server_id == h.server.server_id) return std::nullopt;
    }
    kept.push_back(h);
  }
  if (kept.empty() && !heard.empty()) kept.push_back(heard.back());  // all silent: the newest
  return kept;
}

}  // namespace

AttachedServer attach_to_server(const std::string& states_spec, const std::string& server_id, const dds::Participant& participant,
                                std::chrono::milliseconds timeout, const std::string& role) {
  dds::Reader<vbrl_msg_ServerStatus> status(participant, topics::kStatus, topics::status_qos());
  dds::WriterIdentities senders(status.get());
  const auto give_up = Clock::now() + timeout;
  auto deadline = give_up;
  std::vector<Heard> heard;
  std::optional<std::vector<Heard>> chosen;
  for (;;) {
    status.take_each_with_info([&](const vbrl_msg_ServerStatus* s, const vbrl_msg_ServerStatus&, const dds_sample_info_t& info) {
      if (!s) return;
      const std::string id = from_wire(s->server_id);
      if (!server_id.empty() && id != server_id) return;
      const std::optional<dds::ParticipantKey> p = senders.participant(info.publication_handle);
      if (!p) return;
      const auto now = Clock::now();
      for (Heard& h : heard) {
        if (h.server.participant != *p) continue;
        h.before = h.last;
        h.last = now;
        return;
      }
      if (heard.empty()) deadline = std::min(deadline, now + kSettle);
      heard.push_back({AttachedServer{StateLayout::paper(), s->state_layout, id, *p}, s->state_layout, role_layouts(*s), now, {}});
    });
    const auto now = Clock::now();
    if (now >= deadline) {
      chosen = one_per_id(heard, now);
      if (chosen || now >= give_up) break;
      deadline = std::min(give_up, now + kSettle);  // two publish under one id: listen on
    }
    dds_sleepfor(DDS_MSECS(10));
  }
  if (!chosen) {
    throw std::runtime_error("two participants publish status as one qserver id (one is not that server); not attaching");
  }
  heard = *chosen;
  if (heard.empty()) {
    throw std::runtime_error(server_id.empty() ? "no qserver status heard" : "no status of qserver '" + server_id + "' heard");
  }
  if (heard.size() > 1) {
    std::string ids;
    for (const Heard& h : heard) ids += (ids.empty() ? "" : ", ") + h.server.server_id;
    throw std::runtime_error("several qservers publish status on this domain (" + ids + "); name one with --server");
  }
  AttachedServer found = heard.front().server;
  const std::uint32_t role_code = role_layout_code(heard.front(), role);
  if (states_spec != "auto") {
    found.layout = StateLayout::parse(states_spec);
    return found;
  }
  const std::optional<StateLayout> layout = StateLayout::from_code(role_code);
  if (!layout) throw std::runtime_error("qserver announced an unknown state layout code " + std::to_string(role_code));
  found.layout = *layout;
  return found;
}

}  // namespace vbrl
