// batch_members.h: the agent ids each batch instance (StateBatch.batch_id, idl/vbrl.idl) has
// carried. A single report's instance is its agent id, so the reader sees that id end when its
// writer leaves or disposes it; a batch's instance is its agent process, so when it ends every
// id it carried ends with it (agent_release.h), and this is where they are found. Used by the
// answer path under the learner's mutex; not thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace vbrl {

class BatchMembers {
 public:
  // Entry `agent_id` came in batch `batch_id`.
  void add(std::string_view batch_id, std::string_view agent_id);
  // The ids batch_id carried, forgotten here.
  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  using Ids = std::unordered_set<std::string, StringHash, std::equal_to<>>;
  Ids take(std::string_view batch_id);
  std::size_t batches() const { return members_.size(); }

 private:
  std::unordered_map<std::string, Ids, StringHash, std::equal_to<>> members_;
};

}  // namespace vbrl
