// control_service.h: the control plane, control requests in and replies out
// (ControlRequest / ControlReply, docs/PROTOCOL.md): status, a state's values, the whole
// table, saving a checkpoint and loading a table. Reads come on vbrl/control_request, saves and
// loads on vbrl/control_change (common/topics.h), which on a secured domain only the control
// role may publish; a kind on the other kind's topic is refused with the reason and counted
// (control_wrong_topic), on any domain. Any DDS peer can send a request, so each is
// checked first (control_request.h) and files are touched only inside the control directory
// (control_files.h); a refused request is answered with the reason and counted. The listener
// runs on Cyclone's receive thread. Status, policy and table are answered under the learner's
// mutex after the state reports waiting (a request sees every report that arrived before it);
// saves and loads read and write their files without it held, each once however often it is
// repeated (done_requests.h).
// Each participant's requests are budgeted (control_budget.h): one over its share, or over
// the total, is dropped unanswered and counted (control_rate_limited). A reply is written in the
// partition the request names (control_replies.h) and unregistered at once, so neither the
// server nor any reader keeps it once delivered.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "server/answer_path.h"
#include "server/checkpointer.h"
#include "server/control_budget.h"
#include "server/control_replies.h"
#include "server/control_files.h"
#include "server/control_request.h"
#include "server/done_requests.h"
#include "server/roles.h"
#include "vbrl.h"

namespace vbrl {

class ControlService {
 public:
  // The status document REQ_STATUS answers, taken with the learner's mutex held.
  using StatusLocked = std::function<nlohmann::json()>;
  // Starts the reader: requests are answered from then on.
  ControlService(const dds::Participant& participant, std::mutex& learner_mutex, Roles& roles, AnswerPath& answers,
                 Checkpointer& checkpointer, const ControlFiles& files, StatusLocked status_locked,
                 const ControlBudgetConfig& budget = {});
  ~ControlService();  // stop()
  ControlService(const ControlService&) = delete;
  ControlService& operator=(const ControlService&) = delete;

  void stop();  // no listener runs once this returns; idempotent
  // Requests refused (qctl status: control_refused). Guarded by the learner's mutex.
  std::uint64_t refused() const { return refused_; }
  // Of those, requests on the other kind's topic: a save or load on vbrl/control_request, a read
  // on vbrl/control_change (qctl status: control_wrong_topic). Guarded by the learner's mutex.
  std::uint64_t wrong_topic() const { return wrong_topic_; }
  // Requests dropped over a participant's or the total budget (qctl status:
  // control_rate_limited). Any thread.
  std::uint64_t rate_limited() const { return rate_limited_.load(std::memory_order_relaxed); }
  // Reply writers closed since the last call, for the caller to delete (control_replies.h).
  std::vector<std::unique_ptr<ControlReplies::ReplyWriter>> take_retired_replies() { return replies_.take_retired(); }

 private:
  using RequestReader = dds::Reader<vbrl_msg_ControlRequest>;
  void on_available(ControlTopic topic);  // takes one topic's requests: budgets, then answers them
  void take_requests(RequestReader& reader, dds::WriterIdentities& senders, ControlTopic topic);
  void on_request(const vbrl_msg_ControlRequest& m, const dds::ParticipantKey& sender);
  void answer_locked(const vbrl_msg_ControlRequest& m, const Learner& learner, const ControlCommand& command);
  // The role the request names; std::invalid_argument naming it when the server has none.
  std::size_t role_of(const vbrl_msg_ControlRequest& m) const;
  void on_file_request(const vbrl_msg_ControlRequest& m, const dds::ParticipantKey& sender);  // REQ_SAVE, REQ_LOAD, once each
  nlohmann::json save(const std::string& name, std::size_t role);
  nlohmann::json load(const std::string& name, std::size_t role);
  void refuse_locked(const vbrl_msg_ControlRequest& m, const std::string& why);
  void reply(const vbrl_msg_ControlRequest& m, bool ok, const std::string& error, std::vector<double> q, const std::string& json);

  std::mutex& learner_mutex_;
  Roles& roles_;
  AnswerPath& answers_;
  Checkpointer& checkpointer_;
  const ControlFiles& files_;
  StatusLocked status_locked_;
  std::uint64_t refused_ = 0;
  std::uint64_t wrong_topic_ = 0;
  std::atomic<std::uint64_t> rate_limited_{0};
  std::mutex listeners_mutex_;  // the two readers' listeners run one at a time: they share what follows
  ControlBudget budget_;        // under listeners_mutex_: one budget per participant over both topics
  ControlReplies replies_;      // under listeners_mutex_
  DoneRequests done_;           // under listeners_mutex_
  std::unique_ptr<dds::WriterIdentities> senders_, change_senders_;  // of each reader's writers; under listeners_mutex_
  // Last: a listener may fire as soon as its reader exists, and uses everything above.
  std::unique_ptr<RequestReader> reader_;         // vbrl/control_request
  std::unique_ptr<RequestReader> change_reader_;  // vbrl/control_change
};

}  // namespace vbrl
