// dds_feeds.cpp: DDS samples into the live model.
#include "dashboard/dds_feeds.h"

#include <spdlog/spdlog.h>

#include <cstring>
#include <optional>

#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl::dashboard {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

DdsFeeds::DdsFeeds(const dds::Participant& participant, LiveModel& model, std::string client_id, ServerAttachment& attachment,
                   Refusals& refusals)
    : model_(model),
      client_id_(std::move(client_id)),
      attachment_(attachment),
      refusals_(refusals),
      view_writer_(participant, topics::kViewRequest, topics::view_request_qos()),
      actions_(participant, model, attachment, refusals),
      status_reader_(participant, topics::kStatus, topics::status_qos(),
                     dds::Reader<vbrl_msg_ServerStatus>::OnAvailable{[this] { take_status(); }}),
      state_reader_(participant, topics::kState, topics::control_loop_qos(),
                    dds::Reader<vbrl_msg_StateReport>::OnAvailable{[this] { take_reports(); }}),
      batch_reader_(participant, topics::kStateBatch, topics::batch_qos(),
                    dds::Reader<vbrl_msg_StateBatch>::OnAvailable{[this] { take_batches(); }}),
      pose_reader_(participant, topics::kSimPose, topics::sim_pose_qos(), dds::Reader<vbrl_msg_SimPose>::OnAvailable{[this] { take_poses(); }}),
      frame_reader_(participant, topics::kSimFrame, topics::sim_frame_qos(),
                    dds::Reader<vbrl_msg_SimFrame>::OnAvailable{[this] { take_frames(); }}) {}

void DdsFeeds::count_foreign(LiveModel::Taken taken, std::atomic<std::uint64_t>& counter) {
  if (taken == LiveModel::Taken::kForeign) ++counter;
}

// Each take_* runs on a listener thread: a failure is reported, never thrown into Cyclone.
void DdsFeeds::take_status() {
  try {
    status_reader_.take_each_with_info([&](const vbrl_msg_ServerStatus* s, const vbrl_msg_ServerStatus&, const dds_sample_info_t& info) {
      if (!s) return;
      const std::optional<dds::ParticipantKey> writer = status_senders_.of(status_reader_.get(), info);
      if (!writer) return;  // its writer left before the sample was taken: nobody to attach to
      if (!attachment_.accept_status(status_reader_.get(), *writer, from_wire(s->server_id))) {
        ++refusals_.status_foreign;
        return;
      }
      model_.on_status(*s, Clock::now());
    });
  } catch (const dds::DdsError& e) {
    spdlog::warn("dashboard: reading vbrl/status failed: {}", e.what());
  }
}

// Reports, and the end of an agent's instance (its writer gone, or disposed as it left).
void DdsFeeds::take_reports() {
  try {
    const auto now = Clock::now();
    state_reader_.take_each_with_info([&](const vbrl_msg_StateReport* r, const vbrl_msg_StateReport& key, const dds_sample_info_t& info) {
      if (r) {
        const std::optional<dds::ParticipantKey> writer = state_senders_.of(state_reader_.get(), info);
        if (writer) take_report(*r, *writer, now);
      } else if (info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED) {  // disposed: only by the agent's own process
        model_.on_agent_left(from_wire(key.agent_id),
                             state_senders_.of(state_reader_.get(), info));
      } else if (info.instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) {
        model_.on_agent_left(from_wire(key.agent_id), std::nullopt);
      }
    });
  } catch (const dds::DdsError& e) {
    spdlog::warn("dashboard: reading vbrl/state failed: {}", e.what());
  }
}

void DdsFeeds::take_report(const vbrl_msg_StateReport& r, const dds::ParticipantKey& writer, ActionFeeds::Clock::time_point now) {
  const LiveModel::Taken taken = model_.on_report(r, writer, now);
  count_foreign(taken, refusals_.report_foreign);
  if (taken == LiveModel::Taken::kTaken) actions_.note(wire_view(r.reply_partition), now);
}

void DdsFeeds::take_batches() {
  try {
    const auto now = Clock::now();
    batch_reader_.take_each_with_info([&](const vbrl_msg_StateBatch* b, const vbrl_msg_StateBatch&, const dds_sample_info_t& info) {
      if (!b) return;
      const std::optional<dds::ParticipantKey> writer = batch_senders_.of(batch_reader_.get(), info);
      if (!writer) return;
      for (std::uint32_t i = 0; i < b->reports._length; ++i) take_report(b->reports._buffer[i], *writer, now);
      if (b->reports._length > 0) actions_.note(wire_view(b->reply_partition), now);
    });
  } catch (const dds::DdsError& e) {
    spdlog::warn("dashboard: reading vbrl/state_batch failed: {}", e.what());
  }
}

void DdsFeeds::take_poses() {
  try {
    pose_reader_.take_each_with_info([&](const vbrl_msg_SimPose* p, const vbrl_msg_SimPose&, const dds_sample_info_t& info) {
      if (p) count_foreign(model_.on_pose(*p, pose_senders_.of(pose_reader_.get(), info)), refusals_.pose_foreign);
    });
  } catch (const dds::DdsError& e) {
    spdlog::warn("dashboard: reading vbrl/sim_pose failed: {}", e.what());
  }
}

void DdsFeeds::take_frames() {
  try {
    frame_reader_.take_each_with_info([&](const vbrl_msg_SimFrame* f, const vbrl_msg_SimFrame&, const dds_sample_info_t& info) {
      if (f) count_foreign(model_.on_frame(*f, frame_senders_.of(frame_reader_.get(), info)), refusals_.frame_foreign);
    });
  } catch (const dds::DdsError& e) {
    spdlog::warn("dashboard: reading vbrl/sim_frame failed: {}", e.what());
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
