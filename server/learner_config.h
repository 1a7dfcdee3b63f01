// learner_config.h: every setting of the server's learning, one documented struct whose
// defaults are the paper's protocol (the "paper" preset, preset.h). Read by the Learner and the
// parts it is made of (td_update.h, action_selection.h), set by qserver, learn_in_process and
// the search tools, stored with every run (to_json).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "common/state_layout.h"
#include "server/curriculum.h"
#include "server/exploration.h"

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
  // worse tables: docs/DESIGN.md, "The action rules").
  bool chatter_rule = false;
  // Loop rule, in evaluation episodes: an action already answered k times in the same state
  // within the episode is ranked by loop_decay^k Q(s, a), so a greedy policy caught in a loop
  // of several states (truncated at 60 s otherwise) tries its next-best actions. 1 = off.
  double loop_decay = 1.0;
  // Optimistic initial values: every Q(s, a) starts at this before any learning (0: the
  // paper's "usually 0"), so an action not yet tried in a state looks better than the tried
  // ones that led nowhere and greedy answers try it. Within [0, 1 / (1 - gamma)].
  double initial_q = 0.0;
  // Reward of a step that ends the episode without a goal: the ball or the robot left the
  // field (a report terminated with reward 0). 0 is the paper's reward (1 for a goal, 0
  // otherwise), so leaving the field costs no more than the clock running out; below 0 it
  // does. Within [-1, 0].
  double out_reward = 0.0;
  std::uint64_t seed = 1;
  // The states the agents report in (the table has one row per state); agents must
  // discretise with the same layout, reports in another are rejected.
  StateLayout states = StateLayout::paper();
  ExplorationConfig exploration;
  CurriculumConfig curriculum;
};
nlohmann::json to_json(const LearnerConfig& c);

}  // namespace vbrl
