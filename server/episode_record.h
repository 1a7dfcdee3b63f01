// episode_record.h: one finished episode as the server saw it, the row of the store's episode
// log. Filled by the server when an agent reports an episode's end; appended by Store, read
// back by learning_curve and the tests.
#pragma once

#include <cstdint>
#include <string>

namespace vbrl {

struct EpisodeRecord {
  std::string agent_id;
  std::uint32_t episode = 0;     // agent-local episode number
  bool eval = false;             // evaluation (greedy, no learning) or learning
  int stage = 0;                 // curriculum stage of the mission (learning), -1 for eval
  double difficulty = 0;         // start difficulty d (docs/EVALUATION.md), in [0, 1]
  bool goal = false;             // ended with the ball in the goal
  bool truncated = false;        // cut at 60 s simulated time
  std::uint32_t actions = 0;     // state changes (Q updates for learning episodes)
  std::uint32_t primitives = 0;  // action primitives executed (1/30 s each)
  double epsilon = 0;            // exploration rate in force at the end, in [0, 1]
  double wall_s = 0;             // seconds since the store was created (cumulative over restarts)

  bool operator==(const EpisodeRecord&) const = default;
};

}  // namespace vbrl
