// agent_channel.h: the DDS side of an agent process (docs/PROTOCOL.md): one participant,
// writers for state reports and mission requests, readers for actions and missions (both in this
// process's own reply partition, so it reads its own agents' and nothing else; on a secured domain
// one its identity's permissions grant, common/topics.h), and a
// waitset on both readers. Every agent link of the process (agent_link.h) sends through it:
// sim_agent's K robots and real_agent's one. Once attached to a server (server_layout.h) it
// passes on only the actions and missions that server's participant wrote; others are
// counted (foreign()) and dropped, and so are missions whose start is not a start of
// docs/EVALUATION.md (bad_missions()). It is bound to the server's status writer: a status
// under the server's id from another writer is a restart only once the bound writer is gone
// (unmatched, or, with a server of its id waiting, silent past two of its status periods and
// 250 ms); once the bound server speaks again after the claim it is a conflict, logged,
// counted (conflicts()) and never followed. Agents dispose their
// instances when they leave, so the server frees their records at once.
//
// Reports go one sample each on vbrl/state (ReportPath::kSingle: real_agent, the minimal
// client) or gathered on vbrl/state_batch (kBatch: sim_agent): every report sent between two
// flushes leaves as one StateBatch sample (docs/PROTOCOL.md "Batches"), or several of at most
// batch_chunk entries each, the first sent as soon as it is full, so the server answers it
// while the caller steps the rest of its robots. The answers come back as ActionBatch samples
// and are handed to on_action one by one, as single answers are.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <vector>
#include <optional>
#include <string>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "common/topics.h"
#include "robot_agent/link/status_liveliness.h"

namespace vbrl {

enum class ReportPath { kSingle, kBatch };

class AgentChannel {
 public:
  using Clock = std::chrono::steady_clock;
  explicit AgentChannel(int domain, ReportPath path = ReportPath::kSingle);

  // Waits until qserver's state reader (and, for learning, its mission request reader) have
  // matched, so nothing sent is lost; throws std::runtime_error naming the domain when no
  // server is found within timeout. The action and mission readers are not waited for: the
  // server opens this process's reply partition on its first report or mission request.
  void connect(std::chrono::milliseconds timeout, bool missions);
  // From now on only this server's actions and missions are taken, and the channel is bound to
  // the first status writer of that participant and id it hears. When the bound writer is gone
  // (no longer matched: its process exited or its lease ran out; or, with a server of its id
  // waiting, silent for two of its status periods and at least 250 ms: killed, its lease still
  // running), the channel attaches to the server heard
  // since in the same state layout, the same id first (the server restarted on its store);
  // with a pinned server_id, only to one of that id. A writer that claimed the server's id
  // while the bound one still published is a conflict and is never followed.
  void attach(const dds::ParticipantKey& server, const std::string& server_id, std::uint32_t layout_code, bool pinned);

  // The attached server publishes status (its bound writer is matched and has not missed two
  // of its periods): an unanswered opening report is then a refusal (agent_id.h), not a gap.
  bool server_live() const { return bound_writer_ && !bound_gone(true, Clock::now()); }

  // The bound server's status writer lost its DDS liveliness (topics::kStatusLeaseMs): its
  // process died, SIGKILL included, or hangs. Thread-safe, and independent of take(): false
  // until a status of the attached server is heard, and again once it regains liveliness.
  bool server_lost() const;

  // Queued, and sent together at flush() (a full batch chunk at once).
  void send(const vbrl_msg_StateReport& report);
  void send(const vbrl_msg_MissionRequest& request) { mission_writer_.write_batched(request); }
  void flush();
  // kBatch: the most reports one StateBatch sample carries before it is sent (1 to
  // vbrl_msg_MAX_BATCH); the default is the bound.
  void set_batch_chunk(std::size_t entries);
  std::uint64_t batches_sent() const { return batch_seq_; }

  // Blocks until an action or a mission arrived, or timeout.
  void wait(std::chrono::milliseconds timeout) { waitset_.wait(timeout); }
  template <typename OnAction, typename OnMission>
  void take(OnAction&& on_action, OnMission&& on_mission) {
    follow_server();
    mission_reader_.take_each_with_info([&](const vbrl_msg_Mission* m, const vbrl_msg_Mission&, const dds_sample_info_t& info) {
      if (m && from_server(mission_senders_, info) && valid_mission(*m)) on_mission(*m);
    });
    action_reader_.take_each_with_info([&](const vbrl_msg_ActionCommand* a, const vbrl_msg_ActionCommand&, const dds_sample_info_t& info) {
      if (a && from_server(action_senders_, info)) on_action(*a);
    });
    if (!batch_action_reader_) return;
    batch_action_reader_->take_each_with_info([&](const vbrl_msg_ActionBatch* b, const vbrl_msg_ActionBatch&, const dds_sample_info_t& info) {
      if (!b || !from_server(*batch_action_senders_, info)) return;
      for (std::uint32_t i = 0; i < b->actions._length; ++i) on_action(b->actions._buffer[i]);
    });
  }

  // The agent is leaving: its report and mission request instances are disposed.
  void leave(const vbrl_msg_StateReport& last_report, const vbrl_msg_MissionRequest& last_request, bool missions);

  std::uint64_t foreign() const { return foreign_; }  // samples from a participant other than the server's
  std::uint64_t reattached() const { return reattached_; }  // servers taken over from a gone one
  std::uint64_t conflicts() const { return conflicts_; }  // statuses under the server's id from a writer other than the bound one, while it lived
  std::uint64_t bad_missions() const { return bad_missions_; }  // the server's missions whose start is out of range or not finite

  const dds::Participant& participant() const { return participant_; }
  const std::string& reply_partition() const { return partition_; }
  int domain() const { return domain_; }

 private:
  // One status sample, stamped when it was taken.
  struct StatusHeard {
    dds::ParticipantKey participant{};
    dds_instance_handle_t writer = 0;
    std::string server_id;
    std::uint32_t layout_code = 0;
    Clock::time_point at;
  };
  bool from_server(dds::WriterIdentities& senders, const dds_sample_info_t& info);
  void send_batch();  // the reports gathered, as one StateBatch sample
  bool valid_mission(const vbrl_msg_Mission& m);
  void hear_statuses();  // takes every status waiting (the reader's listener, and follow_server)
  void follow_server();  // the status topic: the server gone, another one come
  void on_status(const StatusHeard& s);
  bool bound_gone(bool restart_waiting, Clock::time_point now) const;
  void bound_spoke(Clock::time_point at);
  static constexpr Clock::duration kQuiet = std::chrono::milliseconds(250);      // see bound_gone
  static constexpr Clock::duration kTakeMargin = std::chrono::milliseconds(100);  // see bound_spoke

  int domain_;
  std::string partition_;  // this process's reply partition: the server answers our reports there
  dds::Participant participant_;
  dds::Writer<vbrl_msg_StateReport> state_writer_;
  dds::Writer<vbrl_msg_MissionRequest> mission_writer_;
  dds::Reader<vbrl_msg_ActionCommand> action_reader_;
  dds::Reader<vbrl_msg_Mission> mission_reader_;
  // kBatch only: the batch writer (instance batch_id_ = the reply partition), its answers'
  // reader in the reply partition, and the reports gathered since the last batch was sent.
  std::optional<dds::Writer<vbrl_msg_StateBatch>> batch_writer_;
  std::optional<dds::Reader<vbrl_msg_ActionBatch>> batch_action_reader_;
  std::optional<dds::WriterIdentities> batch_action_senders_;
  std::vector<vbrl_msg_StateReport> pending_;
  std::size_t batch_chunk_ = vbrl_msg_MAX_BATCH;
  std::uint64_t batch_seq_ = 0;  // batches sent
  bool batch_left_ = false;      // the batch instance is disposed
  dds::WaitSet waitset_;
  dds::WriterIdentities action_senders_{action_reader_.get()};
  dds::WriterIdentities mission_senders_{mission_reader_.get()};
  std::optional<dds::ParticipantKey> server_;  // unset: not attached, nothing is taken
  std::string server_id_;
  std::uint32_t layout_code_ = 0;
  bool pinned_ = false;
  std::optional<dds_instance_handle_t> bound_writer_;  // the server's status writer, once heard
  std::atomic<dds_instance_handle_t> bound_handle_{0};  // the same, for server_lost(); 0: none
  Clock::time_point bound_last_{}, bound_before_{};     // its last two statuses, when taken
  Clock::time_point bound_active_{};                    // the last thing the bound server sent, when taken
  std::optional<StatusHeard> successor_;  // a server heard since, in our layout (the same id first)
  std::set<dds_instance_handle_t> conflicting_;  // claimed the server's id while it lived: never followed
  std::mutex status_mutex_;  // the status listener's thread fills heard_; the agent's takes it
  std::vector<StatusHeard> heard_;
  std::optional<dds::WriterIdentities> status_senders_;  // used under status_mutex_
  // Taken by its listener as samples arrive (a keep-last-1 history per id), so a flood of
  // statuses under the server's id cannot hide the bound writer's from the channel.
  dds::Reader<vbrl_msg_ServerStatus> status_reader_;
  std::uint64_t foreign_ = 0, reattached_ = 0, conflicts_ = 0, bad_missions_ = 0;
  StatusLiveliness liveliness_{participant_};
};

}  // namespace vbrl
