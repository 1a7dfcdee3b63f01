// control_replies.cpp: a reply writer per reply partition, least recently used closed first
// (control_replies.h).
#include "server/control_replies.h"

#include <stdexcept>
#include <utility>

#include "common/topics.h"

namespace vbrl {

ControlReplies::ControlReplies(const dds::Participant& participant, std::size_t max_writers)
    : participant_(participant),
      max_writers_(max_writers),
      default_writer_(participant, topics::kControlReply, topics::control_qos()) {}

const ControlReplies::ReplyWriter& ControlReplies::writer(const std::string& partition) {
  if (partition.empty()) return default_writer_;
  if (!topics::valid_reply_partition(partition)) throw std::invalid_argument("reply partition '" + partition + "' has a wildcard");
  if (const auto it = by_partition_.find(partition); it != by_partition_.end()) {
    recent_.splice(recent_.begin(), recent_, it->second.position);
    return *it->second.writer;
  }
  if (by_partition_.size() >= max_writers_) {
    const auto oldest = by_partition_.find(recent_.back());
    {
      std::lock_guard lock(retired_mutex_);
      retired_.push_back(std::move(oldest->second.writer));
    }
    by_partition_.erase(oldest);
    recent_.pop_back();
  }
  recent_.push_front(partition);
  auto writer = std::make_unique<ReplyWriter>(participant_, topics::kControlReply, topics::control_qos(), partition);
  return *(by_partition_[partition] = Open{std::move(writer), recent_.begin()}).writer;
}

std::vector<std::unique_ptr<ControlReplies::ReplyWriter>> ControlReplies::take_retired() {
  std::lock_guard lock(retired_mutex_);
  return std::exchange(retired_, {});
}

}  // namespace vbrl
