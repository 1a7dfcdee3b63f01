// admission.cpp: the admission refusals' texts (admission.h).
#include "server/admission.h"

namespace vbrl {

const char* refusal_text(AdmissionRefusal why) {
  switch (why) {
    case AdmissionRefusal::kNotOwner: return "agent id owned by another participant";
    case AdmissionRefusal::kAgentLimit: return "agent limit of the participant reached";
    case AdmissionRefusal::kRateLimited: return "off-protocol reports of the agent beyond its rate";
    case AdmissionRefusal::kParticipantRateLimited: return "off-protocol reports of the participant beyond its rate";
    case AdmissionRefusal::kBadReplyPartition: return "bad reply partition";
    case AdmissionRefusal::kReplyPartitionLimit: return "reply partition limit reached";
    case AdmissionRefusal::kReplyPartitionNotSenders: return "reply partition read by other participants, not the sender";
    case AdmissionRefusal::kUnknownMode: return "unknown mode";
    case AdmissionRefusal::kUnknownRole: return "unknown role";
    case AdmissionRefusal::kOversizedBatch: return "batch beyond MAX_BATCH entries";
  }
  return "unknown admission refusal";
}

}  // namespace vbrl
