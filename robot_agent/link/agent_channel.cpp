// agent_channel.cpp: the agent process's DDS entities, created in the protocol's order.
#include "common/wire_string.h"
#include "common/dds_identity.h"
#include "robot_agent/link/agent_channel.h"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/field.h"
#include "common/state_batch.h"

namespace vbrl {
namespace {

// docs/EVALUATION.md section 3: every start has the robot's and the ball's centre at least 15
// field units from every line of the [0, 200] x [0, 200] field; the heading is any finite
// angle in degrees (within two turns), the difficulty in [0, 1].
constexpr double kStartMargin = 15.0;  // field units
bool inside_start_area(double x, double y) {
  const auto in = [](double v) { return std::isfinite(v) && v >= kStartMargin && v <= field::kSide - kStartMargin; };
  return in(x) && in(y);
}

const char* mission_problem(const vbrl_msg_Mission& m) {
  if (!inside_start_area(m.robot_x, m.robot_y)) return "robot centre not finite or not 15 inside the field";
  if (!inside_start_area(m.ball_x, m.ball_y)) return "ball centre not finite or not 15 inside the field";
  if (!std::isfinite(m.robot_heading_deg) || std::fabs(m.robot_heading_deg) > 720.0) return "robot heading not finite or beyond two turns";
  if (!std::isfinite(m.difficulty) || m.difficulty < 0.0 || m.difficulty > 1.0) return "difficulty not in [0, 1]";
  return nullptr;
}

bool power_of_two(std::uint64_t n) { return (n & (n - 1)) == 0; }

}  // namespace

AgentChannel::AgentChannel(int domain, ReportPath path)
    : domain_(domain),
      partition_(topics::agent_reply_partition()),
      participant_(domain),
      state_writer_(participant_, topics::kState, topics::control_loop_qos()),
      mission_writer_(participant_, topics::kMissionRequest, topics::control_loop_qos()),
      action_reader_(participant_, topics::kAction, topics::control_loop_qos(), {}, partition_),
      mission_reader_(participant_, topics::kMission, topics::control_loop_qos(), {}, partition_),
      waitset_(participant_),
      status_reader_(participant_, topics::kStatus, topics::status_qos(), dds::Reader<vbrl_msg_ServerStatus>::OnAvailable{[this] { hear_statuses(); }}) {
  {
    std::lock_guard lock(status_mutex_);
    status_senders_.emplace(status_reader_.get());
  }
  waitset_.attach_reader(action_reader_.get());
  waitset_.attach_reader(mission_reader_.get());
  if (path == ReportPath::kBatch) {
    batch_writer_.emplace(participant_, topics::kStateBatch, topics::batch_qos());
    batch_action_reader_.emplace(participant_, topics::kActionBatch, topics::batch_qos(), dds::Reader<vbrl_msg_ActionBatch>::Handler{}, partition_);
    batch_action_senders_.emplace(batch_action_reader_->get());
    waitset_.attach_reader(batch_action_reader_->get());
    pending_.reserve(vbrl_msg_MAX_BATCH);
  }
}

void AgentChannel::connect(std::chrono::milliseconds timeout, bool missions) {
  const bool ok = (batch_writer_ ? dds::wait_for_match(*batch_writer_, 1, timeout) : dds::wait_for_match(state_writer_, 1, timeout)) &&
                  (!missions || dds::wait_for_match(mission_writer_, 1, timeout));
  if (!ok) throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", domain_, timeout.count() / 1000.0));
}

void AgentChannel::attach(const dds::ParticipantKey& server, const std::string& server_id, std::uint32_t layout_code, bool pinned) {
  server_ = server;
  server_id_ = server_id;
  layout_code_ = layout_code;
  pinned_ = pinned;
  bound_writer_.reset();
  bound_handle_ = 0;
  bound_last_ = bound_before_ = Clock::time_point{};
  bound_active_ = Clock::now();
  successor_.reset();
}

void AgentChannel::hear_statuses() {
  std::lock_guard lock(status_mutex_);
  if (!status_senders_) return;  // the constructor has not finished: taken on the next call
  const Clock::time_point now = Clock::now();
  status_reader_.take_each_with_info([&](const vbrl_msg_ServerStatus* s, const vbrl_msg_ServerStatus&, const dds_sample_info_t& info) {
    if (!s) return;  // an instance without writers: liveliness is asked of the bound writer itself
    const std::optional<dds::ParticipantKey> p = status_senders_->participant(info.publication_handle);
    if (p) heard_.push_back({*p, info.publication_handle, from_wire(s->server_id), s->state_layout, now});
  });
}

void AgentChannel::follow_server() {
  if (!server_) return;
  hear_statuses();
  std::vector<StatusHeard> heard;
  {
    std::lock_guard lock(status_mutex_);
    heard.swap(heard_);
  }
  for (const StatusHeard& s : heard) on_status(s);
  if (!successor_ || !bound_gone(successor_->server_id == server_id_, Clock::now())) return;
  spdlog::info("qserver '{}' is gone; attached to '{}'", server_id_, successor_->server_id);
  const StatusHeard next = *successor_;
  attach(next.participant, next.server_id, layout_code_, pinned_);
  on_status(next);  // bound to the writer it was heard from
  ++reattached_;
}

// In arrival order: the bound writer's statuses time its period; a same-id status from
// another writer while the bound one lives is a conflict; anything else in our layout (and of
// the pinned id) is a successor in waiting, a same-id one before any other.
void AgentChannel::on_status(const StatusHeard& s) {
  if (s.participant == *server_ && s.server_id == server_id_ && (!bound_writer_ || *bound_writer_ == s.writer)) {
    bound_writer_ = s.writer;
    bound_handle_ = s.writer;
    bound_before_ = bound_last_;
    bound_last_ = s.at;
    bound_spoke(s.at);
    return;
  }
  if (s.participant == *server_ || conflicting_.count(s.writer) || s.layout_code != layout_code_) return;
  if (pinned_ && s.server_id != server_id_) return;
  if (successor_ && successor_->server_id == server_id_ && s.server_id != server_id_) return;  // a restart goes first
  if (successor_ && successor_->writer == s.writer) return;  // a claim is timed by its first status, not its latest
  successor_ = s;
}

// The bound server sent something (a status, an action, a mission) at `at`. Once a writer of
// another participant claimed its id, that is a conflict: the claimant is never followed. The
// margin lets through what the bound server sent before the claim but was taken after it.
void AgentChannel::bound_spoke(Clock::time_point at) {
  bound_active_ = at;
  if (!successor_ || successor_->server_id != server_id_ || at < successor_->at + kTakeMargin) return;
  conflicting_.insert(successor_->writer);
  ++conflicts_;
  if (power_of_two(conflicts_)) {
    spdlog::warn("qserver '{}': another writer (participant {}) publishes status under its id while it lives; not followed ({} so far)",
                 server_id_, dds::to_string(successor_->participant), conflicts_);
  }
  successor_.reset();
}

// The bound status writer left (unmatched), or, when a server of its id is waiting to take
// over, the bound server has sent nothing (no status, action or mission) for two of its status
// periods (the gap between its last two statuses), and at least kQuiet: a process killed with
// SIGKILL sends nothing more while its lease runs on, a live server answers in milliseconds.
bool AgentChannel::bound_gone(bool restart_waiting, Clock::time_point now) const {
  if (!bound_writer_) return false;
  if (!dds::writer_matched(status_reader_.get(), *bound_writer_)) return true;
  if (!restart_waiting) return false;
  const Clock::duration period = bound_before_ == Clock::time_point{} ? Clock::duration{} : bound_last_ - bound_before_;
  return now - bound_active_ > std::max<Clock::duration>(kQuiet, 2 * period + std::chrono::milliseconds(50));
}

bool AgentChannel::server_lost() const {
  const dds_instance_handle_t bound = bound_handle_;
  return bound != 0 && liveliness_.lost(bound);
}

bool AgentChannel::valid_mission(const vbrl_msg_Mission& m) {
  const char* problem = mission_problem(m);
  if (!problem) return true;
  ++bad_missions_;
  if (power_of_two(bad_missions_)) spdlog::warn("agent {}: mission for episode {} refused: {} ({} so far)", wire_view(m.agent_id), m.episode, problem, bad_missions_);
  return false;
}

bool AgentChannel::from_server(dds::WriterIdentities& senders, const dds_sample_info_t& info) {
  const std::optional<dds::ParticipantKey> p = senders.participant(info.publication_handle);
  const bool ok = server_ && p && *p == *server_;
  foreign_ += !ok;
  if (ok) bound_spoke(Clock::now());
  return ok;
}

void AgentChannel::leave(const vbrl_msg_StateReport& last_report, const vbrl_msg_MissionRequest& last_request, bool missions) {
  if (missions) mission_writer_.dispose(last_request);
  if (!batch_writer_) return state_writer_.dispose(last_report);
  if (batch_left_) return;
  vbrl_msg_StateBatch key{};
  to_wire(key.batch_id, partition_);
  batch_writer_->dispose(key);  // every id the batches carried ends with it (server/batch_members.h)
  batch_left_ = true;
}

void AgentChannel::send(const vbrl_msg_StateReport& report) {
  if (!batch_writer_) return state_writer_.write_batched(report);
  pending_.push_back(report);
  if (pending_.size() >= batch_chunk_) send_batch();
}

void AgentChannel::set_batch_chunk(std::size_t entries) {
  if (entries < 1 || entries > vbrl_msg_MAX_BATCH) {
    throw std::invalid_argument(fmt::format("batch chunk {} is not within 1 to {} entries", entries, vbrl_msg_MAX_BATCH));
  }
  batch_chunk_ = entries;
}

void AgentChannel::send_batch() {
  if (pending_.empty()) return;
  batch_writer_->write(borrowed_state_batch(partition_, ++batch_seq_, pending_));  // on the wire now: the server answers it while the caller goes on
  pending_.clear();
}

void AgentChannel::flush() {
  if (batch_writer_) send_batch();
  state_writer_.flush();
  mission_writer_.flush();
}

}  // namespace vbrl
