// sender_lookup.h: the participant that wrote a sample taken from one reader (the writer's
// publication handle in its sample info, looked up once per writer by dds::WriterIdentities),
// safe to use from that reader's listener and from other threads at once.
#pragma once

#include <mutex>
#include <optional>

#include "common/dds_identity.h"

namespace vbrl::dashboard {

class SenderLookup {
 public:
  static constexpr std::size_t kMaxCachedWriters = 1024;  // forgets gone writers beyond this many

  // nullopt when the writer is no longer matched (it left before its sample was taken).
  std::optional<dds::ParticipantKey> of(dds_entity_t reader, const dds_sample_info_t& info) {
    std::lock_guard lock(mutex_);
    if (!identities_) identities_.emplace(reader);
    identities_->trim(kMaxCachedWriters);
    return identities_->participant(info.publication_handle);
  }

 private:
  std::mutex mutex_;
  std::optional<dds::WriterIdentities> identities_;  // made on first use: the reader exists by then
};

}  // namespace vbrl::dashboard
