// agent_release.h: the end of an agent id. An id is freed when its writer goes away (its
// instance has no writers left), when its owner disposes it (agents do on exit; a dispose by
// any other participant is ignored, since any peer can dispose any instance), or when it has
// sent nothing for AgentOwnersConfig::idle_s. Freeing drops both its claim (agent_owners.h)
// and its record in the Learner (an episode in flight is abandoned; nothing learned changes),
// and when it was its participant's last id, that participant's curriculum windows,
// and once many ids have gone the freed memory is returned to the system (a peer that came
// with 10,000 ids and left). Used by the answer path and the mission service (instances that
// end) and by the node's tick (idle ids), under the learner's mutex.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "common/dds_identity.h"
#include "server/agent_owners.h"
#include "server/roles.h"

namespace vbrl {

class AgentRelease {
 public:
  AgentRelease(AgentOwners& owners, Roles& roles) : owners_(owners), roles_(roles) {}

  // A sample that is no instance's data but its end (dds_sample_info_t::valid_data false) on a
  // reader whose writers `senders` knows: dispatched to writer_left or disposed.
  void on_instance_gone(const std::string& agent_id, const dds_sample_info_t& info, dds::WriterIdentities& senders);
  void writer_left(const std::string& agent_id);
  // `by`: the participant of the writer that disposed it (nullopt when that writer left).
  void disposed(const std::string& agent_id, const std::optional<dds::ParticipantKey>& by);
  void expire_idle(std::chrono::steady_clock::time_point now);

  std::uint64_t freed() const { return freed_; }  // ids freed since the server started

 private:
  static constexpr std::uint64_t kTrimEvery = 256;  // ids freed between returns of memory
  void free(const std::string& agent_id);
  void trim_memory();

  AgentOwners& owners_;
  Roles& roles_;
  std::uint64_t freed_ = 0;
  std::uint64_t freed_at_trim_ = 0;  // freed_ when memory was last returned
};

}  // namespace vbrl
