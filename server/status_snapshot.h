// status_snapshot.h: qserver's status at one moment, gathered once under the learner's mutex
// and then rendered three ways: the ServerStatus sample agents and the dashboard read
// (idl/vbrl.idl), the JSON document qctl status prints, and the progress line's text. A new
// counter is a field here, where it is gathered, and in the renderings that show it.
//
// "rejected" counts refusals by their text: the Learner's (state_report.h) and each admission
// part's (admission.h), added together, so a reason two parts refuse for (an agent id owned by
// another participant) is one entry. rejected_total is their sum; the ServerStatus sample and
// the progress line add the refused control requests to it.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/admission.h"
#include "server/learner.h"
#include "server/roles.h"
#include "vbrl.h"

namespace vbrl {

// One Learner's part (a role's, roles.h): its own table, layout, curriculum and counters. The
// snapshot's top level is the first role's part; `roles` holds every role's.
struct RoleSnapshot {
  std::string name;
  std::uint32_t state_layout = 0, state_count = 0;    // StateLayout::code() and rows of the table
  std::uint64_t learn_episodes = 0, learn_goals = 0;  // since the store was created
  std::uint64_t eval_episodes = 0, eval_goals = 0;    // since this server started
  std::uint64_t updates = 0;                          // equation (3) applied
  int stage = 0, stage_count = 1;
  double stage_difficulty = 0;   // d of the current stage, 0..1
  double stage_success = 0;      // over the stage's recent window, 0..1
  double epsilon = 0;            // the exploration rate now
  std::size_t agents = 0;        // records: an episode under way or a mission granted
  // Taken only for qctl status (StatusDetail::kWithTable): hashing the table costs the
  // answer path time under the mutex, and the other renderings do not show it.
  std::optional<std::uint64_t> table_hash;
};

// The RoleSnapshot part is the first role's (the shooter's: what every client before roles
// reads), but for agents and rejected, which count every role's.
struct StatusSnapshot : RoleSnapshot {
  // The server.
  std::string server_id;  // server_node.h's server id
  double uptime_s = 0;    // seconds since this server started
  // Learning, from the first role's Learner, beside its RoleSnapshot part.
  long long episodes_at_stage = 0;
  std::uint64_t duplicates = 0, abandoned_episodes = 0;
  struct Body {
    std::size_t agents = 0;
    Learner::BodyTally tally;
  };
  std::array<Body, kBodyKinds> bodies{};  // by BodyKind
  double wall_s = 0;                      // seconds since the store was created
  nlohmann::json config;  // the LearnerConfig (to_json); null when table_hash is not taken
  // Admission, from the server's parts.
  std::size_t participants = 0, owned_agent_ids = 0;  // agent_owners.h
  std::uint64_t agents_freed = 0;                     // agent_release.h
  std::size_t reply_partitions = 0;                   // reply_routes.h
  std::map<std::string, std::uint64_t> rejected;      // refusals by text, every part's
  std::uint64_t rejected_total = 0;                   // their sum
  std::uint64_t control_refused = 0;                  // control_service.h
  std::uint64_t control_rate_limited = 0;             //   dropped over a participant's or the total budget
  std::uint64_t control_wrong_topic = 0;              //   of control_refused: a save or load on the read-only topic, say
  std::vector<RoleSnapshot> roles;                    // every role, the first first
};

enum class StatusDetail { kCounters, kWithTable };

// The Learner's part of the snapshot: everything but the server and admission fields.
StatusSnapshot learner_status(const Learner& learner, StatusDetail detail);
// The roles' part: the first role's learner_status, every role's RoleSnapshot, and the other
// roles' agents and refusals added to the totals.
StatusSnapshot roles_status(const Roles& roles, StatusDetail detail);
// Adds one part's refusals to snapshot.rejected and rejected_total.
void add_refusals(StatusSnapshot& snapshot, const AdmissionCounts& refused);

// REQ_STATUS's json, which qctl status prints (docs/PROTOCOL.md); needs StatusDetail::kWithTable.
nlohmann::json status_json(const StatusSnapshot& s);
// The ServerStatus sample (its `rejected` counts refused control requests too), owning the
// buffer of its roles sequence: write `sample` while this lives.
struct StatusMessage {
  explicit StatusMessage(const StatusSnapshot& s);
  StatusMessage(const StatusMessage&) = delete;
  StatusMessage& operator=(const StatusMessage&) = delete;
  vbrl_msg_ServerStatus sample{};
  std::vector<vbrl_msg_RoleStatus> roles;
};
// The progress line's detail (common/progress_line.h): what changed since the last line.
std::string progress_detail(const StatusSnapshot& s);

}  // namespace vbrl
