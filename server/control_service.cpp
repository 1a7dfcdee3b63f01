// control_service.cpp: control requests checked, answered and refused (control_service.h).
#include "server/control_service.h"

#include <spdlog/spdlog.h>

#include <cstring>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/reader_shutdown.h"
#include "server/wire_codec.h"

namespace vbrl {

ControlService::ControlService(const dds::Participant& participant, std::mutex& learner_mutex, Roles& roles,
                               AnswerPath& answers, Checkpointer& checkpointer, const ControlFiles& files, StatusLocked status_locked,
                               const ControlBudgetConfig& budget)
    : learner_mutex_(learner_mutex),
      roles_(roles),
      answers_(answers),
      checkpointer_(checkpointer),
      files_(files),
      status_locked_(std::move(status_locked)),
      budget_(budget),
      replies_(participant) {
  std::lock_guard lock(learner_mutex_);  // on_available waits for the senders
  reader_ = std::make_unique<RequestReader>(participant, topics::kControlRequest, topics::control_qos(),
                                            RequestReader::OnAvailable{[this] { on_available(ControlTopic::kRead); }});
  senders_ = std::make_unique<dds::WriterIdentities>(reader_->get());
  change_reader_ = std::make_unique<RequestReader>(participant, topics::kControlChange, topics::control_qos(),
                                                   RequestReader::OnAvailable{[this] { on_available(ControlTopic::kChange); }});
  change_senders_ = std::make_unique<dds::WriterIdentities>(change_reader_->get());
}

ControlService::~ControlService() { stop(); }

void ControlService::stop() {
  close_reader(reader_, learner_mutex_);
  close_reader(change_reader_, learner_mutex_);
}

void ControlService::on_available(ControlTopic topic) {
  std::lock_guard listeners(listeners_mutex_);
  RequestReader* reader = nullptr;  // lives until this listener returns (reader_shutdown.h)
  dds::WriterIdentities* senders = nullptr;
  {
    std::lock_guard lock(learner_mutex_);
    reader = (topic == ControlTopic::kRead ? reader_ : change_reader_).get();
    senders = (topic == ControlTopic::kRead ? senders_ : change_senders_).get();
    if (!senders || !reader) return;  // still being constructed, or stopped
  }
  try {
    take_requests(*reader, *senders, topic);
  } catch (const std::exception& e) {
    spdlog::error("control requests: {}", e.what());
  }
}

void ControlService::take_requests(RequestReader& reader, dds::WriterIdentities& senders, ControlTopic topic) {
  reader.take_each_with_info([&](const vbrl_msg_ControlRequest* m, const vbrl_msg_ControlRequest&, const dds_sample_info_t& info) {
    if (!m) return;
    const std::optional<dds::ParticipantKey> sender = senders.participant(info.publication_handle);
    if (!sender || !budget_.admit(*sender, std::chrono::steady_clock::now())) {
      const std::uint64_t n = rate_limited_.fetch_add(1, std::memory_order_relaxed) + 1;
      if ((n & (n - 1)) == 0) spdlog::warn("control request from '{}' dropped: over its budget ({} so far)", from_wire(m->client_id), n);
      return;
    }
    if (!topics::valid_reply_partition(from_wire(m->reply_partition))) {
      std::lock_guard lock(learner_mutex_);
      ++refused_;  // cannot be answered: there is no such partition to write in
      spdlog::warn("control request {} from '{}' names a reply partition with a wildcard", m->request_id, from_wire(m->client_id));
      return;
    }
    if (const std::string why = wrong_topic_reason(m->kind, topic); !why.empty()) {
      std::lock_guard lock(learner_mutex_);
      ++wrong_topic_;
      return refuse_locked(*m, why);
    }
    on_request(*m, *sender);
  });
  senders.trim(256);
}

void ControlService::on_request(const vbrl_msg_ControlRequest& m, const dds::ParticipantKey& sender) {
  if (topics::changes_state(m.kind)) return on_file_request(m, sender);
  std::lock_guard lock(learner_mutex_);
  answers_.drain_locked();  // a request sees every report that arrived before it
  try {
    const Learner& learner = roles_.learner(role_of(m));
    answer_locked(m, learner, decode_control_request(m, learner.config().states));
  } catch (const std::exception& e) {
    refuse_locked(m, e.what());
  }
}

std::size_t ControlService::role_of(const vbrl_msg_ControlRequest& m) const {
  const int role = roles_.index_of(wire_view(m.role));
  if (role < 0) throw std::invalid_argument("no role '" + from_wire(m.role) + "' on this server");
  return static_cast<std::size_t>(role);
}

void ControlService::answer_locked(const vbrl_msg_ControlRequest& m, const Learner& learner, const ControlCommand& command) {
  const QValues& q = learner.table().values();
  const StateLayout& layout = learner.config().states;
  switch (command.kind) {
    case ControlKind::kStatus:
      return reply(m, true, {}, {}, status_locked_().dump());
    case ControlKind::kPolicy: {
      const int state = command.state;
      std::vector<double> row(q.row(state).data(), q.row(state).data() + kNumActions);
      const int greedy = learner.greedy(state);
      return reply(m, true, {}, row,
                   nlohmann::json{{"state", state}, {"label", layout.label(state)}, {"greedy", action_label(greedy)}}.dump());
    }
    case ControlKind::kTable:
      return reply(m, true, {}, std::vector<double>(q.data(), q.data() + q.size()),
                   nlohmann::json{{"table_hash", learner.table().hash()}, {"state_layout", layout.code()}, {"states", layout.name()},
                                  {"state_count", layout.count()}}.dump());
    case ControlKind::kSave:
    case ControlKind::kLoad:
      return;  // on_file_request
  }
}

void ControlService::on_file_request(const vbrl_msg_ControlRequest& m, const dds::ParticipantKey& sender) {
  DoneRequests::Key key{sender, from_wire(m.client_id), m.request_id};
  if (const DoneRequests::Reply* done = done_.find(key)) return reply(m, done->ok, done->error, {}, done->json);  // a repeat
  DoneRequests::Reply outcome{true, {}, {}};
  try {
    std::size_t role = 0;
    {
      std::lock_guard lock(learner_mutex_);
      role = role_of(m);
      decode_control_request(m, roles_.learner(role).config().states);  // a path that is not UTF-8, a load without one
    }
    const std::string name = from_wire(m.path);
    outcome.json = (m.kind == vbrl_msg_REQ_SAVE ? save(name, role) : load(name, role)).dump();
  } catch (const std::exception& e) {
    outcome = {false, e.what(), "{}"};
  }
  done_.remember(std::move(key), outcome);
  if (outcome.ok) return reply(m, true, {}, {}, outcome.json);
  std::lock_guard lock(learner_mutex_);
  refuse_locked(m, outcome.error);
}

// An empty name is the server's own store, every role's section; any other a new file of the
// control directory, holding the named role's table as its (first) checkpoint.
nlohmann::json ControlService::save(const std::string& name, std::size_t role) {
  Checkpointer::Taken taken;
  {
    std::lock_guard lock(learner_mutex_);
    answers_.drain_locked();  // a request sees every report that arrived before it
    taken = checkpointer_.take_locked(roles_);
  }
  if (name.empty()) {
    checkpointer_.write(taken);
    return {{"saved", checkpointer_.store_path()}};
  }
  return {{"saved", files_.save(name, taken.roles.at(role)).filename().string()}};
}

// The file is read and checked (checksum, layout, bound) before the table is touched.
nlohmann::json ControlService::load(const std::string& name, std::size_t role) {
  const Checkpoint loaded = files_.read(name);
  std::lock_guard lock(learner_mutex_);
  answers_.drain_locked();
  Learner& learner = roles_.learner(role);
  learner.replace_table(loaded);
  spdlog::info("role {}: table replaced from {} (hash {:016x})", roles_.name(role), name, learner.table().hash());
  return {{"loaded", name}, {"role", roles_.name(role)}, {"table_hash", learner.table().hash()}};
}

void ControlService::refuse_locked(const vbrl_msg_ControlRequest& m, const std::string& why) {
  ++refused_;
  spdlog::warn("control request {} from '{}' failed: {}", m.request_id, from_wire(m.client_id), why);
  reply(m, false, why, {}, "{}");
}

void ControlService::reply(const vbrl_msg_ControlRequest& m, bool ok, const std::string& error, std::vector<double> q,
                           const std::string& json) {
  vbrl_msg_ControlReply r{};
  std::memcpy(r.client_id, m.client_id, sizeof r.client_id);
  r.client_id[sizeof r.client_id - 1] = '\0';
  r.request_id = m.request_id;
  r.ok = ok;
  to_wire(r.error, error);
  r.q._buffer = q.data();
  r.q._length = r.q._maximum = static_cast<std::uint32_t>(q.size());
  r.q._release = false;
  r.json = const_cast<char*>(json.c_str());
  const ControlReplies::ReplyWriter& writer = replies_.writer(from_wire(m.reply_partition));
  writer.write(r);
  writer.unregister(r);  // answered: the client's instance is not kept (nor held by its readers)
}

}  // namespace vbrl
