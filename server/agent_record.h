// agent_record.h: what the server remembers about one agent between two of its messages:
// the step in flight (last state and action, for the next update of equation 3), the
// mission of its current episode and that episode's running totals. Owned by the Learner.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace vbrl {

struct MissionGrant {
  std::uint32_t episode = 0;  // agent episode the mission was granted for
  int stage = 0;              // curriculum stage it was drawn at
  double difficulty = 0;      // SPEC difficulty d of that stage
};

// An earlier step of the episode still owed credit by Watkins' Q(lambda).
struct TraceEntry {
  int state;
  int action;
  double eligibility;  // (gamma lambda)^k for a step k actions ago
};

struct AgentRecord {
  std::uint32_t episode = 0;        // episode of the last accepted report
  std::uint32_t seq = 0;            // seq of the last accepted report
  bool eval = false;                // mode of the current episode
  bool in_episode = false;          // an episode is open (started, not yet ended)
  std::optional<int> last_state;    // s of the step in flight
  std::optional<int> last_action;   // a answered for it (resent on a duplicate report)
  std::optional<int> prev_state;    // the step before it (the chatter rule's s1 -a-> s2 -b-> s1)
  std::optional<int> prev_action;
  std::optional<MissionGrant> mission;  // the latest mission granted to this agent
  int episode_stage = -1;           // stage credited with this episode's result, -1 none
  double episode_difficulty = -1;   // d of this episode's start, -1 unknown
  std::uint32_t actions = 0;        // actions answered in this episode
  std::uint32_t primitives = 0;     // primitives the agent reported in this episode
  bool explored = false;            // last_action was an exploratory (non-greedy) choice
  std::vector<TraceEntry> trace;    // earlier steps owed credit (lambda > 0 only)
  // Times each (state * 9 + action) was answered in this evaluation episode (loop rule only);
  // at most one entry per table cell, whatever the episode's length.
  std::unordered_map<int, int> answered;
};

}  // namespace vbrl
