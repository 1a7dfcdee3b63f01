// state_report.cpp: the report's checks and the reject texts (state_report.h).
#include "server/state_report.h"

#include <cmath>
#include <limits>

namespace vbrl {

const char* body_name(BodyKind b) {
  switch (b) {
    case BodyKind::kSim: return "sim";
    case BodyKind::kReal: return "real";
    case BodyKind::kOther: return "other";
  }
  return "other";
}

const char* reject_text(RejectReason why) {
  switch (why) {
    case RejectReason::kEmptyAgentId: return "empty agent_id";
    case RejectReason::kBadAgentId: return "bad agent_id";
    case RejectReason::kBadEpisode: return "bad episode number";
    case RejectReason::kLayoutMismatch: return "state layout mismatch";
    case RejectReason::kStateOutOfRange: return "state out of range";
    case RejectReason::kNonFiniteReward: return "non-finite reward";
    case RejectReason::kRewardOutOfRange: return "reward out of range";
    case RejectReason::kTerminatedAndTruncated: return "both terminated and truncated";
    case RejectReason::kStartWithOutcome: return "episode start with an outcome";
    case RejectReason::kUnknownAgentOrEpisode: return "unknown agent or episode";
    case RejectReason::kOutOfOrderSeq: return "out-of-order seq";
    case RejectReason::kModeChanged: return "mode changed within an episode";
    case RejectReason::kUpdateOutOfBound: return "update out of bound";
  }
  return "unknown reject reason";
}

std::optional<RejectReason> invalid_agent(const std::string& agent_id, std::uint32_t episode) {
  if (agent_id.empty()) return RejectReason::kEmptyAgentId;
  if (agent_id.size() > 63) return RejectReason::kBadAgentId;
  for (const char c : agent_id)
    if (c <= ' ' || c > '~') return RejectReason::kBadAgentId;
  if (episode == 0 || episode == std::numeric_limits<std::uint32_t>::max()) return RejectReason::kBadEpisode;
  return std::nullopt;
}

std::optional<RejectReason> invalid_report(const StateMsg& m, const StateLayout& layout) {
  if (const auto why = invalid_agent(m.agent_id, m.episode)) return why;
  if (m.layout != layout.code()) return RejectReason::kLayoutMismatch;
  if (!layout.valid(m.state)) return RejectReason::kStateOutOfRange;
  if (!std::isfinite(m.reward)) return RejectReason::kNonFiniteReward;
  if (m.reward < 0.0 || m.reward > 1.0) return RejectReason::kRewardOutOfRange;
  if (m.terminated && m.truncated) return RejectReason::kTerminatedAndTruncated;
  if (m.seq == 0 && (m.terminated || m.truncated || m.reward != 0.0)) return RejectReason::kStartWithOutcome;
  return std::nullopt;
}

}  // namespace vbrl
