// resend_timer.h: docs/PROTOCOL.md's resend rule on the agent's side, written once for
// sim_agent's fleet (sim_fleet.cpp) and real_agent's loop (real_loop.h): a report or mission
// request that no answer has met within resend_after_s (AgentLink::overdue) is published
// again, the very same message, and its clock restarts. The server recognises the repeated
// seq (or episode) and answers it with the same action (or mission) without learning twice.
#pragma once

#include <chrono>

#include "robot_agent/link/agent_channel.h"
#include "robot_agent/link/agent_link.h"

namespace vbrl {

class ResendTimer {
 public:
  using Clock = AgentLink::Clock;

  // When `link` is overdue at `now`, queues again on `channel` what it waits on (its mission
  // request, or its report in flight; the caller flushes) and restarts its clock. True when
  // it resent something.
  bool resend_if_overdue(AgentLink& link, AgentChannel& channel, Clock::time_point now);

  long long resends() const { return resends_; }  // messages sent again so far

 private:
  long long resends_ = 0;
};

}  // namespace vbrl
