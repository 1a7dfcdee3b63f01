// in_process_channel.h: the agent link's channel (robot_agent/link/agent_link.h) when the
// server's Learner runs in the same process: a report or mission request goes straight to
// the Learner, decoded as qserver decodes it (server/wire_codec.h), and its answer comes
// back as the ActionCommand or Mission qserver would publish. No DDS, no threads, no clock:
// the in-process trainer's learning, evaluation and search are deterministic for a seed.
#pragma once

#include <optional>

#include "server/learner.h"
#include "vbrl.h"

namespace vbrl {

class InProcessChannel {
 public:
  explicit InProcessChannel(Learner& learner) : learner_(learner) {}

  // The learner's answer to a report (none for one that ends its episode, or a rejected one).
  std::optional<vbrl_msg_ActionCommand> send(const vbrl_msg_StateReport& report);
  // The learner's mission for a request (none when it refuses the request).
  std::optional<vbrl_msg_Mission> send(const vbrl_msg_MissionRequest& request);

  Learner& learner() { return learner_; }

 private:
  Learner& learner_;
};

}  // namespace vbrl
