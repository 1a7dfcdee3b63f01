// mission_service.cpp: mission requests admitted and answered (mission_service.h).
#include "server/mission_service.h"

#include <spdlog/spdlog.h>

#include <optional>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/reader_shutdown.h"
#include "server/wire_codec.h"

namespace vbrl {

MissionService::MissionService(const dds::Participant& participant, std::mutex& learner_mutex, Roles& roles,
                               AgentOwners& owners, ReplyRoutes& routes, AgentRelease& release, AnswerPath& answers)
    : learner_mutex_(learner_mutex), roles_(roles), owners_(owners), routes_(routes), release_(release), answers_(answers) {
  std::lock_guard lock(learner_mutex_);  // the listener may fire before the identities are set
  reader_ = std::make_unique<dds::Reader<vbrl_msg_MissionRequest>>(
      participant, topics::kMissionRequest, topics::control_loop_qos(),
      dds::Reader<vbrl_msg_MissionRequest>::OnAvailable{[this] { on_available(); }});
  senders_ = std::make_unique<dds::WriterIdentities>(reader_->get());
}

MissionService::~MissionService() { stop(); }

void MissionService::stop() { close_reader(reader_, learner_mutex_); }

void MissionService::on_available() {
  std::lock_guard lock(learner_mutex_);
  if (!reader_ || !senders_) return;  // still being constructed, or stopped
  answers_.drain_locked();
  const auto now = std::chrono::steady_clock::now();
  try {
    reader_->take_each_with_info([&](const vbrl_msg_MissionRequest* m, const vbrl_msg_MissionRequest& key, const dds_sample_info_t& info) {
      if (!m) return release_.on_instance_gone(from_wire(key.agent_id), info, *senders_);
      const std::optional<dds::ParticipantKey> sender = senders_->participant(info.publication_handle);
      if (!sender) return refused_.count(AdmissionRefusal::kNotOwner);  // its writer left before the sample was taken
      if (owners_.admit(wire_view(m->agent_id), *sender, now)) return;  // refused, and counted by the owners
      answer_locked(*m, *sender, now);
    });
  } catch (const std::exception& e) {
    spdlog::error("mission requests: {}", e.what());
  }
}

void MissionService::answer_locked(const vbrl_msg_MissionRequest& m, const dds::ParticipantKey& sender,
                                   std::chrono::steady_clock::time_point now) {
  AdmissionRefusal no_route{};
  const ReplyRoutes::MissionWriter* writer = routes_.mission_route(wire_view(m.reply_partition), sender, now, &no_route);
  if (!writer) {
    const std::uint64_t n = routes_.refused().total();
    if (logs_refusal(n)) spdlog::warn("refused mission request from '{}': {} ({} refused so far)", from_wire(m.agent_id), refusal_text(no_route), n);
    return;
  }
  Learner* learner = roles_.find(wire_view(m.role));
  if (!learner) {
    refused_.count(AdmissionRefusal::kUnknownRole);
    if (logs_refusal(refused_.total())) spdlog::warn("refused mission request from '{}': {}", from_wire(m.agent_id), refusal_text(AdmissionRefusal::kUnknownRole));
    return;
  }
  RejectReason why{};
  const auto mission = learner->on_mission_request(from_wire(m.agent_id), m.episode, &why);
  if (!mission) {
    spdlog::warn("rejected mission request: {}", reject_text(why));
    return;
  }
  writer->write(mission_message(m, *mission));
}

}  // namespace vbrl
