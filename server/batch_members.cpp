// batch_members.cpp: which ids each batch instance carried (batch_members.h).
#include "server/batch_members.h"

namespace vbrl {

BatchMembers::Ids& BatchMembers::of(std::string_view batch_id) {
  auto it = members_.find(batch_id);
  if (it == members_.end()) it = members_.emplace(std::string(batch_id), Ids{}).first;
  return it->second;
}

void BatchMembers::note(Ids& ids, std::string_view agent_id, const dds::ParticipantKey& sender) {
  const auto member = ids.find(agent_id);
  if (member == ids.end()) {
    ids.emplace(std::string(agent_id), sender);
  } else {
    member->second = sender;
  }
}

BatchMembers::Ids BatchMembers::take(std::string_view batch_id) {
  const auto it = members_.find(batch_id);
  if (it == members_.end()) return {};
  Ids ids = std::move(it->second);
  members_.erase(it);
  return ids;
}

}  // namespace vbrl
