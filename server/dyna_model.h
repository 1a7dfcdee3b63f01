// dyna_model.h: Dyna-Q planning on the server (Sutton 1990): the agents' own experienced steps
// kept as a model, the last outcome of each (s, a), and replayed between real steps as
// one-step Q-learning backups (equation (3) on remembered transitions), so the credit of a
// goal spreads through the table without the robots driving every path again. Owned by the
// Learner; LearnerConfig::planning_steps backups follow each real update (0: off, the paper).
//
// The model is the learner's working memory, not the learned table: it is not checkpointed,
// so a restarted server plans again only from the steps it sees after the restart.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "server/q_table.h"
#include "server/td_update.h"

namespace vbrl {

class DynaModel {
 public:
  // states x kNumActions (s, a) pairs; planning backups use learning rate alpha and discount
  // gamma, and draw the pairs they replay from a generator seeded with seed.
  DynaModel(int states, double alpha, double gamma, std::uint64_t seed);

  // Remember step t as (s, a)'s outcome (the last one wins).
  void remember(const Transition& t);
  // n backups, each of a remembered (s, a) drawn uniformly: Q(s, a) <- (1 - alpha) Q(s, a) +
  // alpha (r + gamma max_a' Q(s', a')), 0 bootstrap at a terminal s'. A backup whose value
  // would leave q_bound(gamma) is skipped. Returns the backups applied.
  int plan(QTable& q, int n);

  std::size_t remembered() const { return visited_.size(); }

 private:
  struct Outcome {
    double reward = 0.0;
    int next_state = -1;  // -1: (s, a) not experienced yet
    bool terminal = false;
  };
  int index(int state, int action) const { return state * kNumActions + action; }

  double alpha_, gamma_, bound_;
  std::vector<Outcome> outcomes_;  // per (s, a), row-major
  std::vector<int> visited_;       // indices of the experienced pairs, each once
  std::mt19937_64 rng_;
};

}  // namespace vbrl
