// server_node.h: qserver, composed. One DDS participant, and the parts that share the
// Learner under one mutex (the learner's mutex), each in its own file:
//   checkpointer.h     the store: resume, checkpoints, the episode log
//   agent_owners.h     which participant each agent id belongs to, and each one's share
//   reply_routes.h     the action writer of each reply partition
//   agent_release.h    ids freed when their writer leaves, or when idle
//   answer_path.h      state reports in, actions out (the hot path, a thread of its own)
//   mission_service.h  mission requests in, missions out
//   control_service.h  control requests (qctl, the dashboard) in, replies out
//   status_snapshot.h  the status, taken once and shown as ServerStatus, qctl status and the
//                      progress line
//   ros2_status.h      the ServerStatus again as ROS 2's /vbrl/status
// The main thread calls tick() every checkpoint period (or progress period, if shorter) to
// free idle ids, retire unused reply writers, publish the status, append finished episodes and
// checkpoint the table.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/dds.h"
#include "common/topics.h"
#include "server/agent_owners.h"
#include "server/agent_release.h"
#include "server/answer_path.h"
#include "server/checkpointer.h"
#include "server/control_files.h"
#include "server/control_service.h"
#include "server/learner.h"
#include "server/roles.h"
#include "server/mission_service.h"
#include "server/reply_routes.h"
#include "server/ros2_status.h"
#include "server/status_snapshot.h"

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
  // The DDS domain of the ROS 2 status topic /vbrl/status (ros2_status.h); none: `domain`.
  std::optional<int> ros2_domain;
};

class ServerNode {
 public:
  // roles: the first is the shooter's (roles.h); at least one.
  ServerNode(const ServerOptions& options, const std::vector<RoleSpec>& roles);
  ~ServerNode();  // stop_listening()

  // Stops answering: no listener runs and the state thread has ended once this returns, so a
  // tick(true) after it checkpoints everything the server answered. Idempotent.
  void stop_listening();
  // Periodic work on the caller's thread: idle ids, status, episodes to the store, and a
  // checkpoint when due (always when final is true).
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
  StatusSnapshot status_locked(StatusDetail detail) const;
  void publish_status_locked();  // on vbrl/status and /vbrl/status

  // Declared in the order they are built: each part uses only those above it. The readers,
  // whose listeners may fire as soon as they exist, are in the last three.
  std::mutex mutex_;  // the learner's mutex: guards roles_ and every part below but the checkpointer's store
  Roles roles_;
  Checkpointer checkpointer_;  // restores learner_ from the store before anything answers
  ControlFiles control_files_;
  std::string server_id_;
  std::chrono::steady_clock::time_point started_;
  dds::Participant participant_;
  dds::Writer<vbrl_msg_ServerStatus> status_writer_;
  Ros2Status ros2_status_;
  AgentOwners owners_;
  ReplyRoutes routes_;
  AgentRelease release_;
  AnswerPath answers_;
  MissionService missions_;
  ControlService control_;
};

}  // namespace vbrl
