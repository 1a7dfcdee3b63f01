// learner.h: the server's learning loop, independent of DDS so it can be tested directly.
// It owns the Q table, the TD update, action selection, the curriculum and the agents'
// records; qserver feeds it the agents' messages (under one mutex) and sends back what it
// answers, learn_in_process and the policy search call it directly.
//
// One step, in the order the paper's algorithm lists it (section 2), as on_state runs it:
//   1. s  <- the state the agent reported last time        (its record, agent_records.h)
//   2. a  <- epsilon-greedy in Q(s, .)                      (answered in the previous call)
//   3. s', r <- this report (after the agent repeated a until the state changed)
//   4. Q(s, a) updated by equation (3)                      (td_update.h)
//   5. a' <- the action for s'                              (action_selection.h)
// Evaluation episodes (Mode::kEval) are answered by the greedy rule (greedy.h) and change
// nothing learned.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/start_sampler.h"
#include "common/state_layout.h"
#include "server/action_selection.h"
#include "server/agent_records.h"
#include "server/checkpoint.h"
#include "server/curriculum.h"
#include "server/episode_record.h"
#include "server/learner_config.h"
#include "server/q_table.h"
#include "server/state_report.h"
#include "server/td_update.h"

namespace vbrl {

struct MissionAnswer {
  int stage;
  double difficulty;
  StartConfig start;
};

class Learner {
 public:
  explicit Learner(const LearnerConfig& config);

  Answer on_state(const StateMsg& msg);
  // Whether `msg` is what the protocol has its agent send next: seq 0 when no episode of its
  // is open, or seq + 1 of the open episode once the server has answered (docs/PROTOCOL.md).
  // Anything else (a restart, a resend, a report out of order or of an unknown episode) is
  // off-protocol; qserver rate-limits those per agent (agent_owners.h).
  bool follows_protocol(const StateMsg& msg) const;
  // The next mission for the agent's `episode`; nullopt (and *why) when refused.
  std::optional<MissionAnswer> on_mission_request(const std::string& agent_id, std::uint32_t episode, RejectReason* why);

  // The action an evaluation episode is answered in `state` without the loop rule's history:
  // the greedy rule (greedy.h), leaving out `excluded` (-1: none). qctl policy shows it.
  int greedy(int state, int excluded = -1) const;
  double epsilon() const;
  const QTable& table() const { return table_; }
  const Curriculum& curriculum() const { return curriculum_; }
  const LearnerConfig& config() const { return config_; }
  // The loop rule's decay (config.loop_decay); it acts on evaluation episodes only, so one
  // learned table can be evaluated with and without it.
  void set_loop_decay(double decay);

  // Replaces the table (qctl load); refuses a table with a non-finite value or one beyond
  // q_bound(gamma) (std::invalid_argument), or one of another state layout (std::runtime_error
  // naming both layouts).
  void replace_table(const QValues& q);
  void replace_table(const Checkpoint& c);
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& c);  // throws std::runtime_error on a bad document

  std::vector<EpisodeRecord> drain_finished();  // episodes ended since the last drain
  // The counters below are what qserver's status shows (status_snapshot.h).
  void set_wall_clock(double seconds_since_store_created) { wall_s_ = seconds_since_store_created; }
  double wall_offset() const { return wall_offset_s_; }
  double wall_clock() const { return wall_s_; }  // seconds since the store was created
  std::uint64_t learn_episodes() const { return learn_episodes_; }
  std::uint64_t learn_goals() const { return learn_goals_; }
  std::uint64_t eval_episodes() const { return eval_episodes_; }
  std::uint64_t eval_goals() const { return eval_goals_; }
  std::uint64_t updates() const { return updates_; }
  std::uint64_t duplicates() const { return duplicates_; }          // resends answered again
  std::uint64_t abandoned_episodes() const { return abandoned_; }   // episodes left unfinished
  // The reports and mission requests this Learner refused, by reason, and their sum.
  const std::map<RejectReason, std::uint64_t>& rejected() const { return rejected_; }
  std::uint64_t rejected_total() const;
  std::size_t agent_count() const { return agents_.size(); }
  // Episodes finished since this server started by the robots of one kind (qctl status "bodies").
  struct BodyTally {
    std::uint64_t learn_episodes = 0, learn_goals = 0, eval_episodes = 0, eval_goals = 0;
  };
  const BodyTally& tally(BodyKind body) const { return by_body_[int(body)]; }
  std::size_t agent_count(BodyKind body) const { return agents_.count(body); }
  // An agent's record (nullptr: none), and its replacement: a replay resumes an evaluation
  // episode where it was (trainer/policy_search.cpp).
  const AgentRecord* agent_record(const std::string& id) const { return agents_.find(id); }
  void restore_agent_record(const std::string& id, const AgentRecord& rec) { agents_.replace(id, rec); }
  // Drops an agent's record (its writer went away, or it fell idle): an episode in flight is
  // abandoned, a mission granted for a later one forgotten. Nothing learned changes.
  void forget_agent(const std::string& id) { abandoned_ += agents_.erase(id); }
  // A contributor (a DDS participant's name, StateMsg::contributor) left: curriculum.h's forget.
  void forget_contributor(const std::string& contributor) { curriculum_.forget(contributor); }

 private:
  Answer reject(RejectReason why);
  Answer begin_episode(AgentRecord& rec, const StateMsg& m);
  Answer adopt_unknown(AgentRecord& rec, const StateMsg& m);
  Answer step(AgentRecord& rec, const StateMsg& m);
  Answer act(AgentRecord& rec, int state, int excluded = -1);
  // Equation (3) for the step (state, action) that report m ends; next_action >= 0: SARSA's
  // bootstrap Q(s', a') instead of max Q(s', .).
  void learn(AgentRecord& rec, int state, int action, const StateMsg& m, int next_action);
  void finish(AgentRecord& rec, const StateMsg& m);
  int mission_stage();
  void require_layout(const StateLayout& stored) const;

  LearnerConfig config_;
  QTable table_;
  TdUpdate td_;
  ActionSelection selection_;
  Curriculum curriculum_;
  std::mt19937_64 mission_rng_;
  AgentRecords agents_;
  std::vector<EpisodeRecord> finished_;
  std::map<RejectReason, std::uint64_t> rejected_;  // reason -> count
  std::uint64_t learn_episodes_ = 0, learn_goals_ = 0;
  std::uint64_t eval_episodes_ = 0, eval_goals_ = 0;
  std::uint64_t updates_ = 0, duplicates_ = 0, abandoned_ = 0;
  std::array<BodyTally, kBodyKinds> by_body_{};
  double wall_s_ = 0;         // seconds since the store was created, set by the server
  double wall_offset_s_ = 0;  // wall_s at the last restore
};

}  // namespace vbrl
