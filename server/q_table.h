// q_table.h: the action-value function Q(s, a) over the states of a layout (the paper's 319,
// or a richer one, state_layout.h) x 9 actions, and
// the one-step Q-learning update of equation (3). Owned by the server's Learner; the store
// persists it, qctl reads it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "common/action_space.h"
#include "common/state_space.h"

namespace vbrl {

// Row s holds Q(s, .) for the 9 actions (row-major so a state's values are contiguous); one
// row per state index of the layout.
using QValues = Eigen::Matrix<double, Eigen::Dynamic, kNumActions, Eigen::RowMajor>;

struct Transition {
  int state;        // s, a row of the table
  int action;       // a, 0..8
  double reward;    // r, finite
  int next_state;   // s', a row (ignored when terminal)
  bool terminal;    // the episode ended in s': no bootstrap from Q(s', .)
  int next_action = -1;  // SARSA: bootstrap from Q(s', a') for this a'; -1: max_a' Q(s', a')
};

class QTable {
 public:
  explicit QTable(int states = kNumStates) { values_.setZero(states, kNumActions); }  // the paper: "usually 0"
  explicit QTable(const QValues& values) : values_(values) {}

  // Equation (3): Q(s,a) <- (1 - alpha) Q(s,a) + alpha (r + gamma max_a' Q(s',a')).
  // At a terminal s' the bootstrap term is 0 (no return follows the end of an episode).
  // Returns the TD error r + gamma max Q(s') - Q(s,a) before the update.
  double update(const Transition& t, double alpha, double gamma);

  // The actions of highest value in `state`, leaving out `excluded` (-1: none); returns
  // how many were written to ties (at least 1).
  int best_actions(int state, int excluded, int (&ties)[kNumActions]) const;
  // Greedy action; ties broken uniformly at random with rng so an all-zero row is not
  // always "FF" (an untrained table would otherwise drive every robot straight ahead).
  int greedy(int state, std::mt19937_64& rng, int excluded = -1) const;
  // Eligibility-trace credit for an earlier pair (Watkins' Q(lambda)):
  // Q(s,a) <- Q(s,a) + alpha * td_error * eligibility.
  void credit(int state, int action, double alpha_td_eligibility) { values_(state, action) += alpha_td_eligibility; }
  double max_value(int state) const { return values_.row(state).maxCoeff(); }
  double value(int state, int action) const { return values_(state, action); }

  const QValues& values() const { return values_; }
  int states() const { return int(values_.rows()); }
  bool valid_state(long long s) const { return s >= 0 && s < values_.rows(); }
  void replace(const QValues& values) { values_ = values; }

  // FNV-1a over the raw bytes of every value: equal hashes mean bit-identical tables.
  std::uint64_t hash() const;

 private:
  QValues values_;
};

}  // namespace vbrl
