// dds_feeds.cpp: DDS samples into the live model.
#include "dashboard/dds_feeds.h"

#include <spdlog/spdlog.h>

#include <cstring>

#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl::dashboard {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

DdsFeeds::DdsFeeds(const dds::Participant& participant, LiveModel& model, std::string client_id)
    : model_(model),
      client_id_(std::move(client_id)),
      view_writer_(participant, topics::kViewRequest, topics::view_request_qos()),
      actions_(participant, model),
      status_reader_(participant, topics::kStatus, topics::status_qos(),
                     [this](const vbrl_msg_ServerStatus& s) { model_.on_status(s, Clock::now()); }),
      state_reader_(participant, topics::kState, topics::control_loop_qos(),
                    dds::Reader<vbrl_msg_StateReport>::OnAvailable{[this] { take_reports(); }}),
      pose_reader_(participant, topics::kSimPose, topics::sim_pose_qos(), [this](const vbrl_msg_SimPose& p) { model_.on_pose(p); }),
      frame_reader_(participant, topics::kSimFrame, topics::sim_frame_qos(), [this](const vbrl_msg_SimFrame& f) { model_.on_frame(f); }) {}

// Reports, and the end of an agent's instance (its writer gone, or disposed as it left).
void DdsFeeds::take_reports() {
  try {
    const auto now = Clock::now();
    state_reader_.take_each_with_info([&](const vbrl_msg_StateReport* r, const vbrl_msg_StateReport& key, const dds_sample_info_t& info) {
      if (r) {
        model_.on_report(*r, now);
        actions_.note(wire_view(r->reply_partition), now);
      } else if (info.instance_state != DDS_IST_ALIVE) {
        model_.on_agent_left(from_wire(key.agent_id));
      }
    });
  } catch (const dds::DdsError& e) {  // on a listener thread: reported, never thrown into Cyclone
    spdlog::warn("dashboard: reading vbrl/state failed: {}", e.what());
  }
}

void DdsFeeds::request_view(const std::string& agent_id) {
  vbrl_msg_ViewRequest r{};
  to_wire(r.client_id, client_id_);
  to_wire(r.agent_id, agent_id);
  r.frames = true;
  view_writer_.write(r);
}

}  // namespace vbrl::dashboard
