// q_table.cpp: equation (3), greedy selection with random tie-breaking, table hash.
#include "server/q_table.h"

#include <cassert>
#include <cstring>
#include <limits>

namespace vbrl {

double QTable::update(const Transition& t, double alpha, double gamma) {
  assert(valid_state(t.state) && valid_action_index(t.action));
  assert(t.terminal || valid_state(t.next_state));
  const double bootstrap = t.terminal              ? 0.0
                           : t.next_action >= 0    ? values_(t.next_state, t.next_action)
                                                   : max_value(t.next_state);
  double& q = values_(t.state, t.action);
  const double td_error = t.reward + gamma * bootstrap - q;
  // Q(s,a) <- (1 - alpha) Q(s,a) + alpha (r + gamma max_a' Q(s',a'))
  // (SARSA: Q(s',a') of the next action a' taken, in place of the max)
  q = (1.0 - alpha) * q + alpha * (t.reward + gamma * bootstrap);
  return td_error;
}

int QTable::best_actions(int state, int excluded, int (&ties)[kNumActions]) const {
  assert(valid_state(state));
  double best = -std::numeric_limits<double>::infinity();
  int n = 0;
  for (int a = 0; a < kNumActions; ++a) {
    if (a == excluded) continue;
    const double q = values_(state, a);
    if (q > best) {
      best = q;
      n = 0;
    }
    if (q == best) ties[n++] = a;
  }
  if (n == 0) {  // every value NaN: never written by the learner, but never an empty choice
    for (int a = 0; a < kNumActions; ++a)
      if (a != excluded) ties[n++] = a;
  }
  return n;
}

int QTable::greedy(int state, std::mt19937_64& rng, int excluded) const {
  int ties[kNumActions];
  const int n = best_actions(state, excluded, ties);
  if (n == 1) return ties[0];
  return ties[std::uniform_int_distribution<int>(0, n - 1)(rng)];
}

std::uint64_t QTable::hash() const {
  std::uint64_t h = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values_.data());
  for (std::size_t i = 0; i < sizeof(double) * values_.size(); ++i) {
    h = (h ^ bytes[i]) * 1099511628211ull;
  }
  return h;
}

}  // namespace vbrl
