// agent_release.cpp: freeing agent ids (agent_release.h).
#include "server/agent_release.h"

#include <malloc.h>

namespace vbrl {

void AgentRelease::on_instance_gone(const std::string& agent_id, const dds_sample_info_t& info, dds::WriterIdentities& senders) {
  if (info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED) {
    disposed(agent_id, senders.participant(info.publication_handle));
  } else if (info.instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) {
    writer_left(agent_id);
  }
}

void AgentRelease::writer_left(const std::string& agent_id) {
  if (owners_.release(agent_id)) free(agent_id);
}

void AgentRelease::disposed(const std::string& agent_id, const std::optional<dds::ParticipantKey>& by) {
  if (!by || !owners_.owned_by(agent_id, *by)) return;
  if (owners_.release(agent_id)) free(agent_id);
}

void AgentRelease::expire_idle(std::chrono::steady_clock::time_point now) {
  for (const std::string& id : owners_.expire(now)) free(id);
  trim_memory();
}

void AgentRelease::free(const std::string& agent_id) {
  roles_.forget_agent(agent_id);
  for (const dds::ParticipantKey& gone : owners_.take_departed()) roles_.forget_contributor(dds::to_string(gone));
  ++freed_;
}

void AgentRelease::trim_memory() {
  if (freed_ - freed_at_trim_ < kTrimEvery) return;
  malloc_trim(0);
  freed_at_trim_ = freed_;
}

}  // namespace vbrl
