// answer_path.h: qserver's hot path, state reports in and actions out. Each report is
// admitted first (the agent id must be the sender's, agent_owners.h), routed (its reply
// partition must have a writer, reply_routes.h: a report whose answer cannot be delivered
// must not change the table), decoded (wire_codec.h), budgeted when off-protocol (a flood of
// restarts or resends under one id costs the server an answer each), and only then handed to
// the Learner of the role it names (roles.h; an unknown role is refused), whose action is
// written batched; at the end of a burst every writer written to
// is flushed once. A report's instance that ends frees its id (agent_release.h).
//
// Reports are answered where the latency is lowest while few agents run, and where the
// throughput is highest when many do: with at most kInlineAgents agents the reader's listener
// answers them on Cyclone's receive thread (one thread hop less: loop latency as ddsperf's);
// with more, the listener only wakes the state thread, which takes the burst (everything that
// arrived while the last one was answered), answers it and flushes once per reply partition
// while the receive thread keeps reading the network (bench.sh: about 3 times the exchanges
// per second at 64 agents). A burst that answered nothing (every report refused: a flood of
// restarts, say) had nothing to batch, so the next is taken inline too: handing each refused
// report to the state thread cost the server a futex wake, a sleep and two context switches,
// a quarter of its CPU per report.
//
// Batches (vbrl/state_batch, docs/PROTOCOL.md "Batches") come through the same path: one
// sample carries many reports of one agent process. The batch is routed once (its reply
// partition, as a single report's); then every entry passes the single report's admission and
// learning code in turn (admit_locked, learn_locked): its id must be the sender's, its order,
// rate and fields are checked and counted as a single report's are, and a refused entry is
// only left out of the answer. The actions answered go back as one ActionBatch, in entry
// order. When a batch's instance ends (its writer left, or its owner disposed it) every id it
// carried is freed (batch_members.h).
//
// Everything it touches is guarded by the learner's mutex, which the mission and control
// services also take; they call drain_locked first, so a request sees every report that
// arrived before it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "server/admission.h"
#include "server/agent_owners.h"
#include "server/agent_release.h"
#include "server/batch_members.h"
#include "server/roles.h"
#include "server/reply_routes.h"
#include "vbrl.h"

namespace vbrl {

class AnswerPath {
 public:
  static constexpr std::size_t kInlineAgents = 4;

  // Starts the state thread and the reader: reports are answered from then on.
  AnswerPath(const dds::Participant& participant, std::mutex& learner_mutex, Roles& roles, AgentOwners& owners,
             ReplyRoutes& routes, AgentRelease& release);
  ~AnswerPath();  // stop()
  AnswerPath(const AnswerPath&) = delete;
  AnswerPath& operator=(const AnswerPath&) = delete;

  // No listener runs and the state thread has ended once this returns. Idempotent.
  void stop();
  // Takes and answers every report waiting, then flushes. The learner's mutex must be held.
  void drain_locked();
  // Its own refusals: the sender's writer left before the sample was taken, the mode byte
  // is unknown, or the role, a batch entry names another reply partition than its batch, or a
  // batch is beyond MAX_BATCH entries. Guarded by the learner's mutex.
  const AdmissionCounts& refused() const { return refused_; }

 private:
  void on_available();  // the reader's listener
  void state_loop();    // the state thread: wait for a burst, answer it
  using TimePoint = std::chrono::steady_clock::time_point;
  void take_reports_locked(TimePoint now);
  void take_batches_locked(TimePoint now);
  void answer_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender, TimePoint now);
  void answer_batch_locked(const vbrl_msg_StateBatch& b, const dds::ParticipantKey& sender, TimePoint now);
  void batch_gone_locked(const std::string& batch_id, const dds_sample_info_t& info);
  // The rules every report obeys, whether it came alone or in a batch: the id is the sender's
  // (admit_locked), then role, mode, rate and the Learner's checks; the action, if answered.
  bool admit_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender, TimePoint now);
  std::optional<vbrl_msg_ActionCommand> learn_locked(const vbrl_msg_StateReport& m, const dds::ParticipantKey& sender, TimePoint now);
  void warn_unrouted(const vbrl_msg_StateReport* m, AdmissionRefusal why) const;
  void warn_rejected(const vbrl_msg_StateReport& m, const char* why) const;

  std::mutex& learner_mutex_;
  Roles& roles_;
  AgentOwners& owners_;
  ReplyRoutes& routes_;
  AgentRelease& release_;
  AdmissionCounts refused_;
  std::atomic<bool> answer_inline_{true};  // few agents, or the last burst answered nothing; per burst
  std::mutex burst_mutex_;                 // guards burst_pending_ and stopping_ for burst_cv_
  std::condition_variable burst_cv_;
  bool burst_pending_ = false;
  bool stopping_ = false;
  BatchMembers batch_members_;                          // guarded by the learner's mutex
  std::vector<vbrl_msg_ActionCommand> batch_answers_;  // one batch's answers, reused
  std::thread state_thread_;
  // Last: the listener may fire as soon as the reader exists, and uses everything above.
  std::unique_ptr<dds::Reader<vbrl_msg_StateReport>> reader_;  // guarded by the learner's mutex
  std::unique_ptr<dds::WriterIdentities> senders_;             // guarded by the learner's mutex
  std::unique_ptr<dds::Reader<vbrl_msg_StateBatch>> batch_reader_;  // the same, for batches
  std::unique_ptr<dds::WriterIdentities> batch_senders_;
};

}  // namespace vbrl
