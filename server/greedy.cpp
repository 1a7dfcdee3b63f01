// greedy.cpp: the best actions of a row and the per-state rotation among them (greedy.h).
#include "server/greedy.h"

#include <limits>

namespace vbrl {

int best_actions(const double* values, int excluded, int (&ties)[kNumActions]) {
  double best = -std::numeric_limits<double>::infinity();
  int n = 0;
  for (int a = 0; a < kNumActions; ++a) {
    if (a == excluded) continue;
    const double q = values[a];
    if (q > best) {
      best = q;
      n = 0;
    }
    if (q == best) ties[n++] = a;
  }
  if (n == 0) {
    for (int a = 0; a < kNumActions; ++a)
      if (a != excluded) ties[n++] = a;
  }
  return n;
}

int greedy_action(const double* values, int state, int excluded) {
  int ties[kNumActions];
  const int n = best_actions(values, excluded, ties);
  return ties[(state * 7) % n];
}

}  // namespace vbrl
