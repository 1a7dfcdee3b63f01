// resend_timer.cpp: an overdue link's message, sent again.
#include "robot_agent/link/resend_timer.h"

namespace vbrl {

bool ResendTimer::resend_if_overdue(AgentLink& link, AgentChannel& channel, Clock::time_point now) {
  if (!link.overdue(now)) return false;
  link.resent(now);
  if (link.waiting() == AgentLink::Waiting::kMission) channel.send(link.last_request());
  else channel.send(link.last_report());
  ++resends_;
  return true;
}

}  // namespace vbrl
