// exploration.h: epsilon-greedy exploration with a per-stage schedule, used by the Learner.
//
// With probability epsilon the server answers a uniformly random action, otherwise the
// greedy one (ties broken at random). Epsilon restarts at `start` whenever the curriculum
// enters a new stage (new, harder starts need fresh exploration) and decays exponentially
// with the learning episodes finished at that stage:
//     epsilon(n) = floor + (start - floor) * exp(-n / decay_episodes)
#pragma once

#include <cmath>

namespace vbrl {

struct ExplorationConfig {
  double start = 0.3;             // epsilon when a stage begins
  double floor = 0.05;            // epsilon never decays below this
  double decay_episodes = 400.0;  // e-folding length of the decay, learning episodes
};

inline double exploration_rate(const ExplorationConfig& c, long long episodes_at_stage) {
  return c.floor + (c.start - c.floor) * std::exp(-double(episodes_at_stage) / c.decay_episodes);
}

}  // namespace vbrl
