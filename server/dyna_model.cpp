// dyna_model.cpp: the remembered outcomes and their planning backups (see the header).
#include "server/dyna_model.h"

#include <cmath>

namespace vbrl {

DynaModel::DynaModel(int states, double alpha, double gamma, std::uint64_t seed)
    : alpha_(alpha), gamma_(gamma), bound_(q_bound(gamma)), outcomes_(std::size_t(states) * kNumActions), rng_(seed) {}

void DynaModel::remember(const Transition& t) {
  if (!t.terminal && t.next_state == t.state) return;
  Outcome& o = outcomes_[index(t.state, t.action)];
  if (o.next_state < 0) visited_.push_back(index(t.state, t.action));
  o = {t.reward, t.terminal ? t.state : t.next_state, t.terminal};
}

int DynaModel::plan(QTable& q, int n) {
  if (visited_.empty()) return 0;
  std::uniform_int_distribution<std::size_t> pick(0, visited_.size() - 1);
  int applied = 0;
  for (int i = 0; i < n; ++i) {
    const int k = visited_[pick(rng_)];
    const Outcome& o = outcomes_[k];
    const int s = k / kNumActions, a = k % kNumActions;
    const double bootstrap = o.terminal ? 0.0 : q.max_value(o.next_state);
    const double value = (1.0 - alpha_) * q.value(s, a) + alpha_ * (o.reward + gamma_ * bootstrap);
    if (!std::isfinite(value) || std::abs(value) > bound_) continue;
    q.set(s, a, value);
    ++applied;
  }
  return applied;
}

}  // namespace vbrl
