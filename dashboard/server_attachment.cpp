// server_attachment.cpp: attach to one server's participant; move only once it is gone.
#include "dashboard/server_attachment.h"

#include <spdlog/spdlog.h>

#include <cstring>
#include <vector>

namespace vbrl::dashboard {
namespace {

// True when one of the writers matched by `reader` belongs to `participant`.
bool has_writer_of(dds_entity_t reader, const dds::ParticipantKey& participant) {
  std::vector<dds_instance_handle_t> writers(16);
  dds_return_t n = dds_get_matched_publications(reader, writers.data(), writers.size());
  if (n > static_cast<dds_return_t>(writers.size())) {
    writers.resize(static_cast<std::size_t>(n) + 16);
    n = dds_get_matched_publications(reader, writers.data(), writers.size());
  }
  if (n < 0) return true;  // cannot tell: stay with the server attached
  for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(writers.size()); ++i) {
    dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, writers[i]);
    if (!ep) continue;
    const bool same = std::memcmp(&ep->participant_key, participant.data(), participant.size()) == 0;
    dds_builtintopic_free_endpoint(ep);
    if (same) return true;
  }
  return false;
}

}  // namespace

bool ServerAttachment::accept_status(dds_entity_t status_reader, const dds::ParticipantKey& writer, const std::string& server_id) {
  std::lock_guard lock(mutex_);
  if (server_ && *server_ == writer) return true;
  if (!pinned_.empty() && server_id != pinned_) return false;
  if (server_ && has_writer_of(status_reader, *server_)) return false;  // the attached server is still there
  if (server_) spdlog::info("dashboard: qserver '{}' is gone; follows '{}' ({})", server_id_, server_id, dds::to_string(writer));
  else spdlog::info("dashboard: follows qserver '{}' ({})", server_id, dds::to_string(writer));
  server_ = writer;
  server_id_ = server_id;
  return true;
}

bool ServerAttachment::is_server(const std::optional<dds::ParticipantKey>& writer) const {
  std::lock_guard lock(mutex_);
  return server_ && writer && *server_ == *writer;
}

bool ServerAttachment::attached() const {
  std::lock_guard lock(mutex_);
  return server_.has_value();
}

std::string ServerAttachment::server_id() const {
  std::lock_guard lock(mutex_);
  return server_id_;
}

}  // namespace vbrl::dashboard
