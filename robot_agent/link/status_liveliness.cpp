// status_liveliness.cpp: the liveliness listener and the set of writers it found lost.
#include "robot_agent/link/status_liveliness.h"

#include "common/topics.h"

namespace vbrl {

StatusLiveliness::StatusLiveliness(const dds::Participant& participant)
    : topic_(dds::make_topic<vbrl_msg_ServerStatus>(participant, topics::kStatus, topics::status_qos())) {
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_liveliness_changed(listener, &StatusLiveliness::on_liveliness_changed);
  const dds_entity_t reader = dds_create_reader(participant.get(), topic_.get(), topics::status_qos().get(), listener);
  dds_delete_listener(listener);
  reader_ = dds::Entity(dds::check(reader, "dds_create_reader vbrl/status (liveliness)"));
}

bool StatusLiveliness::lost(dds_instance_handle_t publication_handle) const {
  std::lock_guard lock(mutex_);
  return lost_.count(publication_handle) > 0;
}

// On Cyclone's thread, once per change: the change counts say whether the writer named by
// last_publication_handle became alive or stopped being so (not alive, or gone).
void StatusLiveliness::on_liveliness_changed(dds_entity_t, dds_liveliness_changed_status_t status, void* self) {
  static_cast<StatusLiveliness*>(self)->changed(status);
}

void StatusLiveliness::changed(const dds_liveliness_changed_status_t& status) {
  std::lock_guard lock(mutex_);
  if (status.alive_count_change > 0) {
    lost_.erase(status.last_publication_handle);
  } else if (status.alive_count_change < 0 || status.not_alive_count_change > 0) {
    lost_.insert(status.last_publication_handle);  // kept once gone: a dead server stays lost
  }
}

}  // namespace vbrl
