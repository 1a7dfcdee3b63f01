// reply_routes.cpp: opening, refusing, flushing and retiring the action, batch and mission
// writers of reply partitions (reply_routes.h).
#include "server/reply_routes.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "common/topics.h"

namespace vbrl {

ReplyRoutes::ReplyRoutes(const dds::Participant& participant, AgentOwners& owners, int max_partitions)
    : participant_(participant), owners_(owners), max_partitions_(std::size_t(std::max(max_partitions, 0))) {
  // The default partition's single-report and mission writers exist from the start, so that
  // clients of the plain protocol are matched before their first answer.
  AdmissionRefusal unused{};
  reach(default_route_, default_route_.actions, topics::kAction, topics::control_loop_qos(), {}, &unused);
  reach(default_route_, default_route_.missions, topics::kMission, topics::control_loop_qos(), {}, &unused);
}

const ReplyRoutes::ActionWriter* ReplyRoutes::route(std::string_view partition, const dds::ParticipantKey& sender,
                                                    Clock::time_point now, AdmissionRefusal* why) {
  Route* r = find_or_open(partition, sender, now, why);
  return r ? reach(*r, r->actions, topics::kAction, topics::control_loop_qos(), sender, why) : nullptr;
}

const ReplyRoutes::BatchWriter* ReplyRoutes::route_batch(std::string_view partition, const dds::ParticipantKey& sender,
                                                         Clock::time_point now, AdmissionRefusal* why) {
  Route* r = find_or_open(partition, sender, now, why);
  return r ? reach(*r, r->batches, topics::kActionBatch, topics::batch_qos(), sender, why) : nullptr;
}

const ReplyRoutes::MissionWriter* ReplyRoutes::mission_route(std::string_view partition, const dds::ParticipantKey& sender,
                                                             Clock::time_point now, AdmissionRefusal* why) {
  Route* r = find_or_open(partition, sender, now, why);
  return r ? reach(*r, r->missions, topics::kMission, topics::control_loop_qos(), sender, why) : nullptr;
}

template <typename Writer>
void ReplyRoutes::open_outlet(const Route& route, Outlet<Writer>& outlet, const char* topic, const dds::Qos& qos) {
  if (outlet.writer) return;
  outlet.writer = std::make_unique<Writer>(participant_, topic, qos, route.partition);
  outlet.readers = std::make_unique<MatchedReaders>(outlet.writer->get());
}

template <typename Writer>
const Writer* ReplyRoutes::reach(Route& route, Outlet<Writer>& outlet, const char* topic, const dds::Qos& qos,
                                 const dds::ParticipantKey& sender, AdmissionRefusal* why) {
  open_outlet(route, outlet, topic, qos);
  if (&route != &default_route_ && !reaches_sender(*outlet.readers, route.partition, sender, why)) return nullptr;
  return outlet.writer.get();
}

ReplyRoutes::Route* ReplyRoutes::find_or_open(std::string_view partition, const dds::ParticipantKey& sender,
                                              Clock::time_point now, AdmissionRefusal* why) {
  if (partition.empty()) return &default_route_;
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

// All three writers open with the partition, so that each has matched the readers there by the
// time another participant names it: a writer that has matched nobody yet would admit anyone.
ReplyRoutes::Route* ReplyRoutes::open_route(std::string_view partition, Clock::time_point now) {
  const std::string name(partition);
  Route& opened = routes_.emplace(name, Route{.partition = name, .last_used = now}).first->second;
  open_outlet(opened, opened.actions, topics::kAction, topics::control_loop_qos());
  open_outlet(opened, opened.batches, topics::kActionBatch, topics::batch_qos());
  open_outlet(opened, opened.missions, topics::kMission, topics::control_loop_qos());
  spdlog::debug("reply partition '{}' opened ({} open)", name, routes_.size());
  return &opened;
}

void ReplyRoutes::write_batched(const ActionWriter* writer, const vbrl_msg_ActionCommand& command) {
  writer->write_batched(command);
  if (std::find(unflushed_.begin(), unflushed_.end(), writer->get()) == unflushed_.end()) unflushed_.push_back(writer->get());
}

void ReplyRoutes::write_batched(const BatchWriter* writer, const vbrl_msg_ActionBatch& answers) {
  writer->write_batched(answers);
  if (std::find(unflushed_.begin(), unflushed_.end(), writer->get()) == unflushed_.end()) unflushed_.push_back(writer->get());
}

bool ReplyRoutes::flush() {
  const bool written = !unflushed_.empty();
  for (const dds_entity_t w : unflushed_) dds_write_flush(w);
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
    retired_.push_back({std::move(route.actions.writer), std::move(route.batches.writer), std::move(route.missions.writer)});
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
