// server_node.h: qserver's DDS side. It owns the participant, one reader and writer per
// topic of common/topics.h (and one action writer per reply partition), the Learner and
// the Store, and wires them together. State reports, the hot path, are taken by a thread of
// their own in bursts (everything that arrived while the last burst was answered): each
// goes to the Learner under one mutex and its action is written batched; at the end of the
// burst every writer written to is flushed once, so the answers to one agent process leave
// in as few packets as fit. Mission and control requests are handled by listeners (on
// Cyclone's receive thread). The main thread calls tick() every checkpoint period (or progress
// period, if shorter) to publish status, append finished episodes and checkpoint the table.
// A checkpoint is copied under the learner's mutex and written to the store outside it, so
// the answer path waits only for the copy; store_mutex_ serialises the writes.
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
#include "server/control_files.h"
#include "server/learner.h"
#include "server/store.h"

namespace vbrl {

struct ServerOptions {
  int domain = 0;
  std::string store_path = "vbrl.sqlite";
  double progress_period_s = 5.0;    // progress line
  // Table, curriculum and counters to the store: a SIGKILL loses at most this much learning
  // (plus one checkpoint's write, milliseconds). qserver --checkpoint-period.
  double checkpoint_period_s = 1.0;
  std::int64_t episode_log_rows = 2'000'000;  // the store's episode log keeps the newest this many (about 100 B each)
  std::string control_dir;  // the only directory REQ_SAVE / REQ_LOAD touch; empty: the store's own
  int max_reply_partitions = topics::kMaxReplyPartitions;  // action writers, one per reply partition
  AgentOwnersConfig owners;  // agent ids and reply partitions per participant, idle expiry
  // qserver's effective options (kept_settings.h), written to the store's meta 'settings' at
  // start; null: none written.
  nlohmann::json settings;
};

class ServerNode {
 public:
  ServerNode(const ServerOptions& options, const LearnerConfig& config);
  ~ServerNode();  // stop_listening()

  // Stops answering: no listener runs and the state thread has ended once this returns, so a
  // tick(true) after it checkpoints everything the server answered. Idempotent.
  void stop_listening();
  // Periodic work on the caller's thread: episodes to the store, status, progress line,
  // and a checkpoint when due (always when final is true).
  void tick(bool final);
  // What the progress line (common/progress_line.h) shows: the learning episodes counted, the
  // rest of the state (compared for change) and the checkpoint timings (shown, not compared).
  struct Progress {
    std::uint64_t learn_episodes = 0;
    std::string detail;
    std::string timings;
  };
  Progress progress();

 private:
  // State reports are answered where the latency is lowest while few agents run, and where
  // the throughput is highest when many do: with at most kInlineAgents agents the reader's
  // listener answers them on Cyclone's receive thread (one thread hop less: loop latency as
  // ddsperf's); with more, the listener only wakes the state thread, which takes the burst,
  // answers it and flushes once per reply partition while the receive thread keeps reading
  // the network (bench.sh: about 3 times the exchanges per second at 64 agents). A burst that
  // answered nothing (every report refused: a flood of restarts, say) had nothing to batch, so
  // the next is taken inline too: handing each refused report to the state thread cost the
  // server a futex wake, a sleep and two context switches, a quarter of its CPU per report.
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
  // REQ_SAVE and REQ_LOAD: files are read and written without the learner's mutex held.
  void on_file_request(const vbrl_msg_ControlRequest& m);
  nlohmann::json save_request(const std::string& name);
  nlohmann::json load_request(const std::string& name);
  void refuse_control(const vbrl_msg_ControlRequest& m, const std::string& why);
  void reply(const vbrl_msg_ControlRequest& m, bool ok, const std::string& error, std::vector<double> q, const std::string& json);
  // A checkpoint copied under mutex_, numbered in the order taken: the tick and REQ_SAVE may
  // write theirs in either order, and an older one never replaces a newer one in the store.
  struct TakenCheckpoint {
    Checkpoint checkpoint;
    std::uint64_t number;
  };
  TakenCheckpoint take_checkpoint_locked();
  void write_checkpoint(const TakenCheckpoint& taken);  // takes store_mutex_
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
  std::mutex mutex_;  // guards learner_ and the counters below
  Learner learner_;
  AgentOwners owners_;  // which participant each agent id belongs to
  std::mutex store_mutex_;  // guards store_ and the checkpoint timings; taken after mutex_, never before
  Store store_;
  std::uint64_t checkpoint_written_ = 0;  // number of the checkpoint in store_ (guarded by store_mutex_)
  ControlFiles control_files_;
  // The last checkpoint's copy (under mutex_: the answer path waits for it) and write (not).
  std::atomic<double> checkpoint_copy_ms_{0}, checkpoint_write_ms_{0};
  std::string server_id_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_checkpoint_;
  std::uint64_t checkpoints_taken_ = 0;
  std::uint64_t bad_wire_ = 0;  // messages rejected before reaching the learner
  std::uint64_t control_refused_ = 0;  // control requests refused (qctl status: control_refused)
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
  std::atomic<bool> answer_inline_{true};  // few agents, or the last burst answered nothing; per burst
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
