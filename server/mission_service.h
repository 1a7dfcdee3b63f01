// mission_service.h: mission requests in, missions out. An agent asks for the start of its
// next episode (MissionRequest); the request is admitted as a report is (the agent id must be
// the sender's, agent_owners.h) and the Learner of the role it names (roles.h) draws the
// mission from its curriculum; an unknown role is refused and counted. The
// listener runs on Cyclone's receive thread under the learner's mutex, and answers every
// state report still waiting first: an agent sends its terminal report before the next
// mission request, and Cyclone stores them in that order, so the mission is drawn from the
// curriculum that report updated. A request's instance that ends frees its id
// (agent_release.h).
#pragma once

#include <memory>
#include <mutex>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "server/admission.h"
#include "server/agent_owners.h"
#include "server/agent_release.h"
#include "server/answer_path.h"
#include "server/roles.h"
#include "vbrl.h"

namespace vbrl {

class MissionService {
 public:
  // Starts the reader: requests are answered from then on.
  MissionService(const dds::Participant& participant, std::mutex& learner_mutex, Roles& roles, AgentOwners& owners,
                 AgentRelease& release, AnswerPath& answers);
  ~MissionService();  // stop()
  MissionService(const MissionService&) = delete;
  MissionService& operator=(const MissionService&) = delete;

  void stop();  // no listener runs once this returns; idempotent
  // Requests whose sender's writer left before they were taken (kNotOwner), or that named a
  // role this server does not have (kUnknownRole). Guarded by the
  // learner's mutex.
  const AdmissionCounts& refused() const { return refused_; }

 private:
  void on_available();  // the reader's listener
  void answer_locked(const vbrl_msg_MissionRequest& m);

  std::mutex& learner_mutex_;
  Roles& roles_;
  AgentOwners& owners_;
  AgentRelease& release_;
  AnswerPath& answers_;
  AdmissionCounts refused_;
  dds::Writer<vbrl_msg_Mission> writer_;
  // Last: the listener may fire as soon as the reader exists, and uses everything above.
  std::unique_ptr<dds::Reader<vbrl_msg_MissionRequest>> reader_;  // guarded by the learner's mutex
  std::unique_ptr<dds::WriterIdentities> senders_;                // guarded by the learner's mutex
};

}  // namespace vbrl
