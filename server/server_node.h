// server_node.h: qserver's DDS side. It owns the participant, one reader and writer per
// topic of common/topics.h (and one action writer per reply partition), the Learner and
// the Store, and wires them together. State reports, the hot path, are taken by a thread of
// their own in bursts (everything that arrived while the last burst was answered): each
// goes to the Learner under one mutex and its action is written batched; at the end of the
// burst every writer written to is flushed once, so the answers to one agent process leave
// in as few packets as fit. Mission and control requests are handled by listeners (on
// Cyclone's receive thread). The main thread calls tick() every progress period to publish
// status, log progress, append finished episodes and checkpoint the table.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <vector>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "common/topics.h"
#include "server/agent_owners.h"
#include "server/learner.h"
#include "server/store.h"

namespace vbrl {

struct ServerOptions {
  int domain = 0;
  std::string store_path = "vbrl.sqlite";
  double progress_period_s = 5.0;     // progress line and status sample
  double checkpoint_period_s = 10.0;  // table + curriculum to the store
  int max_reply_partitions = topics::kMaxReplyPartitions;  // action writers, one per reply partition
  AgentOwnersConfig owners;  // agent ids and reply partitions per participant, idle expiry
};

class ServerNode {
 public:
  ServerNode(const ServerOptions& options, const LearnerConfig& config);
  ~ServerNode();

  // Periodic work on the caller's thread: episodes to the store, status, progress line,
  // and a checkpoint when due (always when final is true).
  void tick(bool final);
  std::string progress_line();

 private:
  // State reports are answered where the latency is lowest while few agents run, and where
  // the throughput is highest when many do: with at most kInlineAgents agents the reader's
  // listener answers them on Cyclone's receive thread (one thread hop less: loop latency as
  // ddsperf's); with more, the listener only wakes the state thread, which takes the burst,
  // answers it and flushes once per reply partition while the receive thread keeps reading
  // the network (bench.sh: about 3 times the exchanges per second at 64 agents).
  static constexpr std::size_t kInlineAgents = 4;
  void on_states_available();  // the state reader's listener
  void state_loop();           // the state thread: wait for a burst, answer it, flush
  void on_state_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender, std::chrono::steady_clock::time_point now);
  // An agent's instance is no longer alive (its writer left, or it was disposed by its owner):
  // its id and record are freed.
  void on_instance_gone_locked(const std::string& agent_id, const dds_sample_info_t& info, dds::WriterIdentities& senders);
  void on_missions_available();  // the mission request reader's listener
  void drain_states_locked();  // takes and answers every state report waiting, then flushes
  void on_mission_request(const vbrl_msg_MissionRequest& m);
  void on_control(const vbrl_msg_ControlRequest& m);
  void reply(const vbrl_msg_ControlRequest& m, bool ok, const std::string& error, std::vector<double> q, const std::string& json);
  void save_checkpoint_locked();
  void publish_status_locked();
  nlohmann::json status_json_locked() const;  // the Learner's status, with the participants' shares
  // Frees the ids idle for longer than the owners' idle_s, and returns freed memory to the
  // system once many records have gone (a peer that came with 10,000 ids and left).
  void expire_idle_agents_locked(std::chrono::steady_clock::time_point now);
  // The action writer of a reply partition ("" = the default one), created on first use;
  // nullptr (and *why set) when the name is invalid or the partition limit is reached.
  dds::Writer<vbrl_msg_ActionCommand>* action_writer_for(std::string_view partition, const dds::ParticipantKey& sender,
                                                         RejectReason* why);
  void warn_rejected(const vbrl_msg_StateReport& m, RejectReason why) const;
  // Retires reply-partition writers no reader has matched for idle_s (their process is gone):
  // they move to retired_routes_, which tick() deletes after releasing mutex_. dds_delete
  // waits for listeners in progress, and a listener may be waiting for mutex_.
  void prune_routes_locked(double idle_s);

  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  struct ReplyRoute {
    std::unique_ptr<dds::Writer<vbrl_msg_ActionCommand>> writer;
    std::chrono::steady_clock::time_point last_used;
  };
  std::vector<const dds::Writer<vbrl_msg_ActionCommand>*> unflushed_;  // written in this burst

  ServerOptions options_;
  std::mutex mutex_;  // guards learner_, store_ and the counters below
  Learner learner_;
  AgentOwners owners_;  // which participant each agent id belongs to
  Store store_;
  std::string server_id_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_checkpoint_;
  std::uint64_t bad_wire_ = 0;  // messages rejected before reaching the learner
  std::uint64_t route_refused_ = 0;  // reports refused: bad reply partition or too many
  std::uint64_t agents_freed_ = 0;   // ids freed (writer gone or idle) since the server started
  std::uint64_t freed_at_trim_ = 0;  // agents_freed_ when memory was last returned

  dds::Participant participant_;
  dds::Writer<vbrl_msg_ActionCommand> action_writer_;  // default partition (empty reply_partition)
  std::unordered_map<std::string, ReplyRoute, StringHash, std::equal_to<>> routes_;  // reply partition -> writer
  std::vector<std::unique_ptr<dds::Writer<vbrl_msg_ActionCommand>>> retired_routes_;  // to delete, unlocked
  dds::Writer<vbrl_msg_Mission> mission_writer_;
  dds::Writer<vbrl_msg_ControlReply> reply_writer_;
  dds::Writer<vbrl_msg_ServerStatus> status_writer_;
  // Readers last: their listeners may fire as soon as they exist, and use everything above.
  std::atomic<bool> answer_inline_{true};  // agent count <= kInlineAgents, updated per burst
  std::mutex burst_mutex_;                 // guards burst_pending_ and stopping_ for burst_cv_
  std::condition_variable burst_cv_;
  bool burst_pending_ = false;
  bool stopping_ = false;
  std::thread state_thread_;
  std::unique_ptr<dds::Reader<vbrl_msg_StateReport>> state_reader_;
  std::unique_ptr<dds::WriterIdentities> state_senders_;    // guarded by mutex_
  std::unique_ptr<dds::Reader<vbrl_msg_MissionRequest>> mission_reader_;
  std::unique_ptr<dds::WriterIdentities> mission_senders_;  // guarded by mutex_
  std::unique_ptr<dds::Reader<vbrl_msg_ControlRequest>> control_reader_;
};

}  // namespace vbrl
