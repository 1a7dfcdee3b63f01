// answer_path.cpp: state reports taken in bursts, admitted, answered and flushed
// (answer_path.h).
#include "server/answer_path.h"

#include <spdlog/spdlog.h>

#include <cstring>
#include <optional>
#include <string_view>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/reader_shutdown.h"
#include "server/wire_codec.h"

namespace vbrl {

AnswerPath::AnswerPath(const dds::Participant& participant, std::mutex& learner_mutex, Roles& roles, AgentOwners& owners,
                       ReplyRoutes& routes, AgentRelease& release)
    : learner_mutex_(learner_mutex), roles_(roles), owners_(owners), routes_(routes), release_(release) {
  state_thread_ = std::thread([this] { state_loop(); });
  std::lock_guard lock(learner_mutex_);  // the listener may fire before the identities are set
  reader_ = std::make_unique<dds::Reader<vbrl_msg_StateReport>>(
      participant, topics::kState, topics::control_loop_qos(),
      dds::Reader<vbrl_msg_StateReport>::OnAvailable{[this] { on_available(); }});
  senders_ = std::make_unique<dds::WriterIdentities>(reader_->get());
}

AnswerPath::~AnswerPath() { stop(); }

void AnswerPath::stop() {
  close_reader(reader_, learner_mutex_);
  {
    std::lock_guard lock(burst_mutex_);
    stopping_ = true;
  }
  burst_cv_.notify_one();
  if (state_thread_.joinable()) state_thread_.join();
}

void AnswerPath::on_available() {
  if (answer_inline_) {
    std::lock_guard lock(learner_mutex_);
    drain_locked();
    return;
  }
  bool wake = false;
  {
    std::lock_guard lock(burst_mutex_);
    wake = !burst_pending_;  // a burst already pending will take this sample too
    burst_pending_ = true;
  }
  if (wake) burst_cv_.notify_one();
}

void AnswerPath::state_loop() {
  for (;;) {
    {
      std::unique_lock wait(burst_mutex_);
      burst_cv_.wait(wait, [this] { return burst_pending_ || stopping_; });
      if (stopping_) return;
      burst_pending_ = false;
    }
    std::lock_guard lock(learner_mutex_);
    drain_locked();
  }
}

void AnswerPath::drain_locked() {
  if (!reader_ || !senders_) return;  // still being constructed, or stopped
  const auto now = std::chrono::steady_clock::now();
  try {
    reader_->take_each_with_info([&](const vbrl_msg_StateReport* m, const vbrl_msg_StateReport& key, const dds_sample_info_t& info) {
      if (!m) return release_.on_instance_gone(from_wire(key.agent_id), info, *senders_);
      const std::optional<dds::ParticipantKey> sender = senders_->participant(info.publication_handle);
      if (!sender) return refused_.count(AdmissionRefusal::kNotOwner);  // its writer left before the sample was taken
      answer_locked(*m, *sender, now);
    });
  } catch (const std::exception& e) {
    spdlog::error("state reports: {}", e.what());
  }
  const bool answered = routes_.flush();
  answer_inline_ = roles_.agent_count() <= kInlineAgents || !answered;
}

void AnswerPath::answer_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender,
                               std::chrono::steady_clock::time_point now) {
  // The id must be the sender's (or new to the server), before anything reads the report.
  if (const std::optional<AdmissionRefusal> refused = owners_.admit(from_wire(m.agent_id), sender, now)) {
    return warn_rejected(m, refusal_text(*refused));
  }
  AdmissionRefusal why{};
  const ReplyRoutes::ActionWriter* writer =
      routes_.route(wire_view(m.reply_partition), sender, now, &why);
  if (!writer) {
    const std::uint64_t n = routes_.refused().total();
    if (logs_refusal(n)) {
      spdlog::warn("refused report from '{}' ep {} seq {}: {} ({} refused so far)", from_wire(m.agent_id), m.episode, m.seq,
                   refusal_text(why), n);
    }
    return;
  }
  Learner* learner = roles_.find(wire_view(m.role));
  if (!learner) {
    refused_.count(AdmissionRefusal::kUnknownRole);
    return warn_rejected(m, refusal_text(AdmissionRefusal::kUnknownRole));
  }
  std::optional<StateMsg> s = decode(m);
  if (!s) {
    refused_.count(AdmissionRefusal::kUnknownMode);
    return warn_rejected(m, refusal_text(AdmissionRefusal::kUnknownMode));
  }
  if (!learner->follows_protocol(*s) && !owners_.take_off_protocol_token(s->agent_id, now)) {
    return warn_rejected(m, refusal_text(AdmissionRefusal::kRateLimited));
  }
  if (s->terminated || s->truncated) s->contributor = dds::to_string(sender);  // the curriculum judges episodes by sender
  const Answer a = learner->on_state(*s);
  if (a.rejected) warn_rejected(m, reject_text(*a.rejected));
  if (a.action) routes_.write_batched(writer, action_command(m, *a.action));
}

// Counted over the refusals of the Learner, the owners and this path.
void AnswerPath::warn_rejected(const vbrl_msg_StateReport& m, const char* why) const {
  const std::uint64_t n = roles_.rejected_total() + owners_.refused().total() + refused_.total();
  if (logs_refusal(n)) {
    spdlog::warn("rejected report from '{}' ep {} seq {}: {} ({} rejected so far)", from_wire(m.agent_id), m.episode, m.seq, why, n);
  }
}

}  // namespace vbrl
