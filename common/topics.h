// topics.h: the vbrl topic names and the QoS of each, with the reason for every policy.
// This is the wire contract (docs/PROTOCOL.md repeats it for outside clients): any DDS
// program that uses these names, the types in idl/vbrl.idl and compatible QoS can play
// agent, server or qctl.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/dds.h"

namespace vbrl::topics {

inline constexpr const char* kState = "vbrl/state";                       // agent -> server
inline constexpr const char* kAction = "vbrl/action";                     // server -> agent,
                                                                          // in the report's reply partition
inline constexpr const char* kMissionRequest = "vbrl/mission_request";    // agent -> server
inline constexpr const char* kMission = "vbrl/mission";                   // server -> agent
inline constexpr const char* kControlRequest = "vbrl/control_request";    // client -> server: reads
inline constexpr const char* kControlChange = "vbrl/control_change";      // client -> server: save, load
inline constexpr const char* kControlReply = "vbrl/control_reply";        // server -> client
inline constexpr const char* kStatus = "vbrl/status";                     // server -> all
inline constexpr const char* kReferee = "vbrl/referee";                   // referee -> agents
inline constexpr const char* kViewRequest = "vbrl/view_request";          // dashboard -> sim_agent
inline constexpr const char* kSimPose = "vbrl/sim_pose";                  // sim_agent -> dashboards
inline constexpr const char* kSimFrame = "vbrl/sim_frame";                // sim_agent -> dashboards
inline constexpr const char* kStateBatch = "vbrl/state_batch";            // agent process -> server
inline constexpr const char* kActionBatch = "vbrl/action_batch";          // server -> agent process,
                                                                          // in the batch's reply partition

// Control loop (state, action, mission and their requests): reliable, because a lost
// report or action stalls that robot until its resend timer fires; volatile, because a
// late joiner has no use for old steps; keep-last 8 per agent instance, because an agent
// has at most one step in flight but a terminal report, a resend and the next episode's
// first report may queue behind each other while the server is busy.
inline dds::Qos control_loop_qos() {
  dds::Qos q;
  q.reliable().keep_last(8);
  return q;
}

// Batches (vbrl/state_batch, vbrl/action_batch): as the control loop, but one instance per
// agent process carries all its robots, so the history is deeper: a pipelined fleet has two
// batches in flight and a resend or the next round may queue behind them.
inline dds::Qos batch_qos() {
  dds::Qos q;
  q.reliable().keep_last(32);
  return q;
}

// Reply partitions. An ActionCommand is published only in the DDS partition named by the
// StateReport.reply_partition it answers, and every agent process subscribes to vbrl/action
// in its own partition, so each process receives its own agents' actions and nothing else:
// on one topic every client process would read every action and the server would send each
// action once per client process (that fan-out cost 4x the sendmsg calls with 4 processes).
// An empty reply_partition means the default partition "". The server keeps one publisher +
// writer per partition, created on the first report that names it, at most
// kMaxReplyPartitions at a time (qserver --max-reply-partitions); a writer nobody reads any
// more is dropped. The name must not contain the partition wildcards * ? [ ] \.
inline constexpr int kMaxReplyPartitions = 256;
// The partition of this process: "vbrl-<host>-<pid>", within the IDL's string<63>.
inline std::string process_reply_partition() {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  std::string h(host);
  if (h.size() > 40) h.resize(40);
  for (char& c : h) {
    if (c == '*' || c == '?' || c == '[' || c == ']' || c == '\\') c = '_';
  }
  return "vbrl-" + h + "-" + std::to_string(::getpid());
}
// On a secured domain each agent identity may read vbrl/action only in partitions of its own
// (deploy/security.sh grants identity NAME "vbrl-reply-NAME-*"), so an agent process with that
// identity answers in "vbrl-reply-NAME-<host>-<pid>". NAME is 1 to 20 of A-Z a-z 0-9 _ : with no
// '-' in it, one identity's pattern never matches another's partitions ("robot7-*" is not a
// prefix of "robot70-..."). The host is cut to keep the whole within the IDL's string<63>.
inline constexpr std::size_t kMaxIdentityName = 20;
inline bool valid_identity_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxIdentityName) return false;
  for (const char c : name) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!word) return false;
  }
  return true;
}
inline std::string identity_reply_prefix(std::string_view identity) { return "vbrl-reply-" + std::string(identity) + "-"; }
inline std::string identity_reply_partition(std::string_view identity) {
  const std::string process = process_reply_partition().substr(5);  // "<host>-<pid>"
  std::string name = identity_reply_prefix(identity) + process;
  if (name.size() > 62) name.erase(identity_reply_prefix(identity).size(), name.size() - 62);  // the host's start goes
  return name;
}
// The reply partition an agent process answers in: with VBRL_SECURITY=DIR:NAME, NAME's
// (identity_reply_partition), else the process's own (process_reply_partition). Throws
// std::runtime_error when NAME cannot name partitions (valid_identity_name), and DdsError for a
// malformed VBRL_SECURITY. sim_agent, real_agent and the benchmark clients use it.
inline std::string agent_reply_partition() {
  const std::optional<dds::SecurityIdentity> identity = dds::security_from_env();
  if (!identity) return process_reply_partition();
  if (!valid_identity_name(identity->role)) {
    throw std::runtime_error("VBRL_SECURITY identity '" + identity->role +
                             "' cannot name an agent's reply partitions (1 to 20 of A-Z a-z 0-9 _; deploy/security.sh makes such names)");
  }
  return identity_reply_partition(identity->role);
}
// True when name can be a reply partition (no wildcard characters).
inline bool valid_reply_partition(std::string_view name) {
  return name.find_first_of("*?[]\\") == std::string_view::npos;
}

// Control requests come on two topics of one type (ControlRequest): vbrl/control_request carries
// the reads (REQ_STATUS, REQ_POLICY, REQ_TABLE), vbrl/control_change the requests that change the
// server's state (REQ_SAVE, REQ_LOAD). On a secured domain only the control role may publish on
// vbrl/control_change, so a dashboard's certificate cannot save or load; on either domain the
// server refuses and counts a kind that comes on the other kind's topic (control_wrong_topic).
inline bool changes_state(std::uint8_t request_kind) {
  return request_kind == vbrl_msg_REQ_SAVE || request_kind == vbrl_msg_REQ_LOAD;
}
inline const char* control_topic_for(std::uint8_t request_kind) { return changes_state(request_kind) ? kControlChange : kControlRequest; }

// Control requests / replies: reliable (a request must not vanish) and keep-last 16 per
// client, so a burst of requests from one client is answered in order.
inline dds::Qos control_qos() {
  dds::Qos q;
  q.reliable().keep_last(16);
  return q;
}

// Status: reliable, transient-local, keep-last 1: a monitor that joins late gets the latest
// status at once, and only the latest matters. Its writer's liveliness has a short lease: a
// real_agent stops its motors when the server it is attached to dies, SIGKILL included, about
// one lease after (robot_agent/link/status_liveliness.h), long before the 10 s participant lease
// or the next status (one a tick, 1 s) would tell. Cyclone asserts it by itself, loopback or not.
constexpr int kStatusLeaseMs = 100;
inline dds::Qos status_qos() {
  dds::Qos q;
  q.reliable().keep_last(1).transient_local().automatic_liveliness(kStatusLeaseMs);
  return q;
}

// Referee calls: reliable (a lost goal would be a lost reward, a lost "ready" a robot that
// waits for ever), volatile (an old call is no use to an agent that starts later), keep-last
// 8 per robot: a goal and the "ready" after it may queue while the agent is busy.
inline dds::Qos referee_qos() {
  dds::Qos q;
  q.reliable().keep_last(8);
  return q;
}

// Watching a simulated robot (vbrl_dashboard, robot_agent/sim/sim_view.h); none of these reaches
// the learner, and none may slow the robots down.
// View requests: reliable writers (a dashboard's change of robot should arrive at once, not on
// its next repeat a second later), volatile (a request lapses within 3 s anyway), keep-last 1
// per client: only a client's newest request counts. sim_agent reads them best-effort, keeping
// at most 4 * kMaxViewClients clients' instances: a peer inventing client ids can neither grow
// its memory nor, by having its samples refused and resent again and again as a reliable
// reader would, occupy the receive thread that also brings the robots' actions (more than 64
// ids once stopped learning). A lost request is repeated by its dashboard within a second. Of
// those, at most kMaxViewClients are served, at most kMaxViewClientsPerParticipant from any one
// DDS participant.
// The reader keeps all samples, at most kViewRequestsQueued between two of sim_agent's polls, so
// a poll sees how many requests each participant sent (keep-last 1 per client would hide a flood
// under one client id; sim_view.h closes the reader on one).
inline constexpr int kMaxViewClients = 16;
inline constexpr int kMaxViewClientsPerParticipant = 4;
inline constexpr int kViewRequestsQueued = 128;
inline dds::Qos view_request_qos() {
  dds::Qos q;
  q.reliable().keep_last(1);
  return q;
}
inline dds::Qos view_request_reader_qos() {
  dds::Qos q;
  q.best_effort();
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(q.get(), kViewRequestsQueued, 4 * kMaxViewClients, kViewRequestsQueued);
  return q;
}
// Poses: reliable, because each sample carries the path since the previous one and a lost one
// is a gap in the drawn path; volatile (a late dashboard draws from now on); keep-last 4 per
// robot, so a slow dashboard loses old path segments instead of holding up sim_agent.
inline dds::Qos sim_pose_qos() {
  dds::Qos q;
  q.reliable().keep_last(4);
  return q;
}
// Frames: best-effort, volatile, keep-last 1: a frame is worth showing only until the next one
// (at most 200 ms later), so a lost one is not sent again, and a JPEG of up to 64 KiB is never
// queued for a reader that cannot keep up.
inline dds::Qos sim_frame_qos() {
  dds::Qos q;
  q.best_effort().keep_last(1);
  return q;
}

}  // namespace vbrl::topics
