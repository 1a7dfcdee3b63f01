// action_selection.cpp: epsilon-greedy, the deadlock, chatter and loop rules (action_selection.h).
#include "server/action_selection.h"

#include <cmath>
#include <limits>

#include "common/random_draws.h"
#include "server/greedy.h"

namespace vbrl {

ActionSelection::Choice ActionSelection::choose(const QTable& q, AgentRecord& rec, int state, int excluded, double epsilon) {
  if (!rec.eval) return epsilon_greedy(q, state, excluded, epsilon);
  if (loop_decay_ < 1.0) return {loop_ranked(q, rec, state, excluded), false};
  return {greedy_action(q.row(state), state, excluded), false};
}

int ActionSelection::excluded_after(const AgentRecord& rec, const StateMsg& m) const {
  const int state = int(m.state);
  const bool stalled = m.capped && state == *rec.last_state;
  if (stalled) return *rec.last_action;
  const bool chatter = chatter_rule_ && rec.eval && rec.prev_state && state == *rec.prev_state && state != *rec.last_state;
  return chatter ? *rec.prev_action : -1;
}

ActionSelection::Choice ActionSelection::epsilon_greedy(const QTable& q, int state, int excluded, double epsilon) {
  if (unit_draw(rng_) < epsilon) {
    const int a = index_draw(rng_, kNumActions);
    return {a, q.value(state, a) != q.max_value(state)};
  }
  int ties[kNumActions];
  const int n = best_actions(q.row(state), excluded, ties);
  const int a = n == 1 ? ties[0] : ties[index_draw(rng_, n)];
  // The deadlock rule's "best other action" is greedy only if it ties with the best.
  return {a, excluded >= 0 && q.value(state, a) != q.max_value(state)};
}

// score(a) = loop_decay^k(s, a) Q(s, a), k = times a was answered in s in this episode (a
// negative value is divided by the factor, so it grows more negative); an excluded or
// non-finite value scores -infinity.
int ActionSelection::loop_ranked(const QTable& q, AgentRecord& rec, int state, int excluded) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int answered[kNumActions];
  rec.answered.counts(state, kNumActions, answered);
  double score[kNumActions];
  for (int a = 0; a < kNumActions; ++a) {
    const double v = q.value(state, a);
    const double shrink = answered[a] == 0 ? 1.0 : std::pow(loop_decay_, double(answered[a]));  // pow(x, 0) is 1 exactly
    score[a] = a == excluded || !std::isfinite(v) ? -kInf : v >= 0.0 ? v * shrink : v / shrink;
  }
  const int a = greedy_action(score, state, excluded);
  rec.answered.add(state * kNumActions + a);
  return a;
}

}  // namespace vbrl
