// action_feeds.cpp: vbrl/action readers opened and closed as reports name reply partitions.
#include "dashboard/action_feeds.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "common/topics.h"

namespace vbrl::dashboard {

ActionFeeds::PartitionReader::PartitionReader(const dds::Participant& participant, const std::string& partition)
    : reader(participant, topics::kAction, topics::control_loop_qos(), {}, partition),
      batch_reader(participant, topics::kActionBatch, topics::batch_qos(), {}, partition) {}

ActionFeeds::ActionFeeds(const dds::Participant& participant, LiveModel& model, const ServerAttachment& attachment, Refusals& refusals)
    : participant_(participant), model_(model), attachment_(attachment), refusals_(refusals) {}

void ActionFeeds::note(std::string_view partition, Clock::time_point now) {
  if (!topics::valid_reply_partition(partition)) return;  // the server refuses it too: nothing to read
  std::lock_guard lock(mutex_);
  if (const auto it = noted_.find(std::string(partition)); it != noted_.end()) {
    it->second = std::max(it->second, now);
    return;
  }
  if (noted_.size() >= kMaxNoted) {
    ++dropped_;
    return;
  }
  noted_.emplace(partition, now);
}

void ActionFeeds::refresh(Clock::time_point now) {
  std::vector<std::pair<std::string, Clock::time_point>> recent;
  {
    std::lock_guard lock(mutex_);
    std::erase_if(noted_, [&](const auto& entry) { return now - entry.second >= kLapse; });
    recent.assign(noted_.begin(), noted_.end());
    if (dropped_ != dropped_warned_) {
      spdlog::warn("dashboard: {} reply partition names not followed ({} already named within {} s)", dropped_, kMaxNoted,
                   kLapse.count());
      dropped_warned_ = dropped_;
    }
  }
  if (recent.size() > kMaxPartitions) {  // the most recently named first
    std::nth_element(recent.begin(), recent.begin() + kMaxPartitions, recent.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    recent.resize(kMaxPartitions);
  }
  const std::unordered_map<std::string, Clock::time_point> wanted(recent.begin(), recent.end());
  close_unwanted(wanted);
  open_wanted(wanted);
  take_actions();
}

void ActionFeeds::take_actions() {
  for (auto& [partition, feed] : readers_) {
    try {
      feed->reader.take_each_with_info([&](const vbrl_msg_ActionCommand* a, const vbrl_msg_ActionCommand&, const dds_sample_info_t& info) {
        if (a && from_server(feed->senders, feed->reader.get(), info)) model_.on_action(*a);
      });
      feed->batch_reader.take_each_with_info([&](const vbrl_msg_ActionBatch* b, const vbrl_msg_ActionBatch&, const dds_sample_info_t& info) {
        if (!b || !from_server(feed->batch_senders, feed->batch_reader.get(), info)) return;
        for (std::uint32_t i = 0; i < b->actions._length; ++i) model_.on_action(b->actions._buffer[i]);
      });
    } catch (const dds::DdsError& e) {
      spdlog::warn("dashboard: reading vbrl/action in '{}' failed: {}", partition, e.what());
    }
  }
}

bool ActionFeeds::from_server(SenderLookup& senders, dds_entity_t reader, const dds_sample_info_t& info) {
  if (attachment_.is_server(senders.of(reader, info))) return true;
  if (attachment_.attached()) ++refusals_.action_foreign;
  return false;
}

void ActionFeeds::close_unwanted(const std::unordered_map<std::string, Clock::time_point>& wanted) {
  for (auto it = readers_.begin(); it != readers_.end();) {
    if (wanted.contains(it->first)) {
      ++it;
      continue;
    }
    spdlog::debug("dashboard: stops reading vbrl/action in '{}'", it->first);
    it = readers_.erase(it);
  }
}

void ActionFeeds::open_wanted(const std::unordered_map<std::string, Clock::time_point>& wanted) {
  for (const auto& [partition, named_at] : wanted) {
    if (readers_.contains(partition)) continue;
    try {
      readers_.emplace(partition, std::make_unique<PartitionReader>(participant_, partition));
      spdlog::debug("dashboard: reads vbrl/action in '{}' ({} partitions)", partition, readers_.size());
    } catch (const dds::DdsError& e) {
      spdlog::warn("dashboard: cannot read vbrl/action in reply partition '{}': {}", partition, e.what());
    }
  }
}

}  // namespace vbrl::dashboard
