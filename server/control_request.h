// control_request.h: a control request (vbrl_msg_ControlRequest, idl/vbrl.idl) checked and
// decoded before the server acts on it: the topic it came on, its kind, the state a policy
// request names, the path a save or load names. Pure (no DDS, no store, no table):
// control_service.cpp acts on what it returns, tests/fuzz/fuzz_control_request.cpp feeds it
// arbitrary requests.
#pragma once

#include <cstdint>
#include <string>

#include "common/state_layout.h"
#include "vbrl.h"

namespace vbrl {

enum class ControlKind {
  kStatus,  // REQ_STATUS: the server's status document (status_snapshot.h)
  kPolicy,  // REQ_POLICY: Q(state, .) and the greedy action
  kTable,   // REQ_TABLE: the whole table
  kSave,    // REQ_SAVE: a checkpoint to the server's store or to path
  kLoad,    // REQ_LOAD: the table replaced by the one stored at path
};

struct ControlCommand {
  ControlKind kind = ControlKind::kStatus;
  int state = 0;     // kPolicy: a valid state of the server's layout
  std::string path;  // kSave (empty: the server's store), kLoad (never empty); valid UTF-8, no NUL
};

// The two topics a request comes on (common/topics.h): reads on vbrl/control_request, saves and
// loads on vbrl/control_change, which on a secured domain only the control role may publish.
enum class ControlTopic {
  kRead,    // vbrl/control_request: REQ_STATUS, REQ_POLICY, REQ_TABLE
  kChange,  // vbrl/control_change: REQ_SAVE, REQ_LOAD
};

// Why a request of `kind` may not come on `topic` (a save on the read topic, say: a dashboard's
// certificate may publish there), or empty when it may. An unknown kind is decode's to refuse.
std::string wrong_topic_reason(std::uint8_t kind, ControlTopic topic);

// The command request `m` asks of a server whose table is in `layout`. Throws
// std::invalid_argument naming what is wrong: an unknown kind, a policy state (label or index)
// the layout does not have, a load without a path, a path that is not UTF-8.
ControlCommand decode_control_request(const vbrl_msg_ControlRequest& m, const StateLayout& layout);

}  // namespace vbrl
