// status_liveliness.h: which servers' status writers are alive, as DDS liveliness tells it.
// qserver's status writer offers a short automatic-liveliness lease (topics::status_qos); this
// reader of vbrl/status hears, on Cyclone's listener thread, each writer that loses it (its
// process died or hangs, or it left) and each that regains it. An agent asks lost(writer) of
// the server it is attached to from any thread: real_agent's motor watchdog asks it every few
// milliseconds, so the motors stop within about one lease of a killed server, whatever the
// action loop is doing. Used by agent_channel.cpp.
#pragma once

#include <mutex>
#include <set>

#include "common/dds.h"

namespace vbrl {

class StatusLiveliness {
 public:
  explicit StatusLiveliness(const dds::Participant& participant);
  StatusLiveliness(const StatusLiveliness&) = delete;
  StatusLiveliness& operator=(const StatusLiveliness&) = delete;

  // True once the status writer `publication_handle` lost its liveliness, until it regains it.
  bool lost(dds_instance_handle_t publication_handle) const;

 private:
  static void on_liveliness_changed(dds_entity_t reader, dds_liveliness_changed_status_t status, void* self);
  void changed(const dds_liveliness_changed_status_t& status);

  mutable std::mutex mutex_;
  std::set<dds_instance_handle_t> lost_;
  dds::Entity topic_;
  dds::Entity reader_;  // last: its listener uses everything above
};

}  // namespace vbrl
