// agent_link.h: one agent's side of the protocol (docs/PROTOCOL.md), written once for every
// agent there is: sim_agent's K robots, real_agent's one, the in-process trainer's robots
// and the benchmarks' clients. It numbers episodes and steps, asks for a learning episode's
// mission, writes the report that opens an episode (seq 0) and the one after each action
// (seq + 1, with its reward and ending), recognises the answers meant for the report in
// flight, and says when that report or request is overdue for a resend. It neither moves a
// robot nor touches DDS: the robot is an ActionRepeater over a Body, the channel is DDS
// (agent_channel.h) or a Learner in the same process (trainer/in_process_channel.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "common/start_sampler.h"
#include "common/state_layout.h"
#include "robot_agent/link/action_repeater.h"
#include "vbrl.h"

namespace vbrl {

// What the agent asks the server for: learning (epsilon-greedy, Q updated, missions from the
// curriculum) or evaluation (greedy, nothing learned, starts chosen by the agent).
enum class AgentMode : std::uint8_t { kLearn = vbrl_msg_MODE_LEARN, kEval = vbrl_msg_MODE_EVAL };
// The kind of robot behind the link, told to the server in every report (StateReport.body).
enum class AgentBody : std::uint8_t { kSim = vbrl_msg_BODY_SIM, kReal = vbrl_msg_BODY_REAL };

struct AgentLinkConfig {
  std::string agent_id;         // unique per robot on the domain, at most 63 characters
  std::string reply_partition;  // where the server is to publish this agent's actions and missions ("": default)
  StateLayout layout = StateLayout::paper();  // the bins the robot discretises in
  AgentMode mode = AgentMode::kLearn;
  double resend_after_s = 1.0;  // an unanswered report or mission request is sent again after this
  AgentBody body = AgentBody::kSim;
  std::string role;             // the server's role this robot learns in ("": its first, the shooter; roles.h)
};

// Agent `agent_id` in `mode` on `layout`, answered in `reply_partition`; the rest the defaults.
inline AgentLinkConfig agent_link_config(std::string agent_id, StateLayout layout, AgentMode mode, std::string reply_partition = "") {
  AgentLinkConfig c;
  c.agent_id = std::move(agent_id);
  c.reply_partition = std::move(reply_partition);
  c.layout = layout;
  c.mode = mode;
  return c;
}

class AgentLink {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Waiting { kNothing, kMission, kAction };

  explicit AgentLink(const AgentLinkConfig& config);

  // Learning: the request for episode `episode`'s mission, to send now.
  const vbrl_msg_MissionRequest& request_mission(std::uint32_t episode, Clock::time_point now = Clock::now());
  // The start a mission gives, when it answers the request in flight; nullopt for another
  // agent's, a late or a repeated one.
  std::optional<StartConfig> take_mission(const vbrl_msg_Mission& m);

  // Opens episode `episode` in the first frame's state: the report seq 0, to send now.
  const vbrl_msg_StateReport& open(std::uint32_t episode, int first_state, Clock::time_point now = Clock::now());
  // What an ActionCommand is to this agent: not the answer to the report in flight (another
  // agent's, a late or a repeated one), its action, or an answer out of the action range
  // (counted in bad_actions; the episode ends: end_episode()).
  enum class Answered { kNotOurs, kAction, kOutOfRange };
  struct Taken {
    Answered kind = Answered::kNotOurs;
    int action = -1;  // 0..8 when kind is kAction
  };
  Taken take_action(const vbrl_msg_ActionCommand& a);
  // The report that ends the episode in flight early (truncated, in the last state seen), to
  // send now: the server's answer was unusable.
  const vbrl_msg_StateReport& end_episode(Clock::time_point now = Clock::now());
  // The report after an action, to send now; the episode is over when it says so.
  const vbrl_msg_StateReport& report(const ActionResult& r, Clock::time_point now = Clock::now());

  // An unanswered request or report is overdue after resend_after_s; resent() restarts its clock.
  bool overdue(Clock::time_point now) const;
  void resent(Clock::time_point now) {
    sent_at_ = now;
    ++unanswered_resends_;
  }
  // The episode's opening report (seq 0) or its mission request went unanswered through
  // kResendsBeforeFreshId resends (agent_id.h): the server, if live, refuses this id.
  bool opening_unanswered() const;
  // Takes `agent_id` instead (a refused one is given up): the request or report in flight is
  // the same under the new id, and is to be resent.
  void rename(const std::string& agent_id);

  Waiting waiting() const { return waiting_; }
  bool in_episode() const { return waiting_ == Waiting::kAction; }
  const vbrl_msg_StateReport& last_report() const { return report_; }
  const vbrl_msg_MissionRequest& last_request() const { return request_; }
  const std::string& agent_id() const { return config_.agent_id; }
  const AgentLinkConfig& config() const { return config_; }
  std::uint64_t bad_actions() const { return bad_actions_; }

 private:
  bool mine(const char* agent_id) const;

  AgentLinkConfig config_;
  vbrl_msg_StateReport report_{};    // the report in flight (or the last one), kept for a resend
  vbrl_msg_MissionRequest request_{};
  Waiting waiting_ = Waiting::kNothing;
  Clock::time_point sent_at_;
  std::uint64_t bad_actions_ = 0;
  int unanswered_resends_ = 0;  // of the request or report in flight
};

}  // namespace vbrl
