// in_process_agent.cpp: the agent link's steps, each answered by the in-process channel.
#include "trainer/in_process_agent.h"

namespace vbrl {

InProcessAgent::InProcessAgent(const AgentLinkConfig& link, const SimRobotConfig& robot, InProcessChannel& channel)
    : link_(link), robot_(robot), channel_(channel) {}

bool InProcessAgent::begin_mission(std::uint32_t episode, std::uint64_t noise_seed) {
  action_.reset();
  const std::optional<vbrl_msg_Mission> mission = channel_.send(link_.request_mission(episode));
  if (!mission) return false;
  const std::optional<StartConfig> start = link_.take_mission(*mission);
  if (!start) return false;
  begin(episode, *start, noise_seed);
  return true;
}

void InProcessAgent::begin(std::uint32_t episode, const StartConfig& start, std::uint64_t noise_seed) {
  send(link_.open(episode, robot_.begin_episode(start, noise_seed)));
}

ActionResult InProcessAgent::step() {
  const ActionResult r = execute();
  report(r);
  return r;
}

ActionResult InProcessAgent::execute() { return robot_.execute(*action_); }

void InProcessAgent::report(const ActionResult& result) { send(link_.report(result)); }

void InProcessAgent::resume(const Resume& r) {
  link_ = r.link;
  robot_.restore(r.robot);
  send(link_.last_report());
}

void InProcessAgent::send(const vbrl_msg_StateReport& report) {
  if (observer_) observer_(report);
  const std::optional<vbrl_msg_ActionCommand> answer = channel_.send(report);
  action_.reset();
  if (!answer) return;
  const AgentLink::Taken taken = link_.take_action(*answer);
  if (taken.kind == AgentLink::Answered::kAction) action_ = taken.action;
}

}  // namespace vbrl
