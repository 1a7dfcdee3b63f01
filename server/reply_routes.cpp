// reply_routes.cpp: opening, refusing, flushing and retiring the action and mission writers of
// reply partitions (reply_routes.h).
#include "server/reply_routes.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "common/topics.h"

namespace vbrl {

ReplyRoutes::ReplyRoutes(const dds::Participant& participant, AgentOwners& owners, int max_partitions)
    : participant_(participant),
      owners_(owners),
      max_partitions_(std::size_t(std::max(max_partitions, 0))),
      default_writer_(participant, topics::kAction, topics::control_loop_qos()),
      default_missions_(participant, topics::kMission, topics::control_loop_qos()) {}

// The default partition is no identity's (on a secured domain no agent identity may read
// actions or missions there): its writers are not checked for whose readers they reach.
const ReplyRoutes::ActionWriter* ReplyRoutes::route(std::string_view partition, const dds::ParticipantKey& sender,
                                                    Clock::time_point now, AdmissionRefusal* why) {
  if (partition.empty()) return &default_writer_;
  Route* r = find_or_open(partition, sender, now, why);
  if (!r || !reaches_sender(r->action_readers, partition, sender, why)) return nullptr;
  return r->actions.get();
}

const ReplyRoutes::MissionWriter* ReplyRoutes::mission_route(std::string_view partition, const dds::ParticipantKey& sender,
                                                             Clock::time_point now, AdmissionRefusal* why) {
  if (partition.empty()) return &default_missions_;
  Route* r = find_or_open(partition, sender, now, why);
  if (!r) return nullptr;
  if (!r->missions) {
    r->missions = std::make_unique<MissionWriter>(participant_, topics::kMission, topics::control_loop_qos(), std::string(partition));
    r->mission_readers = std::make_unique<MatchedReaders>(r->missions->get());
  }
  if (!reaches_sender(*r->mission_readers, partition, sender, why)) return nullptr;
  return r->missions.get();
}

ReplyRoutes::Route* ReplyRoutes::find_or_open(std::string_view partition, const dds::ParticipantKey& sender,
                                              Clock::time_point now, AdmissionRefusal* why) {
  if (const auto it = routes_.find(partition); it != routes_.end()) {
    it->second.last_used = now;
    return &it->second;
  }
  if (partition.size() >= sizeof(vbrl_msg_StateReport{}.reply_partition) || !topics::valid_reply_partition(partition)) {
    return refuse(AdmissionRefusal::kBadReplyPartition, why);
  }
  if (!owners_.admit_partition(std::string(partition), sender)) {
    return refuse(AdmissionRefusal::kReplyPartitionLimit, why);  // this participant's share
  }
  if (routes_.size() >= max_partitions_) prune(1.0, now);
  if (routes_.size() >= max_partitions_) {
    if (logs_refusal(refused_.total() + 1)) {
      spdlog::error("reply partition limit reached: {} partitions have live readers, '{}' refused (qserver --max-reply-partitions)",
                    routes_.size(), partition);
    }
    return refuse(AdmissionRefusal::kReplyPartitionLimit, why);
  }
  return open_route(partition, now);
}

bool ReplyRoutes::reaches_sender(MatchedReaders& readers, std::string_view partition, const dds::ParticipantKey& sender,
                                 AdmissionRefusal* why) {
  if (readers.admits(sender)) return true;
  if (logs_refusal(refused_.total() + 1)) {
    spdlog::warn("reply partition '{}' is read by {} other participant(s) and by none of the sender's ({}): refused",
                 partition, readers.participants(), dds::to_string(sender));
  }
  refuse(AdmissionRefusal::kReplyPartitionNotSenders, why);
  return false;
}

std::nullptr_t ReplyRoutes::refuse(AdmissionRefusal refusal, AdmissionRefusal* why) {
  refused_.count(refusal);
  *why = refusal;
  return nullptr;
}

ReplyRoutes::Route* ReplyRoutes::open_route(std::string_view partition, Clock::time_point now) {
  const std::string name(partition);
  auto writer = std::make_unique<ActionWriter>(participant_, topics::kAction, topics::control_loop_qos(), name);
  const dds_entity_t handle = writer->get();
  const auto [it, inserted] = routes_.emplace(name, Route{std::move(writer), MatchedReaders(handle), nullptr, nullptr, now});
  spdlog::debug("reply partition '{}' opened ({} open)", name, routes_.size());
  return &it->second;
}

void ReplyRoutes::write_batched(const ActionWriter* writer, const vbrl_msg_ActionCommand& command) {
  writer->write_batched(command);
  if (std::find(unflushed_.begin(), unflushed_.end(), writer) == unflushed_.end()) unflushed_.push_back(writer);
}

bool ReplyRoutes::flush() {
  const bool written = !unflushed_.empty();
  for (const ActionWriter* w : unflushed_) w->flush();
  unflushed_.clear();
  return written;
}

void ReplyRoutes::prune(double idle_s, Clock::time_point now) {
  for (auto it = routes_.begin(); it != routes_.end();) {
    Route& route = it->second;
    const bool idle = !route.matched() && std::chrono::duration<double>(now - route.last_used).count() >= idle_s;
    if (!idle) {
      ++it;
      continue;
    }
    retired_.push_back(Retired{std::move(route.actions), std::move(route.missions)});
    owners_.partition_closed(it->first);
    it = routes_.erase(it);
  }
}

std::vector<ReplyRoutes::Retired> ReplyRoutes::take_retired() {
  std::vector<Retired> retired;
  retired.swap(retired_);
  return retired;
}

}  // namespace vbrl
