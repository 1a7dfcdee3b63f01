// matched_readers.cpp: the participants of a writer's matched readers (matched_readers.h).
#include "server/matched_readers.h"

#include <algorithm>
#include <cstring>

namespace vbrl {

bool MatchedReaders::admits(const dds::ParticipantKey& sender) {
  refresh();
  return participants_.empty() || std::find(participants_.begin(), participants_.end(), sender) != participants_.end();
}

void MatchedReaders::refresh() {
  dds_publication_matched_status_t st{};
  dds::check(dds_get_publication_matched_status(writer_, &st), "dds_get_publication_matched_status");
  if (read_ && st.total_count == total_count_ && st.current_count == current_count_) return;
  participants_.clear();
  std::vector<dds_instance_handle_t> handles(st.current_count + 8);  // room for readers matched meanwhile
  const dds_return_t n = dds::check(dds_get_matched_subscriptions(writer_, handles.data(), handles.size()), "dds_get_matched_subscriptions");
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, dds_return_t(handles.size())); ++i) {
    dds_builtintopic_endpoint_t* ep = dds_get_matched_subscription_data(writer_, handles[std::size_t(i)]);
    if (!ep) continue;  // unmatched since
    dds::ParticipantKey key;
    static_assert(sizeof ep->participant_key == sizeof key);
    std::memcpy(key.data(), &ep->participant_key, key.size());
    dds_builtintopic_free_endpoint(ep);
    if (std::find(participants_.begin(), participants_.end(), key) == participants_.end()) participants_.push_back(key);
  }
  total_count_ = st.total_count;
  current_count_ = st.current_count;
  read_ = true;
}

}  // namespace vbrl
