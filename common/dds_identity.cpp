// dds_identity.cpp: publication handle -> participant key, through the matched-publication data.
#include "common/dds_identity.h"

#include <cstring>

namespace vbrl::dds {

std::string to_string(const ParticipantKey& key) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (const std::uint8_t b : key) {
    out += hex[b >> 4];
    out += hex[b & 15];
  }
  return out;
}

std::optional<ParticipantKey> WriterIdentities::participant(dds_instance_handle_t publication_handle) {
  if (const auto it = cache_.find(publication_handle); it != cache_.end()) return it->second;
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader_, publication_handle);
  if (!ep) return std::nullopt;
  ParticipantKey key;
  static_assert(sizeof ep->participant_key == sizeof key);
  std::memcpy(key.data(), &ep->participant_key, key.size());
  dds_builtintopic_free_endpoint(ep);
  cache_.emplace(publication_handle, key);
  return key;
}

void WriterIdentities::trim(std::size_t keep) {
  if (cache_.size() <= keep) return;
  cache_.clear();  // looked up again on the next sample of each writer still there
}

bool writer_matched(dds_entity_t reader, dds_instance_handle_t publication_handle) {
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, publication_handle);
  if (!ep) return false;
  dds_builtintopic_free_endpoint(ep);
  return true;
}

}  // namespace vbrl::dds
