// agent_owners.cpp: claims, shares and expiry of agent ids.
#include "server/agent_owners.h"

#include <algorithm>

namespace vbrl {

std::optional<AdmissionRefusal> AgentOwners::admit(std::string_view id, const dds::ParticipantKey& sender, Clock::time_point now) {
  if (const auto it = owners_.find(id); it != owners_.end()) {
    if (it->second.participant != sender) return refuse(AdmissionRefusal::kNotOwner);
    it->second.last_seen = now;
    return std::nullopt;
  }
  Peer& peer = peers_[sender];
  if (peer.agents >= config_.max_agents || owners_.size() >= std::size_t(config_.max_total_agents)) {
    drop_peer_if_empty(sender);
    return refuse(AdmissionRefusal::kAgentLimit);
  }
  ++peer.agents;
  owners_.emplace(std::string(id), Owner{sender, now, Bucket{config_.off_protocol_burst, now}});
  return std::nullopt;
}

bool AgentOwners::Bucket::has_token(double per_s, double burst, Clock::time_point now) {
  const double elapsed_s = std::chrono::duration<double>(now - refilled).count();
  tokens = std::min(burst, tokens + per_s * elapsed_s);
  refilled = now;
  return tokens >= 1.0;
}

std::optional<AdmissionRefusal> AgentOwners::take_off_protocol_token(const std::string& id, Clock::time_point now) {
  const auto it = owners_.find(id);
  if (it == owners_.end()) return refuse(AdmissionRefusal::kRateLimited);
  Bucket& own = it->second.off_protocol;
  if (!own.has_token(config_.off_protocol_per_s, config_.off_protocol_burst, now)) return refuse(AdmissionRefusal::kRateLimited);
  Peer& peer = peers_[it->second.participant];
  if (!peer.off_protocol) peer.off_protocol = Bucket{config_.off_protocol_per_participant_burst, now};
  if (!peer.off_protocol->has_token(config_.off_protocol_per_participant_per_s, config_.off_protocol_per_participant_burst, now)) {
    return refuse(AdmissionRefusal::kParticipantRateLimited);
  }
  own.tokens -= 1.0;
  peer.off_protocol->tokens -= 1.0;
  return std::nullopt;
}

bool AgentOwners::admit_partition(const std::string& partition, const dds::ParticipantKey& sender) {
  if (partitions_.count(partition)) return true;  // open already: whoever named it first pays for it
  Peer& peer = peers_[sender];
  if (peer.partitions >= config_.max_partitions) {
    drop_peer_if_empty(sender);
    return false;
  }
  ++peer.partitions;
  partitions_.emplace(partition, sender);
  return true;
}

void AgentOwners::partition_closed(const std::string& partition) {
  const auto it = partitions_.find(partition);
  if (it == partitions_.end()) return;
  const dds::ParticipantKey p = it->second;
  partitions_.erase(it);
  if (const auto peer = peers_.find(p); peer != peers_.end()) --peer->second.partitions;
  drop_peer_if_empty(p);
}

bool AgentOwners::release(const std::string& id) {
  const auto it = owners_.find(id);
  if (it == owners_.end()) return false;
  const dds::ParticipantKey p = it->second.participant;
  owners_.erase(it);
  if (const auto peer = peers_.find(p); peer != peers_.end() && --peer->second.agents <= 0) departed_.push_back(p);
  drop_peer_if_empty(p);
  return true;
}

bool AgentOwners::owned_by(const std::string& id, const dds::ParticipantKey& p) const {
  const auto it = owners_.find(id);
  return it != owners_.end() && it->second.participant == p;
}

std::vector<std::string> AgentOwners::expire(Clock::time_point now) {
  std::vector<std::string> idle;
  const auto limit = std::chrono::duration<double>(config_.idle_s);
  for (const auto& [id, owner] : owners_)
    if (now - owner.last_seen > limit) idle.push_back(id);
  for (const std::string& id : idle) release(id);
  return idle;
}

std::optional<AdmissionRefusal> AgentOwners::refuse(AdmissionRefusal why) {
  refused_.count(why);
  return why;
}

void AgentOwners::drop_peer_if_empty(const dds::ParticipantKey& p) {
  const auto it = peers_.find(p);
  if (it != peers_.end() && it->second.agents <= 0 && it->second.partitions <= 0) peers_.erase(it);
}

}  // namespace vbrl
