// td_update.h: how one experienced step changes Q: equation (3) of the paper (one-step
// Q-learning), its SARSA form, the eligibility traces of Watkins' Q(lambda) and SARSA(lambda),
// and the visit-count learning rate. Owned by the Learner; each agent's trace lives in its
// record (agent_record.h), the visit counts here (checkpointed with the table).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "server/learner_config.h"
#include "server/q_table.h"

namespace vbrl {

struct Transition {
  int state;        // s, a row of the table
  int action;       // a, 0..8
  double reward;    // r, finite
  int next_state;   // s', a row (ignored when terminal)
  bool terminal;    // the episode ended in s': no bootstrap from Q(s', .)
  int next_action = -1;  // SARSA: bootstrap from Q(s', a') for this a'; -1: max_a' Q(s', a')
};

// Equation (3): Q(s,a) <- (1 - alpha) Q(s,a) + alpha (r + gamma max_a' Q(s',a')).
// At a terminal s' the bootstrap term is 0 (no return follows the end of an episode).
// Returns the TD error r + gamma max Q(s') - Q(s,a) before the update.
double q_update(QTable& q, const Transition& t, double alpha, double gamma);

// The bound every Q value keeps: with rewards r in [0, 1], gamma < 1 and |Q| <= B everywhere,
// equation (3) gives |(1 - alpha) Q + alpha (r + gamma Q')| <= (1 - alpha) B + alpha (1 + gamma B),
// which is B exactly when B = 1 / (1 - gamma). The server refuses a loaded table outside it,
// and an update that would leave it (only a table from outside, or the traces' credit, could).
double q_bound(double gamma);
bool within_q_bound(const QValues& q, double gamma);

// An earlier step of the episode still owed credit by the trace.
struct TraceEntry {
  int state;
  int action;
  double eligibility;  // (gamma lambda)^k for a step k actions ago
};
using Trace = std::vector<TraceEntry>;

// Update counts n(s, a), the visit-count learning rate's n.
using VisitCounts = Eigen::Matrix<std::uint32_t, Eigen::Dynamic, kNumActions, Eigen::RowMajor>;

class TdUpdate {
 public:
  TdUpdate(const LearnerConfig& config, int states);

  // SARSA bootstraps from the next answered action: its update waits for that answer.
  bool on_policy() const { return sarsa_; }
  // Equation (3) for step t, then the trace's credit (lambda > 0); counts the visit. Changes
  // nothing and returns false when a changed value would leave q_bound(gamma).
  bool learn(QTable& q, Trace& trace, const Transition& t);
  // After an answer: a non-greedy one ends Watkins' credit chain (SARSA keeps it).
  void after_answer(Trace& trace, bool explored) const;

  const VisitCounts& visits() const { return visits_; }
  void restore_visits(const VisitCounts& visits) { visits_ = visits; }

 private:
  // One Q value a step changes, and its new value; applied only when all are within the bound.
  struct Change {
    int state, action;
    double value;
  };
  double learning_rate(int state, int action) const;
  void stage_trace_credit(const QTable& q, const Trace& trace, int state, int action, double td_error);
  void update_trace(Trace& trace, int state, int action) const;

  double alpha_, gamma_, lambda_;
  double alpha_visits_, alpha_floor_;
  bool sarsa_;
  double bound_;  // q_bound(gamma)
  VisitCounts visits_;  // updates of each (s, a)
  std::vector<Change> staged_;  // the changes of the step being learned (kept to reuse its memory)
};

}  // namespace vbrl
