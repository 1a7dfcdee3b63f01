// learner.h: the server's learning loop, independent of DDS so it can be tested directly.
// It owns the Q table, exploration, the curriculum and every agent's record; qserver feeds
// it the agents' messages (under one mutex) and sends back what it answers.
//
// One step, in the order the paper's algorithm lists it (section 2):
//   1. s  <- the state the agent reported last time (its record)
//   2. a  <- epsilon-greedy in Q(s, .)          (answered in the previous call)
//   3. s', r <- this report (after the agent repeated a until the state changed)
//   4. Q(s, a) updated by equation (3)           (QTable::update)
//   5. the greedy policy follows from Q           (QTable::greedy)
// Evaluation episodes (mode EVAL) are answered greedily and change nothing learned.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "server/agent_record.h"
#include "server/curriculum.h"
#include "server/episode_record.h"
#include "server/exploration.h"
#include "server/q_table.h"
#include "common/start_sampler.h"
#include "common/state_layout.h"
#include "server/store.h"

namespace vbrl {

struct LearnerConfig {
  double alpha = 0.25;  // learning rate of equation (3); the paper leaves it open
  double gamma = 0.8;   // discount, the paper's value
  // Watkins' Q(lambda): 0 is the paper's one-step Q-learning. With lambda > 0 each TD error
  // also credits the episode's earlier steps by (gamma lambda)^k, until an exploratory
  // action cuts the trace.
  double lambda = 0.0;
  // SARSA(lambda) instead of Watkins' Q(lambda): the target is r + gamma Q(s', a') with a' the
  // action actually answered in s', and exploratory steps do not cut the trace.
  bool sarsa = false;
  // Visit-count learning rate: alpha_n(s,a) = max(alpha_floor, alpha / (1 + n(s,a) / alpha_visits))
  // after n earlier updates of (s, a). 0 keeps alpha constant, as in equation (3). With it
  // the table settles to an average over all experience, so what was learned on easy
  // missions is not worn away by the harder ones that follow.
  double alpha_visits = 0.0;
  double alpha_floor = 0.02;
  // Probability that a learning mission is drawn at a random earlier curriculum stage
  // instead of the current one, so easy skills keep being practised (0: the paper's LEM).
  double replay = 0.0;
  // Chatter rule, in evaluation (greedy) episodes: after s1 -a-> s2 -b-> s1, two actions
  // that undo each other across a state boundary, a is not answered again at once in s1; the
  // best other action is. Learning episodes are not affected (applied there too, it learned
  // worse tables in our trials: README, "The experiment as built").
  bool chatter_rule = false;
  // Loop rule, in evaluation episodes: an action already answered k times in the same state
  // within the episode is ranked by loop_decay^k Q(s, a), so a greedy policy caught in a loop
  // of several states (truncated at 60 s otherwise) tries its next-best actions. 1 = off.
  double loop_decay = 1.0;
  std::uint64_t seed = 1;
  // The states the agents report in (the table has one row per state); agents must
  // discretise with the same layout, reports in another are rejected.
  StateLayout states = StateLayout::paper();
  ExplorationConfig exploration;
  CurriculumConfig curriculum;
};
nlohmann::json to_json(const LearnerConfig& c);

// One StateReport, decoded from the wire (see idl/vbrl.idl).
struct StateMsg {
  std::string agent_id;
  std::uint32_t episode = 0;
  std::uint32_t seq = 0;
  long long state = 0;
  double reward = 0;
  bool terminated = false;
  bool truncated = false;
  bool capped = false;
  std::uint32_t primitives = 0;
  int mode = 0;  // 0 learn, 1 eval
  std::uint32_t layout = StateLayout::paper().code();  // StateLayout::code() the agent discretised in
};

struct Answer {
  std::optional<int> action;  // send this action (absent: nothing to send)
  std::string rejected;       // why the message was rejected, empty if accepted
};

struct MissionAnswer {
  int stage;
  double difficulty;
  StartConfig start;
};

class Learner {
 public:
  explicit Learner(const LearnerConfig& config);

  Answer on_state(const StateMsg& msg);
  std::optional<MissionAnswer> on_mission_request(const std::string& agent_id, std::uint32_t episode, std::string* why);

  // Greedy action for qctl/eval: deterministic, ties broken by a fixed per-state rule;
  // `excluded` (-1: none) is left out.
  int greedy_deterministic(int state, int excluded = -1) const;
  double epsilon() const;
  const QTable& table() const { return table_; }
  const Curriculum& curriculum() const { return curriculum_; }
  const LearnerConfig& config() const { return config_; }
  // The loop rule's decay (config.loop_decay); it acts on evaluation episodes only, so one
  // learned table can be evaluated with and without it.
  void set_loop_decay(double decay) { config_.loop_decay = decay; }

  // Replaces the table (qctl load); refuses a table with a non-finite value, or one of
  // another state layout (std::runtime_error naming both layouts).
  void replace_table(const QValues& q);
  void replace_table(const Checkpoint& c);
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& c);  // throws std::runtime_error on a bad document

  std::vector<EpisodeRecord> drain_finished();  // episodes ended since the last drain
  nlohmann::json status() const;
  void set_wall_clock(double seconds_since_store_created) { wall_s_ = seconds_since_store_created; }
  double wall_offset() const { return wall_offset_s_; }
  std::uint64_t learn_episodes() const { return learn_episodes_; }
  std::uint64_t learn_goals() const { return learn_goals_; }
  std::uint64_t eval_episodes() const { return eval_episodes_; }
  std::uint64_t eval_goals() const { return eval_goals_; }
  std::uint64_t updates() const { return updates_; }
  std::uint64_t rejected_total() const;
  // Counts a report the server refused before it reached on_state (qctl status: rejected).
  void note_rejected(const std::string& why) { ++rejected_[why]; }
  std::size_t agent_count() const { return agents_.size(); }
  // An agent's record (nullptr: none), and its replacement: a replay resumes an evaluation
  // episode where it was (trainer/policy_search.cpp).
  const AgentRecord* agent_record(const std::string& id) const;
  void restore_agent_record(const std::string& id, const AgentRecord& rec) { agents_[id] = rec; }

 private:
  std::string validate(const StateMsg& m) const;
  void require_layout(const StateLayout& stored) const;
  Answer reject(const std::string& why);
  Answer begin_episode(AgentRecord& rec, const StateMsg& m);
  Answer act(AgentRecord& rec, int state, int excluded = -1);
  // Equation (3) for the step (state, action) that report m ends; next_action >= 0: SARSA's
  // bootstrap Q(s', a') instead of max Q(s', .).
  void learn(AgentRecord& rec, int state, int action, const StateMsg& m, int next_action);
  // The action for report m (the deadlock and chatter rules apply).
  Answer answer(AgentRecord& rec, const StateMsg& m);
  void finish(AgentRecord& rec, const StateMsg& m);
  int choose_action(AgentRecord& rec, int state, int excluded);
  int loop_ranked(AgentRecord& rec, int state, int excluded) const;
  void credit_trace(AgentRecord& rec, int state, int action, double td_error);
  double learning_rate(int state, int action) const;
  int mission_stage();

  LearnerConfig config_;
  QTable table_;
  Eigen::Matrix<std::uint32_t, Eigen::Dynamic, kNumActions, Eigen::RowMajor> visits_;  // updates of each (s, a)
  Curriculum curriculum_;
  std::mt19937_64 explore_rng_;
  std::mt19937_64 mission_rng_;
  std::unordered_map<std::string, AgentRecord> agents_;
  std::vector<EpisodeRecord> finished_;
  std::map<std::string, std::uint64_t> rejected_;  // reason -> count
  std::uint64_t learn_episodes_ = 0, learn_goals_ = 0;
  std::uint64_t eval_episodes_ = 0, eval_goals_ = 0;
  std::uint64_t updates_ = 0, duplicates_ = 0, abandoned_ = 0;
  double wall_s_ = 0;         // seconds since the store was created, set by the server
  double wall_offset_s_ = 0;  // wall_s at the last restore
};

}  // namespace vbrl
