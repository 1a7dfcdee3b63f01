// state_batch.h: one vbrl/state_batch sample over the reports an agent process holds, the one
// place its fields are filled (the agents' channel, the benchmark's client and the tests send
// batches alike). The sample borrows the reports: nothing is copied or released by Cyclone, so
// `reports` must outlive the write and hold at most vbrl_msg_MAX_BATCH entries.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl {

// Batch `batch_seq` of the process whose batch id and reply partition are both `partition`.
inline vbrl_msg_StateBatch borrowed_state_batch(std::string_view partition, std::uint64_t batch_seq,
                                                std::vector<vbrl_msg_StateReport>& reports) {
  vbrl_msg_StateBatch batch{};
  to_wire(batch.batch_id, partition);
  to_wire(batch.reply_partition, partition);
  batch.batch_seq = batch_seq;
  batch.reports._length = batch.reports._maximum = std::uint32_t(reports.size());
  batch.reports._buffer = reports.data();
  batch.reports._release = false;
  return batch;
}

}  // namespace vbrl
