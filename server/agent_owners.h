// agent_owners.h: which DDS participant each agent id belongs to, and what each participant
// may hold. An id belongs to the participant whose writer first used it (a report or a
// mission request); a message under that id from any other participant is refused
// (AdmissionRefusal::kNotOwner), so no peer can steer, stall or teach through another's robot. A
// participant holds at most max_agents ids and names at most max_partitions reply partitions,
// and all of them together at most max_total_agents ids, so no peer (nor several in one
// process) can exhaust the server's records or its action writers. An id is freed when its
// writer goes away (its instance has no writers left, or its owner disposed it: agents do on
// exit) or when it has been idle for idle_s. It counts the refusals it makes (admit's and
// the rate limit's). Used by the answer path and the mission service; pure bookkeeping, no DDS.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/dds_identity.h"
#include "common/string_map.h"
#include "server/admission.h"

namespace vbrl {

struct AgentOwnersConfig {
  int max_agents = 4096;     // agent ids per participant (sim_agent runs up to 4096 robots in one process)
  int max_partitions = 8;    // reply partitions a participant may name (an agent process uses one)
  double idle_s = 60.0;      // an id with no message for this long is freed
  // Off-protocol reports (a restart, a resend, a report out of order: anything but the seq 0
  // that opens an episode when none is open, or the seq + 1 that follows the server's answer)
  // each take a token from the id's bucket, which refills at off_protocol_per_s up to
  // off_protocol_burst; an empty bucket refuses them (AdmissionRefusal::kRateLimited). An agent
  // that follows the protocol needs none, and its resends come once a second.
  double off_protocol_per_s = 10.0;
  double off_protocol_burst = 20.0;
  // The same reports also take a token from their participant's bucket, so that ids spread
  // over cannot multiply the budget: 4096 ids of one participant restarting in turn had 40,960
  // reports a second admitted and answered (issue 30's id flood). A process whose robots all
  // resend at once (a lost server) gets the rest in at this rate, one resend a second each.
  double off_protocol_per_participant_per_s = 256.0;
  double off_protocol_per_participant_burst = 512.0;
  int max_total_agents = 16384;  // agent ids of all participants together (about 1.3 kB each with their records)
};

class AgentOwners {
 public:
  using Clock = std::chrono::steady_clock;
  explicit AgentOwners(const AgentOwnersConfig& config = {}) : config_(config) {}

  // May `sender` send under `id` now? Claims a new id for it; nullopt when it may, else why
  // not (counted).
  std::optional<AdmissionRefusal> admit(std::string_view id, const dds::ParticipantKey& sender, Clock::time_point now);
  // May `sender` name `partition` as a reply partition? Counts it against its share once.
  bool admit_partition(const std::string& partition, const dds::ParticipantKey& sender);
  void partition_closed(const std::string& partition);  // the server dropped its writer

  // The id's writer went away: freed. False when the id was not held.
  bool release(const std::string& id);
  bool owned_by(const std::string& id, const dds::ParticipantKey& p) const;
  // Takes one token from the (admitted) id's bucket and one from its participant's for an
  // off-protocol report; nullopt when both had one, else why not (counted; nothing taken).
  std::optional<AdmissionRefusal> take_off_protocol_token(const std::string& id, Clock::time_point now);
  // Frees and returns the ids idle for longer than idle_s.
  std::vector<std::string> expire(Clock::time_point now);
  // The participants whose last agent id was released since the last call, forgotten here.
  std::vector<dds::ParticipantKey> take_departed() { return std::exchange(departed_, {}); }

  std::size_t agents() const { return owners_.size(); }
  std::size_t participants() const { return peers_.size(); }
  const AgentOwnersConfig& config() const { return config_; }
  const AdmissionCounts& refused() const { return refused_; }

 private:
  // A token bucket: tokens += rate * elapsed, at most the burst; one token per report.
  struct Bucket {
    double tokens = 0.0;         // off-protocol reports that may still come now
    Clock::time_point refilled;  // when tokens was last brought up to date
    bool has_token(double per_s, double burst, Clock::time_point now);
  };
  struct Owner {
    dds::ParticipantKey participant;
    Clock::time_point last_seen;
    Bucket off_protocol;
  };
  struct Peer {
    int agents = 0;
    int partitions = 0;
    std::optional<Bucket> off_protocol;  // filled at its first off-protocol report
  };
  void drop_peer_if_empty(const dds::ParticipantKey& p);
  std::optional<AdmissionRefusal> refuse(AdmissionRefusal why);  // counts it, returns it

  AgentOwnersConfig config_;
  StringMap<Owner> owners_;
  std::map<dds::ParticipantKey, Peer> peers_;
  std::unordered_map<std::string, dds::ParticipantKey> partitions_;  // reply partition -> who named it first
  AdmissionCounts refused_;
  std::vector<dds::ParticipantKey> departed_;  // last id released, not yet taken
};

}  // namespace vbrl
