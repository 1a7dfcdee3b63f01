// outcome_tally.h: how an agent process's episodes ended, counted once for every agent loop
// that sums its episodes up: sim_agent's fleet (sim_fleet.h) and real_agent's loop
// (real_loop.h). Every episode that ends is counted exactly once, by its outcome
// (common/outcome.h); an episode the agent itself cut short (the server's answer was unusable,
// the run's or the episode's time ran out, the robot was placed again mid-episode) is
// truncated and also counted in `cut`, so a real robot's truncations split into the referee's
// "time up" and the agent's cuts. The --json summaries take their counts from here.
#pragma once

#include <nlohmann/json.hpp>

#include "common/outcome.h"

namespace vbrl {

struct OutcomeTally {
  long long episodes = 0;   // every episode that ended, whichever way
  long long goals = 0;      // reward 1
  long long ball_out = 0;
  long long robot_out = 0;
  long long truncated = 0;  // ended without a goal or an out: the time ran out, or cut
  long long cut = 0;        // of the truncated, those the agent cut short

  // One episode ended with `outcome` (the world's or the referee's word); kRunning is a
  // programmer error.
  void add(Outcome outcome);
  // One episode the agent cut short: truncated, and counted in cut.
  void add_cut();

  // Goals per episode, 0 before the first episode ends.
  double success_rate() const { return episodes ? double(goals) / double(episodes) : 0.0; }
  // The truncations that were not the agent's cuts: a real robot's referee called "time up".
  long long time_up() const { return truncated - cut; }

  // The counts every summary shares: episodes, goals, ball_out, robot_out.
  nlohmann::json to_json() const;
};

}  // namespace vbrl
