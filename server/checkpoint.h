// checkpoint.h: everything the server needs to resume learning, as the Learner hands it out
// (Learner::checkpoint) and takes it back (restore, replace_table). The store keeps it
// (store.h), control files carry it (control_files.h); its JSON documents are the server's
// own and are kept verbatim.
#pragma once

#include <nlohmann/json.hpp>

#include "common/state_layout.h"
#include "server/q_table.h"

namespace vbrl {

struct Checkpoint {
  QValues q = QValues::Zero(StateLayout::paper().count(), kNumActions);  // one row per state of `states`
  StateLayout states = StateLayout::paper();   // meta 'state_layout' of the store; absent = paper (older stores)
  nlohmann::json curriculum;                   // Curriculum::to_json
  nlohmann::json counters;                     // learning counters and RNG states (Learner::checkpoint)
  nlohmann::json config;                       // the LearnerConfig it was learned with (to_json)
};

}  // namespace vbrl
