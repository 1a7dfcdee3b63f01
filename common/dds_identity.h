// dds_identity.h: who sent a sample. A DDS sample carries the instance handle of the writer
// that published it; that writer belongs to one participant, whose GUID prefix (the
// participant key) is the closest thing to a sender identity DDS has without DDS Security.
// The server binds an agent id to the participant that opened it; an agent accepts actions,
// missions and status only from the server participant it attached to. Any peer can still
// claim a fresh id or pose as a server that is not yet heard: that takes DDS Security.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include "common/dds.h"

namespace vbrl::dds {

using ParticipantKey = std::array<std::uint8_t, 16>;  // dds_guid_t of the participant
std::string to_string(const ParticipantKey& key);    // hex, for logs

// True while `reader` still matches the writer `publication_handle` (it has not left, its lease
// has not run out): how an agent knows the server or referee it bound to is still there.
bool writer_matched(dds_entity_t reader, dds_instance_handle_t publication_handle);

// The participants of the writers matched by one reader, by publication handle, looked up
// once per writer (dds_get_matched_publication_data) and cached. Not thread-safe: one per
// reader, used where that reader's samples are taken.
class WriterIdentities {
 public:
  explicit WriterIdentities(dds_entity_t reader) : reader_(reader) {}
  // nullopt when the writer is no longer matched (it left before its sample was taken).
  std::optional<ParticipantKey> participant(dds_instance_handle_t publication_handle);
  // Forgets writers that are gone, keeping at most `keep` entries (writers come and go).
  void trim(std::size_t keep);

 private:
  dds_entity_t reader_;
  std::unordered_map<dds_instance_handle_t, ParticipantKey> cache_;
};

}  // namespace vbrl::dds
