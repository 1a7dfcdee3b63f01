// in_process_agent.h: one simulated robot on the in-process channel: the agent link
// (robot_agent/link/agent_link.h) that sim_agent's robots run over DDS, here answered at once by
// a Learner in the same process (in_process_channel.h). The trainer drives it one action at
// a time: in-process learning lets its robots take turns, the evaluation (docs/EVALUATION.md) and the policy
// search play one robot's episode to its end.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "robot_agent/link/agent_link.h"
#include "robot_agent/sim/sim_robot.h"
#include "trainer/in_process_channel.h"

namespace vbrl {

class InProcessAgent {
 public:
  InProcessAgent(const AgentLinkConfig& link, const SimRobotConfig& robot, InProcessChannel& channel);

  // Learning: asks for episode `episode`'s mission, places the robot at its start and sends
  // the first report. False when the learner granted no mission.
  bool begin_mission(std::uint32_t episode, std::uint64_t noise_seed);
  // Evaluation (or any start the agent chooses): episode `episode` from `start`.
  void begin(std::uint32_t episode, const StartConfig& start, std::uint64_t noise_seed);
  // Executes the action that answered the last report and sends the next report. Only while
  // has_action(). step() = report(execute()); execute() touches only this agent's robot
  // (in-process learning runs its robots' executes on several threads, then their reports in order).
  ActionResult step();
  ActionResult execute();
  void report(const ActionResult& result);
  bool has_action() const { return action_.has_value(); }

  const vbrl_msg_StateReport& last_report() const { return link_.last_report(); }
  SimRobot& robot() { return robot_; }
  const SimRobot& robot() const { return robot_; }

  // Where an episode can be resumed (the policy search's replays): the link with its report
  // in flight, not yet answered, and the robot as it was then.
  struct Resume {
    AgentLink link;
    SimRobot::Snapshot robot;
  };
  Resume resume_point() const { return {link_, robot_.snapshot()}; }
  // Restores a resume point and sends its report again, to be answered anew.
  void resume(const Resume& r);

  // Called with every report just before it is sent (the robot and the link as they are
  // then, the learner not yet answered): what the evaluation tallies and the search's
  // resume points are made from.
  using Observer = std::function<void(const vbrl_msg_StateReport&)>;
  void observe(Observer observer) { observer_ = std::move(observer); }

 private:
  void send(const vbrl_msg_StateReport& report);

  AgentLink link_;
  SimRobot robot_;
  InProcessChannel& channel_;
  std::optional<int> action_;  // the answer to the report in flight
  Observer observer_;
};

}  // namespace vbrl
