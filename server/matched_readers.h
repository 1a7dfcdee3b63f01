// matched_readers.h: whose readers one writer of a reply partition reaches, so the server
// answers a sender only in a partition that is the sender's. Cyclone 0.10.2's C API names no
// sender identity: the DCPSParticipant sample holds the participant's GUID and QoS only, and
// the identity token (the certificate's subject) stays inside DDSI's parameter list. What the
// server can see is what DDS Security enforces with that identity: a writer matches a remote
// reader only when the reader's participant's permissions grant it that topic in that
// partition (access control's check_remote_datareader, run at every match), and agent
// identity NAME is granted vbrl/action and vbrl/mission only in vbrl-reply-NAME-*. So the rule
// is: a sender is answered in a partition whose writer matches one of the sender's own readers,
// or no reader at all (the answer reaches no one); a writer that matches only other
// participants' readers would carry the sender's answers into partitions that are not its, and
// is refused (AdmissionRefusal::kReplyPartitionNotSenders). On a secured domain that means an
// agent certificate cannot direct answers into another identity's partitions; without security
// it means a peer's answers go only where that peer itself listens. The matched readers'
// participants are read again only when the writer's match counts change. Used by
// reply_routes.h under the learner's mutex; not thread-safe.
#pragma once

#include <cstdint>
#include <vector>

#include "common/dds.h"
#include "common/dds_identity.h"

namespace vbrl {

class MatchedReaders {
 public:
  explicit MatchedReaders(dds_entity_t writer) : writer_(writer) {}

  // May an answer to `sender` be written on this writer: it matches a reader of the sender's
  // participant, or none at all.
  bool admits(const dds::ParticipantKey& sender);
  std::size_t participants() const { return participants_.size(); }  // at the last refresh

 private:
  void refresh();  // re-reads the participants of the matched readers when the counts changed

  dds_entity_t writer_;
  std::uint32_t total_count_ = 0;   // matches ever made, when participants_ was read
  std::uint32_t current_count_ = 0; // readers matched then
  bool read_ = false;
  std::vector<dds::ParticipantKey> participants_;  // of the readers matched, at most one entry each
};

}  // namespace vbrl
