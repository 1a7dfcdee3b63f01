// mission_service.h: mission requests in, missions out. An agent asks for the start of its
// next episode (MissionRequest); the request is admitted as a report is (the agent id must be
// the sender's, agent_owners.h) and the Learner of the role it names (roles.h) draws the
// mission from its curriculum; an unknown role is refused and counted. The mission is published
// in the reply partition the request names (reply_routes.h: only there, so an agent process
// reads its own robots' missions only, and refused and counted when that partition is not the
// sender's), or in the default partition when it names none (clients before the field). The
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
#include "server/reply_routes.h"
#include "server/roles.h"
#include "vbrl.h"

namespace vbrl {

class MissionService {
 public:
  // Starts the reader: requests are answered from then on.
  MissionService(const dds::Participant& participant, std::mutex& learner_mutex, Roles& roles, AgentOwners& owners,
                 ReplyRoutes& routes, AgentRelease& release, AnswerPath& answers);
  ~MissionService();  // stop()
  MissionService(const MissionService&) = delete;
  MissionService& operator=(const MissionService&) = delete;

  void stop();  // no listener runs once this returns; idempotent
  // Requests whose sender's writer left before they were taken (kNotOwner), or that named a
  // role this server does not have (kUnknownRole); refusals of their reply partition are
  // counted by the routes (reply_routes.h). Guarded by the
  // learner's mutex.
  const AdmissionCounts& refused() const { return refused_; }

 private:
  void on_available();  // the reader's listener
  void answer_locked(const vbrl_msg_MissionRequest& m, const dds::ParticipantKey& sender, std::chrono::steady_clock::time_point now);

  std::mutex& learner_mutex_;
  Roles& roles_;
  AgentOwners& owners_;
  ReplyRoutes& routes_;
  AgentRelease& release_;
  AnswerPath& answers_;
  AdmissionCounts refused_;
  // Last: the listener may fire as soon as the reader exists, and uses everything above.
  std::unique_ptr<dds::Reader<vbrl_msg_MissionRequest>> reader_;  // guarded by the learner's mutex
  std::unique_ptr<dds::WriterIdentities> senders_;                // guarded by the learner's mutex
};

}  // namespace vbrl
