// agent_channel.cpp: the agent process's DDS entities, created in the protocol's order.
#include "common/wire_string.h"
#include "robot_agent/link/agent_channel.h"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cstring>
#include <stdexcept>

namespace vbrl {

AgentChannel::AgentChannel(int domain)
    : domain_(domain),
      partition_(topics::process_reply_partition()),
      participant_(domain),
      state_writer_(participant_, topics::kState, topics::control_loop_qos()),
      mission_writer_(participant_, topics::kMissionRequest, topics::control_loop_qos()),
      action_reader_(participant_, topics::kAction, topics::control_loop_qos(), {}, partition_),
      mission_reader_(participant_, topics::kMission, topics::control_loop_qos()),
      waitset_(participant_),
      status_reader_(participant_, topics::kStatus, topics::status_qos()) {
  waitset_.attach_reader(action_reader_.get());
  waitset_.attach_reader(mission_reader_.get());
}

void AgentChannel::connect(std::chrono::milliseconds timeout, bool missions) {
  const bool ok = dds::wait_for_match(state_writer_, 1, timeout) &&
                  (!missions || (dds::wait_for_match(mission_writer_, 1, timeout) && dds::wait_for_match(mission_reader_, 1, timeout)));
  if (!ok) throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", domain_, timeout.count() / 1000.0));
}

void AgentChannel::attach(const dds::ParticipantKey& server, const std::string& server_id, std::uint32_t layout_code, bool pinned) {
  server_ = server;
  server_id_ = server_id;
  layout_code_ = layout_code;
  pinned_ = pinned;
  server_gone_ = false;
  successor_.reset();
}

void AgentChannel::follow_server() {
  if (!server_) return;
  status_reader_.take_each_with_info([&](const vbrl_msg_ServerStatus* s, const vbrl_msg_ServerStatus& key, const dds_sample_info_t& info) {
    const std::string id = from_wire(key.server_id);
    if (!s) {
      if (id == server_id_ && info.instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) server_gone_ = true;
      return;
    }
    const std::optional<dds::ParticipantKey> p = status_senders_.participant(info.publication_handle);
    if (!p || *p == *server_ || s->state_layout != layout_code_ || (pinned_ && id != server_id_)) return;
    successor_ = std::make_pair(*p, id);
    if (id == server_id_) server_gone_ = true;  // the same server (its store, its host) restarted
  });
  if (!server_gone_ || !successor_) return;
  spdlog::info("qserver '{}' is gone; attached to '{}'", server_id_, successor_->second);
  attach(successor_->first, successor_->second, layout_code_, pinned_);
  ++reattached_;
}

bool AgentChannel::from_server(dds::WriterIdentities& senders, const dds_sample_info_t& info) {
  const std::optional<dds::ParticipantKey> p = senders.participant(info.publication_handle);
  const bool ok = server_ && p && *p == *server_;
  foreign_ += !ok;
  return ok;
}

void AgentChannel::leave(const vbrl_msg_StateReport& last_report, const vbrl_msg_MissionRequest& last_request, bool missions) {
  state_writer_.dispose(last_report);
  if (missions) mission_writer_.dispose(last_request);
}

void AgentChannel::flush() {
  state_writer_.flush();
  mission_writer_.flush();
}

}  // namespace vbrl
