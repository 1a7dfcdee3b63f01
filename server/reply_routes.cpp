// reply_routes.cpp: opening, refusing, flushing and retiring the action writers of reply
// partitions (reply_routes.h).
#include "server/reply_routes.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "common/topics.h"

namespace vbrl {

ReplyRoutes::ReplyRoutes(const dds::Participant& participant, AgentOwners& owners, int max_partitions)
    : participant_(participant), owners_(owners), max_partitions_(std::size_t(std::max(max_partitions, 0))) {
  default_route_.writer = std::make_unique<ActionWriter>(participant, topics::kAction, topics::control_loop_qos());
}

const ReplyRoutes::ActionWriter* ReplyRoutes::route(std::string_view partition, const dds::ParticipantKey& sender,
                                                    Clock::time_point now, AdmissionRefusal* why) {
  Route* r = find_route(partition, sender, now, why);
  if (!r) return nullptr;
  if (!r->writer) r->writer = std::make_unique<ActionWriter>(participant_, topics::kAction, topics::control_loop_qos(), r->partition);
  return r->writer.get();
}

const ReplyRoutes::BatchWriter* ReplyRoutes::route_batch(std::string_view partition, const dds::ParticipantKey& sender,
                                                         Clock::time_point now, AdmissionRefusal* why) {
  Route* r = find_route(partition, sender, now, why);
  if (!r) return nullptr;
  if (!r->batch) r->batch = std::make_unique<BatchWriter>(participant_, topics::kActionBatch, topics::batch_qos(), r->partition);
  return r->batch.get();
}

ReplyRoutes::Route* ReplyRoutes::find_route(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now,
                                            AdmissionRefusal* why) {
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

ReplyRoutes::Route* ReplyRoutes::refuse(AdmissionRefusal refusal, AdmissionRefusal* why) {
  refused_.count(refusal);
  *why = refusal;
  return nullptr;
}

ReplyRoutes::Route* ReplyRoutes::open_route(std::string_view partition, Clock::time_point now) {
  const std::string name(partition);
  Route& opened = routes_.emplace(name, Route{name, nullptr, nullptr, now}).first->second;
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

bool ReplyRoutes::unread(const Route& route) {
  return (!route.writer || route.writer->matched() == 0) && (!route.batch || route.batch->matched() == 0);
}

void ReplyRoutes::prune(double idle_s, Clock::time_point now) {
  for (auto it = routes_.begin(); it != routes_.end();) {
    Route& route = it->second;
    const bool idle = unread(route) && std::chrono::duration<double>(now - route.last_used).count() >= idle_s;
    if (!idle) {
      ++it;
      continue;
    }
    retired_.push_back({std::move(route.writer), std::move(route.batch)});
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
