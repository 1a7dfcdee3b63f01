// action_selection.h: which action the server answers in a state. Owned by the Learner.
//
// Learning episodes: epsilon-greedy (the schedule of exploration.h). With probability epsilon a
// uniformly random action; otherwise one of the table's best, the tie among them broken at
// random from the same exploration RNG. That random tie-break is part of exploration: an
// untrained row spreads its answers over all nine actions instead of driving every robot
// straight ahead, and the draws it takes are part of what a seed learns (changing it changes
// the learned tables).
// Evaluation episodes: the one greedy rule (greedy.h), deterministic, with the evaluation rules
// below. Both modes apply the deadlock rule.
//   Deadlock rule: an action that ran into the repetition cap without changing the state is
//     not answered again at once (stop-stop, or a spin that finds nothing, would repeat
//     forever under a greedy policy); the best other action is.
//   Chatter rule (LearnerConfig::chatter_rule, evaluation only): back in s1 after
//     s1 -a-> s2 -b-> s1, a is not answered; the best other action is.
//   Loop rule (LearnerConfig::loop_decay < 1, evaluation only): action a answered k times in
//     s this episode scores loop_decay^k Q(s, a); the best score wins, ties by the greedy rule.
#pragma once

#include <random>

#include "server/agent_record.h"
#include "server/learner_config.h"
#include "server/q_table.h"
#include "server/state_report.h"

namespace vbrl {

class ActionSelection {
 public:
  explicit ActionSelection(const LearnerConfig& config) : chatter_rule_(config.chatter_rule), loop_decay_(config.loop_decay), rng_(config.seed) {}

  struct Choice {
    int action;
    bool explored;  // not one of the table's best in the state (Watkins' trace is cut)
  };
  // The action to answer in `state` for the agent's episode (rec.eval picks the mode), leaving
  // out `excluded` (-1: none); epsilon is the exploration rate of learning episodes.
  Choice choose(const QTable& q, AgentRecord& rec, int state, int excluded, double epsilon);
  // The action the deadlock or chatter rule leaves out after report m ends rec's step (-1: none).
  int excluded_after(const AgentRecord& rec, const StateMsg& m) const;

  void set_loop_decay(double decay) { loop_decay_ = decay; }
  // The exploration RNG, checkpointed with the table so a resumed server draws on.
  std::mt19937_64& rng() { return rng_; }
  const std::mt19937_64& rng() const { return rng_; }

 private:
  Choice epsilon_greedy(const QTable& q, int state, int excluded, double epsilon);
  int loop_ranked(const QTable& q, AgentRecord& rec, int state, int excluded) const;

  bool chatter_rule_;
  double loop_decay_;
  std::mt19937_64 rng_;  // exploration: epsilon draws, random actions, learning's tie-breaks
};

}  // namespace vbrl
