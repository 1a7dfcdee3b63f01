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
  batch_reader_ = std::make_unique<dds::Reader<vbrl_msg_StateBatch>>(
      participant, topics::kStateBatch, topics::batch_qos(),
      dds::Reader<vbrl_msg_StateBatch>::OnAvailable{[this] { on_available(); }});
  batch_senders_ = std::make_unique<dds::WriterIdentities>(batch_reader_->get());
}

AnswerPath::~AnswerPath() { stop(); }

void AnswerPath::stop() {
  close_reader(batch_reader_, learner_mutex_);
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
  const auto now = std::chrono::steady_clock::now();
  try {
    take_reports_locked(now);
    take_batches_locked(now);
  } catch (const std::exception& e) {
    spdlog::error("state reports: {}", e.what());
  }
  const bool answered = routes_.flush();
  answer_inline_ = roles_.agent_count() <= kInlineAgents || !answered;
}

void AnswerPath::take_reports_locked(TimePoint now) {
  if (!reader_ || !senders_) return;  // still being constructed, or stopped
  reader_->take_each_with_info([&](const vbrl_msg_StateReport* m, const vbrl_msg_StateReport& key, const dds_sample_info_t& info) {
    if (!m) return release_.on_instance_gone(from_wire(key.agent_id), info, *senders_);
    const std::optional<dds::ParticipantKey> sender = senders_->participant(info.publication_handle);
    if (!sender) return refused_.count(AdmissionRefusal::kNotOwner);  // its writer left before the sample was taken
    answer_locked(*m, *sender, now);
  });
}

void AnswerPath::take_batches_locked(TimePoint now) {
  if (!batch_reader_ || !batch_senders_) return;
  batch_reader_->take_each_with_info([&](const vbrl_msg_StateBatch* b, const vbrl_msg_StateBatch& key, const dds_sample_info_t& info) {
    if (!b) return batch_gone_locked(from_wire(key.batch_id), info);
    const std::optional<dds::ParticipantKey> sender = batch_senders_->participant(info.publication_handle);
    if (!sender) return refused_.count(AdmissionRefusal::kNotOwner);
    answer_batch_locked(*b, *sender, now);
  });
}

void AnswerPath::answer_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender, TimePoint now) {
  if (!admit_locked(m, sender, now)) return;
  AdmissionRefusal why{};
  const ReplyRoutes::ActionWriter* writer = routes_.route(wire_view(m.reply_partition), sender, now, &why);
  if (!writer) return warn_unrouted(&m, why);
  if (const std::optional<vbrl_msg_ActionCommand> command = learn_locked(m, sender, now)) routes_.write_batched(writer, *command);
}

// Routed once for all its entries: a batch whose answer cannot be delivered changes nothing.
void AnswerPath::answer_batch_locked(const vbrl_msg_StateBatch& b, const dds::ParticipantKey& sender, TimePoint now) {
  const std::string_view partition = wire_view(b.reply_partition);
  AdmissionRefusal why{};
  const ReplyRoutes::BatchWriter* writer = routes_.route_batch(partition, sender, now, &why);
  if (!writer) return warn_unrouted(nullptr, why);
  if (b.reports._length > vbrl_msg_MAX_BATCH) {  // its answer could not be written: the whole batch is refused
    refused_.count(AdmissionRefusal::kOversizedBatch);
    if (logs_refusal(refused_.by_reason().at(AdmissionRefusal::kOversizedBatch))) {
      spdlog::warn("refused a batch of {} reports: {}", b.reports._length, refusal_text(AdmissionRefusal::kOversizedBatch));
    }
    return;
  }
  batch_answers_.clear();
  BatchMembers::Ids* members = nullptr;  // the batch's, looked up at its first admitted entry
  for (std::uint32_t i = 0; i < b.reports._length; ++i) {
    const vbrl_msg_StateReport& m = b.reports._buffer[i];
    if (!admit_locked(m, sender, now)) continue;
    if (!members) members = &batch_members_.of(wire_view(b.batch_id));
    BatchMembers::note(*members, wire_view(m.agent_id), sender);
    const std::string_view own = wire_view(m.reply_partition);
    if (!own.empty() && own != partition) {  // the answer goes to the batch's partition: no other may be named
      refused_.count(AdmissionRefusal::kBadReplyPartition);
      warn_rejected(m, refusal_text(AdmissionRefusal::kBadReplyPartition));
      continue;
    }
    if (const std::optional<vbrl_msg_ActionCommand> command = learn_locked(m, sender, now)) batch_answers_.push_back(*command);
  }
  if (batch_answers_.empty()) return;
  vbrl_msg_ActionBatch answer{};
  std::memcpy(answer.batch_id, b.batch_id, sizeof answer.batch_id);
  answer.batch_id[sizeof answer.batch_id - 1] = '\0';
  answer.batch_seq = b.batch_seq;
  answer.actions._length = answer.actions._maximum = std::uint32_t(batch_answers_.size());
  answer.actions._buffer = batch_answers_.data();
  answer.actions._release = false;
  routes_.write_batched(writer, answer);
}

// Every id the batch carried ends with it, while the participant that sent it there still
// owns it: freed as a single report's instance would be (a dispose only by that owner).
void AnswerPath::batch_gone_locked(const std::string& batch_id, const dds_sample_info_t& info) {
  const bool disposed = info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED;
  const std::optional<dds::ParticipantKey> by = disposed ? batch_senders_->participant(info.publication_handle) : std::nullopt;
  for (const auto& [id, sender] : batch_members_.take(batch_id)) {
    if (!owners_.owned_by(id, sender)) continue;  // freed since, and perhaps another's now
    if (!disposed) {
      release_.writer_left(id);
    } else if (by == sender) {
      release_.disposed(id, by);
    } else {
      batch_members_.add(batch_id, id, sender);  // a dispose by anyone else ends nothing
    }
  }
}

bool AnswerPath::admit_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender, TimePoint now) {
  // The id must be the sender's (or new to the server), before anything reads the report.
  const std::optional<AdmissionRefusal> refused = owners_.admit(wire_view(m.agent_id), sender, now);
  if (refused) warn_rejected(m, refusal_text(*refused));
  return !refused;
}

std::optional<vbrl_msg_ActionCommand> AnswerPath::learn_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender,
                                                               TimePoint now) {
  Learner* learner = roles_.find(wire_view(m.role));
  if (!learner) {
    refused_.count(AdmissionRefusal::kUnknownRole);
    warn_rejected(m, refusal_text(AdmissionRefusal::kUnknownRole));
    return std::nullopt;
  }
  std::optional<StateMsg> s = decode(m);
  if (!s) {
    refused_.count(AdmissionRefusal::kUnknownMode);
    warn_rejected(m, refusal_text(AdmissionRefusal::kUnknownMode));
    return std::nullopt;
  }
  if (!learner->follows_protocol(*s)) {
    if (const auto refused = owners_.take_off_protocol_token(s->agent_id, now)) {
      warn_rejected(m, refusal_text(*refused));
      return std::nullopt;
    }
  }
  if (s->terminated || s->truncated) s->contributor = dds::to_string(sender);  // the curriculum judges episodes by sender
  const Answer a = learner->on_state(*s);
  if (a.rejected) warn_rejected(m, reject_text(*a.rejected));
  if (!a.action) return std::nullopt;
  return action_command(m, *a.action);
}

void AnswerPath::warn_unrouted(const vbrl_msg_StateReport* m, AdmissionRefusal why) const {
  const std::uint64_t n = routes_.refused().total();
  if (!logs_refusal(n)) return;
  if (m) {
    spdlog::warn("refused report from '{}' ep {} seq {}: {} ({} refused so far)", from_wire(m->agent_id), m->episode, m->seq,
                 refusal_text(why), n);
  } else {
    spdlog::warn("refused a batch of reports: {} ({} refused so far)", refusal_text(why), n);
  }
}

// Counted over the refusals of the Learner, the owners and this path.
void AnswerPath::warn_rejected(const vbrl_msg_StateReport& m, const char* why) const {
  const std::uint64_t n = roles_.rejected_total() + owners_.refused().total() + refused_.total();
  if (logs_refusal(n)) {
    spdlog::warn("rejected report from '{}' ep {} seq {}: {} ({} rejected so far)", from_wire(m.agent_id), m.episode, m.seq, why, n);
  }
}

}  // namespace vbrl
