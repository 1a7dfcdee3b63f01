// batch_members.h: the agent ids each batch instance (StateBatch.batch_id, idl/vbrl.idl) has
// carried, each with the participant that sent it there. A single report's instance is its
// agent id, so the reader sees that id end when its writer leaves or disposes it; a batch's
// instance is its agent process, so when it ends every id it carried ends with it
// (agent_release.h), and this is where they are found: the answer path frees each id only while
// that participant still owns it, so an id freed and claimed by another since is not touched.
// Used by the answer path under the learner's mutex; not thread-safe.
#pragma once

#include <string>
#include <string_view>
#include "common/dds_identity.h"
#include "common/string_map.h"

namespace vbrl {

class BatchMembers {
 public:
  using Ids = StringMap<dds::ParticipantKey>;
  // Entry `agent_id` came in batch `batch_id` from `sender`.
  void add(std::string_view batch_id, std::string_view agent_id, const dds::ParticipantKey& sender) {
    note(of(batch_id), agent_id, sender);
  }
  // The ids batch `batch_id` has carried (created empty): a batch's entries are noted in it
  // with note(), the batch looked up once.
  Ids& of(std::string_view batch_id);
  static void note(Ids& ids, std::string_view agent_id, const dds::ParticipantKey& sender);
  // The ids batch_id carried and who sent each, forgotten here.
  Ids take(std::string_view batch_id);
  std::size_t batches() const { return members_.size(); }

 private:
  StringMap<Ids> members_;
};

}  // namespace vbrl
