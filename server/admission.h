// admission.h: why qserver refuses a message before the Learner sees it, and the count of
// those refusals that each part keeping them holds. The Learner judges what a report says
// (state_report.h's RejectReason); admission judges who sent it and whether it can be
// answered: the sender's claim on the agent id and its rate (agent_owners.h), the reply
// partition (reply_routes.h), the wire's mode byte and a batch's size (answer_path.h). Each part counts what it
// refuses; the status snapshot (status_snapshot.h) adds them to the Learner's by text, so qctl
// status shows one "rejected" object as before.
#pragma once

#include <cstdint>
#include <map>

namespace vbrl {

enum class AdmissionRefusal {
  kNotOwner,             // the agent id belongs to another DDS participant, or the sender's writer left
  kAgentLimit,           // the participant has as many agents as it may (--max-agents-per-participant), or all do (--max-agents)
  kRateLimited,          // an off-protocol report (restart, resend, out of order) beyond the id's budget
  kParticipantRateLimited,  // an off-protocol report beyond its participant's budget, the id's own not spent
  kBadReplyPartition,    // the reply partition is not a valid name
  kReplyPartitionLimit,  // qserver --max-reply-partitions reached, or the participant's share
  kReplyPartitionNotSenders,  // the partition's writer reaches other participants' readers and none of the sender's (matched_readers.h)
  kUnknownMode,          // the mode byte names neither MODE_LEARN nor MODE_EVAL
  kUnknownRole,          // the role named is not one of this server's (roles.h)
  kOversizedBatch,       // a StateBatch of more than MAX_BATCH entries (idl/vbrl.idl): refused whole
};
// The text shown in qctl status ("rejected": {text: count}) and in the logs.
const char* refusal_text(AdmissionRefusal why);

// Whether the n-th refusal (from 1) is logged: the 1st, 2nd, 4th, 8th, ..., so a flood of
// bad messages cannot flood the log.
inline bool logs_refusal(std::uint64_t n) { return n && !(n & (n - 1)); }

// Refusals by reason, as one part made them.
class AdmissionCounts {
 public:
  void count(AdmissionRefusal why) {
    ++by_reason_[why];
    ++total_;
  }
  std::uint64_t total() const { return total_; }
  const std::map<AdmissionRefusal, std::uint64_t>& by_reason() const { return by_reason_; }

 private:
  std::map<AdmissionRefusal, std::uint64_t> by_reason_;
  std::uint64_t total_ = 0;
};

}  // namespace vbrl
