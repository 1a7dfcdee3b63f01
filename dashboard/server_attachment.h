// server_attachment.h: the one qserver the dashboard follows, as an agent attaches to one
// (robot_agent/link/server_layout.h): its status, control replies and actions are taken, the same
// topics from any other participant refused and counted (refusals.h). The dashboard attaches to
// the first server whose status it hears, or with --server to the first of that id. It moves to
// another server only once the attached participant has no status writer matched any more (its
// process exited or its lease expired), so a peer that forges status, even under the attached
// server's id, changes nothing while the server runs. Without DDS Security a peer can still
// pose as a server before the real one is heard, or after it is gone; --server narrows that.
#pragma once

#include <mutex>
#include <optional>
#include <string>

#include "common/dds_identity.h"

namespace vbrl::dashboard {

class ServerAttachment {
 public:
  explicit ServerAttachment(std::string pinned_server_id) : pinned_(std::move(pinned_server_id)) {}

  // A status for `server_id` written by participant `writer`, taken from status_reader (whose
  // matched writers tell whether the attached server is still there). True: it is the attached
  // server's, attached to now if none was or the attached one is gone.
  bool accept_status(dds_entity_t status_reader, const dds::ParticipantKey& writer, const std::string& server_id);
  // True when `writer` is the attached server's participant.
  bool is_server(const std::optional<dds::ParticipantKey>& writer) const;
  std::string server_id() const;  // "" before a server is attached
  bool attached() const;

 private:
  mutable std::mutex mutex_;
  std::string pinned_;  // "" = any server id
  std::optional<dds::ParticipantKey> server_;
  std::string server_id_;
};

}  // namespace vbrl::dashboard
