// agent_record.h: what the server remembers about one agent between two of its messages:
// the step in flight (last state and action, for the next update of equation 3), the
// mission of its current episode and that episode's running totals. Kept by AgentRecords
// (agent_records.h) for the Learner; the policy search copies records to resume an episode.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "server/state_report.h"
#include "server/td_update.h"

namespace vbrl {

struct MissionGrant {
  std::uint32_t episode = 0;  // agent episode the mission was granted for
  int stage = 0;              // curriculum stage it was drawn at
  double difficulty = 0;      // start difficulty d of that stage (docs/EVALUATION.md)
};

// How often each action was answered in each state during one episode (the loop rule's k),
// as (state * 9 + action, count) pairs sorted by cell: one entry per cell answered, and a copy
// is a single block (the policy search copies records at every state an episode first sees).
class AnswerCounts {
 public:
  void clear() { cells_.clear(); }
  // k[a] = times action a was answered in `state`, for a in 0..actions-1.
  void counts(int state, int actions, int* k) const {
    std::fill(k, k + actions, 0);
    auto it = std::lower_bound(cells_.begin(), cells_.end(), std::pair{state * actions, 0});
    for (; it != cells_.end() && it->first < (state + 1) * actions; ++it) k[it->first - state * actions] = it->second;
  }
  void add(int cell) {
    const auto it = std::lower_bound(cells_.begin(), cells_.end(), std::pair{cell, 0});
    if (it != cells_.end() && it->first == cell) ++it->second;
    else cells_.insert(it, {cell, 1});
  }

 private:
  std::vector<std::pair<int, int>> cells_;
};

struct AgentRecord {
  std::uint32_t episode = 0;        // episode of the last accepted report
  std::uint32_t seq = 0;            // seq of the last accepted report
  bool eval = false;                // mode of the current episode
  bool in_episode = false;          // an episode is open (started, not yet ended)
  BodyKind body = BodyKind::kSim;           // the robot the agent said it drives, at the episode's start
  std::optional<int> last_state;    // s of the step in flight
  std::optional<int> last_action;   // a answered for it (resent on a duplicate report)
  std::optional<int> prev_state;    // the step before it (the chatter rule's s1 -a-> s2 -b-> s1)
  std::optional<int> prev_action;
  std::optional<MissionGrant> mission;  // the latest mission granted to this agent
  int episode_stage = -1;           // stage credited with this episode's result, -1 none
  double episode_difficulty = -1;   // d of this episode's start, -1 unknown
  std::uint32_t actions = 0;        // actions answered in this episode
  std::uint32_t primitives = 0;     // primitives the agent reported in this episode
  Trace trace;                      // earlier steps owed credit (lambda > 0 only)
  // Times each (state * 9 + action) was answered in this evaluation episode (loop rule only);
  // at most one entry per table cell, whatever the episode's length.
  AnswerCounts answered;
};

}  // namespace vbrl
