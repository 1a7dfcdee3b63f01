// state_report.h: one agent's StateReport as the Learner reads it (decoded from the wire,
// idl/vbrl.idl), what the Learner answers to it, and why the Learner may refuse one. Filled
// by the answer path (answer_path.h) from the wire and by the in-process trainers directly.
// What qserver refuses before a report reaches the Learner is admission.h's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/state_layout.h"

namespace vbrl {

// The kind of episode a report belongs to (wire: vbrl_msg_MODE_LEARN / vbrl_msg_MODE_EVAL).
enum class Mode {
  kLearn,  // epsilon-greedy answers, every step updates Q
  kEval,   // greedy answers under the evaluation rules, nothing learned changes
};

// The kind of robot behind an agent (wire: StateReport.body, vbrl_msg_BODY_*): counted apart
// in the status, nothing else depends on it.
enum class BodyKind : std::uint8_t {
  kSim,    // a simulated robot (sim_agent, the in-process trainer)
  kReal,   // a camera robot (real_agent)
  kOther,  // a body byte vbrl does not know (another client's)
};
inline constexpr int kBodyKinds = 3;
const char* body_name(BodyKind b);  // "sim", "real", "other"

// Why the Learner refused a report or a mission request; it counts them by reason (qctl
// status "rejected", with admission.h's).
enum class RejectReason {
  kEmptyAgentId,
  kBadAgentId,            // a character outside printable ASCII (no spaces, no controls)
  kBadEpisode,            // episode 0 or 2^32 - 1 (episodes count from 1 and must be able to advance)
  kLayoutMismatch,        // discretised in another state layout than the server's
  kStateOutOfRange,
  kNonFiniteReward,
  kRewardOutOfRange,      // outside [0, 1]
  kTerminatedAndTruncated,
  kStartWithOutcome,      // seq 0 carrying a reward or an episode end
  kUnknownAgentOrEpisode, // mid-episode report the server has no record of (still answered)
  kOutOfOrderSeq,
  kModeChanged,           // learn / eval switched within an episode
  kUpdateOutOfBound,      // the step's update would leave |Q| <= 1 / (1 - gamma) (td_update.h): not learned
};
// The text shown in qctl status ("rejected": {text: count}) and in the logs.
const char* reject_text(RejectReason why);

struct StateMsg {
  std::string agent_id;
  std::uint32_t episode = 0;
  std::uint32_t seq = 0;           // 0 opens the episode
  long long state = 0;             // index in the layout the agent discretised in
  double reward = 0;               // in [0, 1]: 1 for a goal
  bool terminated = false;         // the episode ended (goal, or the ball or robot left the field)
  bool truncated = false;          // cut at 60 s simulated time
  bool capped = false;             // the action hit the repetition cap without a state change
  std::uint32_t primitives = 0;    // primitives executed since the last report
  Mode mode = Mode::kLearn;
  std::uint32_t layout = StateLayout::paper().code();  // StateLayout::code() the agent discretised in
  BodyKind body = BodyKind::kSim;
  // Who reported it, for the curriculum's per-contributor windows (curriculum.h): the server
  // sets the sender's participant key; empty in process (one contributor).
  std::string contributor;
};

// Why an agent id or episode number cannot be taken, nullopt when it can: ids are 1 to 63
// printable ASCII characters without spaces (they go into logs and status), episodes 1 to
// 2^32 - 2. Shared by reports and mission requests.
std::optional<RejectReason> invalid_agent(const std::string& agent_id, std::uint32_t episode);
// Why `m` cannot be taken at all (before any record is looked at), nullopt when it can.
std::optional<RejectReason> invalid_report(const StateMsg& m, const StateLayout& layout);

struct Answer {
  std::optional<int> action;            // send this action (absent: nothing to send)
  std::optional<RejectReason> rejected;  // set when the report was refused or not fully taken
};

}  // namespace vbrl
