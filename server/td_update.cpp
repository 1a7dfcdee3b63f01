// td_update.cpp: equation (3), the traces, the learning rate and the bound (td_update.h).
#include "server/td_update.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace vbrl {
namespace {

// Equation (3)'s new Q(s,a) for step t; *td_error gets r + gamma max Q(s') - Q(s,a) before it.
double updated_value(const QTable& q, const Transition& t, double alpha, double gamma, double* td_error) {
  assert(q.valid_state(t.state) && valid_action_index(t.action));
  assert(t.terminal || q.valid_state(t.next_state));
  const double bootstrap = t.terminal              ? 0.0
                           : t.next_action >= 0    ? q.value(t.next_state, t.next_action)
                                                   : q.max_value(t.next_state);
  const double old = q.value(t.state, t.action);
  *td_error = t.reward + gamma * bootstrap - old;
  // Q(s,a) <- (1 - alpha) Q(s,a) + alpha (r + gamma max_a' Q(s',a'))
  // (SARSA: Q(s',a') of the next action a' taken, in place of the max)
  return (1.0 - alpha) * old + alpha * (t.reward + gamma * bootstrap);
}

}  // namespace

double q_update(QTable& q, const Transition& t, double alpha, double gamma) {
  double td_error = 0.0;
  q.set(t.state, t.action, updated_value(q, t, alpha, gamma, &td_error));
  return td_error;
}

double q_bound(double gamma) {
  assert(gamma >= 0.0 && gamma < 1.0);
  return 1.0 / (1.0 - gamma);
}

bool within_q_bound(const QValues& q, double gamma) {
  return q.allFinite() && q.cwiseAbs().maxCoeff() <= q_bound(gamma);
}

TdUpdate::TdUpdate(const LearnerConfig& config, int states)
    : alpha_(config.alpha),
      gamma_(config.gamma),
      lambda_(config.lambda),
      alpha_visits_(config.alpha_visits),
      alpha_floor_(config.alpha_floor),
      sarsa_(config.sarsa),
      bound_(q_bound(config.gamma)) {
  visits_.setZero(states, kNumActions);
}

// Every value the step changes is computed first (equation 3 for (s, a), then the trace's
// credit to earlier pairs, which are other pairs than (s, a)), and written only when all of
// them stay within the bound: a refused step leaves the table, the trace and the counts as
// they were.
bool TdUpdate::learn(QTable& q, Trace& trace, const Transition& t) {
  staged_.clear();
  double td_error = 0.0;
  staged_.push_back({t.state, t.action, updated_value(q, t, learning_rate(t.state, t.action), gamma_, &td_error)});
  if (lambda_ > 0.0) stage_trace_credit(q, trace, t.state, t.action, td_error);
  const bool within = std::all_of(staged_.begin(), staged_.end(), [&](const Change& c) { return std::abs(c.value) <= bound_; });
  if (!within) return false;
  for (const Change& c : staged_) q.set(c.state, c.action, c.value);
  ++visits_(t.state, t.action);
  if (lambda_ > 0.0) update_trace(trace, t.state, t.action);
  return true;
}

void TdUpdate::after_answer(Trace& trace, bool explored) const {
  if (explored && !sarsa_) trace.clear();
}

// alpha_n(s,a) = max(alpha_floor, alpha / (1 + n(s,a) / alpha_visits)); alpha when alpha_visits is 0.
double TdUpdate::learning_rate(int state, int action) const {
  if (alpha_visits_ <= 0.0) return alpha_;
  return std::max(alpha_floor_, alpha_ / (1.0 + visits_(state, action) / alpha_visits_));
}

// Replacing traces: the pair just updated had eligibility 1 (that is equation 3 itself);
// every earlier pair of the episode gets
//     Q(s,a) <- Q(s,a) + alpha_n(s,a) delta e(s,a)
// at its own learning rate, and its e decays by gamma lambda per step. Entries below 1e-3
// are dropped. The trace starts empty each episode and, for Watkins' Q(lambda), a non-greedy
// step (exploration, or the deadlock rule's best other action) empties it (after_answer):
// credit through such a step would bootstrap a pair from values it never reached, and that
// diverged. SARSA(lambda) keeps it: its targets are the values of the actions actually taken,
// exploratory ones included.
void TdUpdate::stage_trace_credit(const QTable& q, const Trace& trace, int state, int action, double td_error) {
  for (const TraceEntry& e : trace) {
    if (e.state == state && e.action == action) continue;  // replaced: equation (3) updated it
    staged_.push_back({e.state, e.action, q.value(e.state, e.action) + learning_rate(e.state, e.action) * td_error * e.eligibility});
  }
}

void TdUpdate::update_trace(Trace& trace, int state, int action) const {
  std::erase_if(trace, [&](const TraceEntry& e) { return e.state == state && e.action == action; });
  const double decay = gamma_ * lambda_;
  for (TraceEntry& e : trace) e.eligibility *= decay;
  std::erase_if(trace, [](const TraceEntry& e) { return e.eligibility < 1e-3; });
  trace.push_back({state, action, decay});
}

}  // namespace vbrl
