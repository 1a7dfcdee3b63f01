// server_node.cpp: DDS listeners -> Learner -> DDS writers, and the periodic tick.
#include "server/server_node.h"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <optional>

#include "common/wire_string.h"
#include "server/control_request.h"
#include "server/wire_codec.h"

namespace vbrl {
namespace {

bool is_power_of_two(std::uint64_t n) { return n && !(n & (n - 1)); }

// "qserver-<host>-<hash of the store's absolute path>": the same for a server restarted on its
// store, so agents riding through the restart recognise it (robot_agent/link/agent_channel.h).
std::string server_id_for(const std::string& store_path) {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  std::string h(host);
  if (h.size() > 40) h.resize(40);
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a
  for (const unsigned char c : std::filesystem::absolute(store_path).lexically_normal().string()) hash = (hash ^ c) * 1099511628211ull;
  return fmt::format("qserver-{}-{:08x}", h, std::uint32_t(hash ^ (hash >> 32)));
}

}  // namespace

ServerNode::ServerNode(const ServerOptions& options, const LearnerConfig& config)
    : options_(options),
      learner_(config),
      owners_(options.owners),
      store_(options.store_path),
      control_files_(options.control_dir.empty() ? std::filesystem::absolute(options.store_path).parent_path()
                                                 : std::filesystem::path(options.control_dir),
                     options.store_path),
      server_id_(server_id_for(options.store_path)),
      started_(std::chrono::steady_clock::now()),
      last_checkpoint_(started_),
      participant_(options.domain),
      action_writer_(participant_, topics::kAction, topics::control_loop_qos()),
      mission_writer_(participant_, topics::kMission, topics::control_loop_qos()),
      reply_writer_(participant_, topics::kControlReply, topics::control_qos()),
      status_writer_(participant_, topics::kStatus, topics::status_qos()) {
  if (auto saved = store_.load_checkpoint()) {
    learner_.restore(*saved);
    spdlog::info("resumed from {}: {} learning episodes, stage {} of 0..{}, table hash {:016x}", store_.path(),
                 learner_.learn_episodes(), learner_.curriculum().stage(), learner_.curriculum().stage_count() - 1,
                 learner_.table().hash());
  } else {
    spdlog::info("new store {}", store_.path());
  }
  if (!options.settings.is_null()) store_.save_settings(options.settings);
  spdlog::info("config {}", to_json(config).dump());
  spdlog::info("checkpoint every {} s; control requests save and load only in {}", options.checkpoint_period_s,
               control_files_.dir().string());
  state_thread_ = std::thread([this] { state_loop(); });
  {
    std::lock_guard lock(mutex_);  // the listeners may fire before the identities are set
    state_reader_ = std::make_unique<dds::Reader<vbrl_msg_StateReport>>(
        participant_, topics::kState, topics::control_loop_qos(),
        dds::Reader<vbrl_msg_StateReport>::OnAvailable{[this] { on_states_available(); }});
    state_senders_ = std::make_unique<dds::WriterIdentities>(state_reader_->get());
    mission_reader_ = std::make_unique<dds::Reader<vbrl_msg_MissionRequest>>(
        participant_, topics::kMissionRequest, topics::control_loop_qos(),
        dds::Reader<vbrl_msg_MissionRequest>::OnAvailable{[this] { on_missions_available(); }});
    mission_senders_ = std::make_unique<dds::WriterIdentities>(mission_reader_->get());
  }
  control_reader_ = std::make_unique<dds::Reader<vbrl_msg_ControlRequest>>(
      participant_, topics::kControlRequest, topics::control_qos(), [this](const auto& m) { on_control(m); });
  {
    std::lock_guard lock(mutex_);  // the state thread runs already
    publish_status_locked();  // agents asking for the state layout need not wait for a tick
  }
  spdlog::info("state layout '{}', {} states", config.states.name(), config.states.count());
  spdlog::info("listening on DDS domain {} ({})", options.domain,
               participant_.uses_default_config() ? "loopback-only default config" : "CYCLONEDDS_URI");
}

ServerNode::~ServerNode() { stop_listening(); }

namespace {

// Deletes a reader whose listener reaches it through `owned` (ServerNode's pointer): the pointer
// is emptied under `mutex` first, so a listener that runs on sees no reader (and returns), then
// the reader is deleted with the mutex released: dds_delete waits for a listener in progress,
// which may be waiting for the mutex.
template <typename R>
void close_reader(std::unique_ptr<R>& owned, std::mutex& mutex) {
  std::unique_ptr<R> closing;
  {
    std::lock_guard lock(mutex);
    closing = std::move(owned);
  }
  closing.reset();
}

}  // namespace

void ServerNode::stop_listening() {
  // Every listener answers waiting state reports (drain_states_locked) through state_reader_:
  // a mission request's listener fired by an agent leaving during the shutdown once found it
  // half deleted (SIGSEGV, tests/test_crash.cpp). So each reader is first taken away under
  // mutex_, then deleted; the state thread goes last.
  close_reader(control_reader_, mutex_);
  close_reader(mission_reader_, mutex_);
  close_reader(state_reader_, mutex_);
  {
    std::lock_guard lock(burst_mutex_);
    stopping_ = true;
  }
  burst_cv_.notify_one();
  if (state_thread_.joinable()) state_thread_.join();
}

void ServerNode::on_states_available() {
  if (answer_inline_) {
    std::lock_guard lock(mutex_);
    drain_states_locked();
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

void ServerNode::state_loop() {
  for (;;) {
    {
      std::unique_lock wait(burst_mutex_);
      burst_cv_.wait(wait, [this] { return burst_pending_ || stopping_; });
      if (stopping_) return;
      burst_pending_ = false;
    }
    std::lock_guard lock(mutex_);
    drain_states_locked();
  }
}

void ServerNode::drain_states_locked() {
  if (!state_reader_ || !state_senders_) return;  // still being constructed, or stopped
  const auto now = std::chrono::steady_clock::now();
  try {
    state_reader_->take_each_with_info([&](const vbrl_msg_StateReport* m, const vbrl_msg_StateReport& key, const dds_sample_info_t& info) {
      if (!m) return on_instance_gone_locked(from_wire(key.agent_id), info, *state_senders_);
      const std::optional<dds::ParticipantKey> sender = state_senders_->participant(info.publication_handle);
      if (!sender) return learner_.note_rejected(RejectReason::kNotOwner);  // its writer left before the sample was taken
      on_state_locked(*m, *sender, now);
    });
  } catch (const std::exception& e) {
    spdlog::error("state reports: {}", e.what());
  }
  const bool answered = !unflushed_.empty();
  for (const auto* w : unflushed_) w->flush();
  unflushed_.clear();
  answer_inline_ = learner_.agent_count() <= kInlineAgents || !answered;
}

void ServerNode::on_state_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender,
                                 std::chrono::steady_clock::time_point now) {
  // The id must be the sender's (or new to the server), before anything reads the report.
  if (const std::optional<RejectReason> refused = owners_.admit(from_wire(m.agent_id), sender, now)) {
    learner_.note_rejected(*refused);
    warn_rejected(m, *refused);
    return;
  }
  // Route next: a report whose answer cannot be delivered must not change the table.
  RejectReason why{};
  dds::Writer<vbrl_msg_ActionCommand>* writer =
      action_writer_for(wire_view(m.reply_partition), sender, &why);
  if (!writer) {
    learner_.note_rejected(why);
    if (is_power_of_two(++route_refused_)) {
      spdlog::warn("refused report from '{}' ep {} seq {}: {} ({} refused so far)", from_wire(m.agent_id), m.episode, m.seq,
                   reject_text(why), route_refused_);
    }
    return;
  }
  const std::optional<StateMsg> s = decode(m);
  if (!s) {
    learner_.note_rejected(RejectReason::kUnknownMode);
    warn_rejected(m, RejectReason::kUnknownMode);
    return;
  }
  // A flood of restarts or resends under one id costs the server an answer each: budgeted.
  if (!learner_.follows_protocol(*s) && !owners_.take_off_protocol_token(s->agent_id, now)) {
    learner_.note_rejected(RejectReason::kRateLimited);
    warn_rejected(m, RejectReason::kRateLimited);
    return;
  }
  const Answer a = learner_.on_state(*s);
  if (a.rejected) warn_rejected(m, *a.rejected);
  if (!a.action) return;
  const vbrl_msg_ActionCommand cmd = action_command(m, *a.action);
  writer->write_batched(cmd);
  if (std::find(unflushed_.begin(), unflushed_.end(), writer) == unflushed_.end()) unflushed_.push_back(writer);
}

// Logged at the 1st, 2nd, 4th, ... rejection, so a flood of bad reports cannot flood the log.
void ServerNode::warn_rejected(const vbrl_msg_StateReport& m, RejectReason why) const {
  const std::uint64_t n = learner_.rejected_total();
  if (is_power_of_two(n)) {
    spdlog::warn("rejected report from '{}' ep {} seq {}: {} ({} rejected so far)", from_wire(m.agent_id), m.episode, m.seq,
                 reject_text(why), n);
  }
}

void ServerNode::on_instance_gone_locked(const std::string& agent_id, const dds_sample_info_t& info, dds::WriterIdentities& senders) {
  // Disposed: only its owner may end an id (any peer can dispose any instance). No writers
  // left: the owner's writer is gone too.
  if (info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED) {
    const std::optional<dds::ParticipantKey> by = senders.participant(info.publication_handle);
    if (!by || !owners_.owned_by(agent_id, *by)) return;
  } else if (info.instance_state != DDS_IST_NOT_ALIVE_NO_WRITERS) {
    return;
  }
  if (!owners_.release(agent_id)) return;
  learner_.forget_agent(agent_id);
  ++agents_freed_;
}

void ServerNode::expire_idle_agents_locked(std::chrono::steady_clock::time_point now) {
  for (const std::string& id : owners_.expire(now)) {
    learner_.forget_agent(id);
    ++agents_freed_;
  }
  if (agents_freed_ - freed_at_trim_ >= 256) {
    malloc_trim(0);
    freed_at_trim_ = agents_freed_;
  }
}

nlohmann::json ServerNode::status_json_locked() const {
  nlohmann::json j = learner_.status();
  j["server_id"] = server_id_;
  j["participants"] = owners_.participants();
  j["owned_agent_ids"] = owners_.agents();
  j["agents_freed"] = agents_freed_;
  j["reply_partitions"] = routes_.size();
  j["control_refused"] = control_refused_;
  return j;
}

dds::Writer<vbrl_msg_ActionCommand>* ServerNode::action_writer_for(std::string_view partition, const dds::ParticipantKey& sender,
                                                                   RejectReason* why) {
  if (partition.empty()) return &action_writer_;
  const auto now = std::chrono::steady_clock::now();
  if (const auto it = routes_.find(partition); it != routes_.end()) {
    it->second.last_used = now;
    return it->second.writer.get();
  }
  if (partition.size() >= sizeof(vbrl_msg_StateReport{}.reply_partition) || !topics::valid_reply_partition(partition)) {
    *why = RejectReason::kBadReplyPartition;
    return nullptr;
  }
  if (!owners_.admit_partition(std::string(partition), sender)) {
    *why = RejectReason::kReplyPartitionLimit;  // this participant's share
    return nullptr;
  }
  if (routes_.size() >= std::size_t(options_.max_reply_partitions)) prune_routes_locked(1.0);
  if (routes_.size() >= std::size_t(options_.max_reply_partitions)) {
    *why = RejectReason::kReplyPartitionLimit;
    if (is_power_of_two(route_refused_ + 1)) {
      spdlog::error("reply partition limit reached: {} partitions have live readers, '{}' refused (qserver --max-reply-partitions)",
                    routes_.size(), partition);
    }
    return nullptr;
  }
  const std::string name(partition);
  auto writer = std::make_unique<dds::Writer<vbrl_msg_ActionCommand>>(participant_, topics::kAction, topics::control_loop_qos(), name);
  auto* w = writer.get();
  routes_.emplace(name, ReplyRoute{std::move(writer), now});
  spdlog::debug("reply partition '{}' opened ({} open)", name, routes_.size());
  return w;
}

void ServerNode::prune_routes_locked(double idle_s) {
  const auto now = std::chrono::steady_clock::now();
  for (auto it = routes_.begin(); it != routes_.end();) {
    ReplyRoute& route = it->second;
    const bool idle = route.writer->matched() == 0 && std::chrono::duration<double>(now - route.last_used).count() >= idle_s;
    if (!idle) {
      ++it;
      continue;
    }
    retired_routes_.push_back(std::move(route.writer));
    owners_.partition_closed(it->first);
    it = routes_.erase(it);
  }
}

void ServerNode::on_missions_available() {
  std::lock_guard lock(mutex_);
  if (!mission_reader_ || !mission_senders_) return;  // still being constructed, or stopped
  // An agent sends its terminal report before the next mission request, and Cyclone stores
  // them in that order; answer any report still waiting for the state thread first, so the
  // mission is drawn from the curriculum that report updated (as when both were listeners).
  drain_states_locked();
  const auto now = std::chrono::steady_clock::now();
  try {
    mission_reader_->take_each_with_info(
        [&](const vbrl_msg_MissionRequest* m, const vbrl_msg_MissionRequest& key, const dds_sample_info_t& info) {
          if (!m) return on_instance_gone_locked(from_wire(key.agent_id), info, *mission_senders_);
          const std::optional<dds::ParticipantKey> sender = mission_senders_->participant(info.publication_handle);
          if (!sender) return learner_.note_rejected(RejectReason::kNotOwner);
          if (const std::optional<RejectReason> refused = owners_.admit(from_wire(m->agent_id), *sender, now)) {
            learner_.note_rejected(*refused);
            return;
          }
          on_mission_request(*m);
        });
  } catch (const std::exception& e) {
    spdlog::error("mission requests: {}", e.what());
  }
}

void ServerNode::on_mission_request(const vbrl_msg_MissionRequest& m) {
  RejectReason why{};
  const auto mission = learner_.on_mission_request(from_wire(m.agent_id), m.episode, &why);
  if (!mission) {
    spdlog::warn("rejected mission request: {}", reject_text(why));
    return;
  }
  mission_writer_.write(mission_message(m, *mission));
}

void ServerNode::reply(const vbrl_msg_ControlRequest& m, bool ok, const std::string& error, std::vector<double> q,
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
  reply_writer_.write(r);
  reply_writer_.unregister(r);  // answered: the client's instance is not kept (nor held by its readers)
}

void ServerNode::on_control(const vbrl_msg_ControlRequest& m) {
  if (m.kind == vbrl_msg_REQ_SAVE || m.kind == vbrl_msg_REQ_LOAD) {
    on_file_request(m);
    return;
  }
  std::lock_guard lock(mutex_);
  drain_states_locked();  // a request sees every report that arrived before it
  const QValues& q = learner_.table().values();
  const StateLayout& layout = learner_.config().states;
  try {
    const ControlCommand command = decode_control_request(m, layout);
    switch (command.kind) {
      case ControlKind::kStatus:
        reply(m, true, {}, {}, status_json_locked().dump());
        return;
      case ControlKind::kPolicy: {
        const int state = command.state;
        std::vector<double> row(q.row(state).data(), q.row(state).data() + kNumActions);
        const int greedy = learner_.greedy(state);
        reply(m, true, {}, row, nlohmann::json{{"state", state}, {"label", layout.label(state)}, {"greedy", action_label(greedy)}}.dump());
        return;
      }
      case ControlKind::kTable:
        reply(m, true, {}, std::vector<double>(q.data(), q.data() + q.size()),
              nlohmann::json{{"table_hash", learner_.table().hash()}, {"state_layout", layout.code()}, {"states", layout.name()},
                             {"state_count", layout.count()}}.dump());
        return;
      case ControlKind::kSave:
      case ControlKind::kLoad:
        return;  // on_file_request, above
    }
  } catch (const std::exception& e) {
    ++bad_wire_;
    ++control_refused_;
    spdlog::warn("control request {} from '{}' failed: {}", m.request_id, from_wire(m.client_id), e.what());
    reply(m, false, e.what(), {}, "{}");
  }
}

void ServerNode::on_file_request(const vbrl_msg_ControlRequest& m) {
  const std::string name = from_wire(m.path);
  try {
    decode_control_request(m, learner_.config().states);  // a path that is not UTF-8, a load without one
    reply(m, true, {}, {}, (m.kind == vbrl_msg_REQ_SAVE ? save_request(name) : load_request(name)).dump());
  } catch (const std::exception& e) {
    refuse_control(m, e.what());
  }
}

// An empty name is the server's own store; any other a new file of the control directory.
nlohmann::json ServerNode::save_request(const std::string& name) {
  TakenCheckpoint taken;
  {
    std::lock_guard lock(mutex_);
    drain_states_locked();  // a request sees every report that arrived before it
    taken = take_checkpoint_locked();
  }
  if (name.empty()) {
    write_checkpoint(taken);
    return {{"saved", store_.path()}};
  }
  return {{"saved", control_files_.save(name, taken.checkpoint).filename().string()}};
}

// The file is read and checked (checksum, layout, bound) before the table is touched.
nlohmann::json ServerNode::load_request(const std::string& name) {
  const Checkpoint loaded = control_files_.read(name);
  std::lock_guard lock(mutex_);
  drain_states_locked();
  learner_.replace_table(loaded);
  spdlog::info("table replaced from {} (hash {:016x})", name, learner_.table().hash());
  return {{"loaded", name}, {"table_hash", learner_.table().hash()}};
}

void ServerNode::refuse_control(const vbrl_msg_ControlRequest& m, const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    ++bad_wire_;
    ++control_refused_;
  }
  spdlog::warn("control request {} from '{}' failed: {}", m.request_id, from_wire(m.client_id), why);
  reply(m, false, why, {}, "{}");
}

// The learner's checkpoint with the moment it was taken (counters 'checkpoint_unix_s', seconds
// since 1970): what a crash afterwards loses is the learning since then (tests/test_crash.cpp).
ServerNode::TakenCheckpoint ServerNode::take_checkpoint_locked() {
  Checkpoint c = learner_.checkpoint();
  c.counters["checkpoint_unix_s"] = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return {std::move(c), ++checkpoints_taken_};
}

void ServerNode::write_checkpoint(const TakenCheckpoint& taken) {
  const auto start = std::chrono::steady_clock::now();
  std::lock_guard lock(store_mutex_);
  if (taken.number < checkpoint_written_) return;  // a newer one is there already
  store_.save_checkpoint(taken.checkpoint);
  checkpoint_written_ = taken.number;
  checkpoint_write_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void ServerNode::publish_status_locked() {
  vbrl_msg_ServerStatus st{};
  to_wire(st.server_id, server_id_);
  st.uptime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  st.learn_episodes = learner_.learn_episodes();
  st.learn_goals = learner_.learn_goals();
  st.eval_episodes = learner_.eval_episodes();
  st.eval_goals = learner_.eval_goals();
  st.updates = learner_.updates();
  st.stage = static_cast<std::uint16_t>(learner_.curriculum().stage());
  st.stage_count = static_cast<std::uint16_t>(learner_.curriculum().stage_count());
  st.stage_difficulty = learner_.curriculum().difficulty();
  st.stage_success = learner_.curriculum().window_success();
  st.epsilon = learner_.epsilon();
  st.agents = static_cast<std::uint32_t>(learner_.agent_count());
  st.rejected = learner_.rejected_total() + bad_wire_;
  st.state_layout = learner_.config().states.code();
  st.state_count = static_cast<std::uint32_t>(learner_.config().states.count());
  const Learner::BodyTally& real = learner_.tally(BodyKind::kReal);
  st.real_agents = static_cast<std::uint32_t>(learner_.agent_count(BodyKind::kReal));
  st.real_episodes = real.learn_episodes + real.eval_episodes;
  st.real_goals = real.learn_goals + real.eval_goals;
  status_writer_.write(st);
}

void ServerNode::tick(bool final) {
  // Declared before the lock, so destroyed after the unlock: see prune_routes_locked.
  std::vector<std::unique_ptr<dds::Writer<vbrl_msg_ActionCommand>>> retired;
  std::vector<EpisodeRecord> finished;
  std::optional<TakenCheckpoint> due;
  {
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    learner_.set_wall_clock(learner_.wall_offset() + std::chrono::duration<double>(now - started_).count());
    prune_routes_locked(10.0);
    retired.swap(retired_routes_);
    expire_idle_agents_locked(now);
    finished = learner_.drain_finished();
    publish_status_locked();
    if (final || std::chrono::duration<double>(now - last_checkpoint_).count() >= options_.checkpoint_period_s) {
      due = take_checkpoint_locked();
      last_checkpoint_ = now;
      checkpoint_copy_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now).count();
    }
  }
  if (!finished.empty()) {
    std::lock_guard lock(store_mutex_);
    store_.append_episodes(finished, options_.episode_log_rows);
  }
  if (due) write_checkpoint(*due);
}

ServerNode::Progress ServerNode::progress() {
  std::lock_guard lock(mutex_);
  const auto& c = learner_.curriculum();
  const std::uint64_t eps = learner_.learn_episodes(), goals = learner_.learn_goals();
  Progress p;
  p.learn_episodes = eps;
  p.detail = fmt::format(
      "goals {} success {:.1f}% | stage {} of 0..{} d={:.2f} stage-success {:.0f}% | epsilon {:.3f} | "
      "eval episodes {} goals {} | agents {} reply partitions {} updates {} rejected {}",
      goals, eps ? 100.0 * double(goals) / double(eps) : 0.0, c.stage(), c.stage_count() - 1, c.difficulty(),
      100.0 * c.window_success(), learner_.epsilon(), learner_.eval_episodes(), learner_.eval_goals(),
      learner_.agent_count(), routes_.size(), learner_.updates(), learner_.rejected_total() + bad_wire_);
  const Learner::BodyTally& real = learner_.tally(BodyKind::kReal);  // shown once a real robot has come
  const std::uint64_t real_episodes = real.learn_episodes + real.eval_episodes;
  if (real_episodes > 0 || learner_.agent_count(BodyKind::kReal) > 0) {
    p.detail += fmt::format(" | real robots {} episodes {} goals {}", learner_.agent_count(BodyKind::kReal), real_episodes,
                            real.learn_goals + real.eval_goals);
  }
  p.timings = fmt::format("checkpoint copy {:.2f} ms write {:.1f} ms", checkpoint_copy_ms_.load(), checkpoint_write_ms_.load());
  return p;
}

}  // namespace vbrl
