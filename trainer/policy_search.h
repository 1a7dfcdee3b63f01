// policy_search.h: the second stage of the beyond-the-paper learning: a local search over the
// greedy policy of a learned Q table, by rollouts in the simulator, that keeps a change only
// when it scores more goals.
//
// Why: the camera state does not decide where the robot is (docs/EVALUATION.md section 5: "a memoryless
// image state cannot tell still circling behind the ball from ready to push"). Q-learning
// assumes it does, so in states far from the goal its values are tiny (gamma^k after k
// actions, about 1e-4) and flat, and their greedy actions are noise: traces showed robots
// reversing off the field before they ever reached the ball. A policy of such a table is
// better judged by what it scores than by what its values predict, so this stage measures
// that directly (direct policy search, as for memoryless policies of partly observed
// problems) and starts from what Q-learning found.
//
// The search, with N = `starts`:
//   1. draw training starts: N / 6 at d = 0, N / 3 at d = 0.3, N / 3 at d = 0.6 and N at
//      d = 1, by the start rule of docs/EVALUATION.md from a stream of their own (seed xor a constant), so they
//      are not the evaluation's starts (train.sh and learn_in_process evaluate from 2026);
//   2. play every start greedily, with the Learner's evaluation rules, and note which states
//      each episode visited, each with where it was first seen (robot and learner record);
//   3. `tries` times (or until the work budget is spent): take a state s visited by a random
//      failed episode and a random action a of lower value than s's best; make a the greedy
//      action, Q(s, a) <- max_b Q(s, b) + 1e-3 |max| + 1e-12 (the other values, and so the
//      rules' second choices, stay); replay the episodes that visited s (no other can change),
//      each resumed where it first saw s (before that it cannot change either); keep the
//      change if the goals over all starts rose, else restore Q(s, a).
// Replays that cannot change the decision are skipped (policy_search.cpp), so step 3 costs
// far less than playing every start again, and decides the same.
// The result is still a table of Q values (qctl, stores and real_agent read it unchanged);
// its greedy actions are no longer all argmaxes of Q-learning's estimates. Learning on after
// the search pulls the raised values back towards their estimates and may undo it.
// Deterministic for a given seed, whatever the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>

#include "server/learner.h"
#include "robot_agent/sim/sim_robot.h"
#include "trainer/worker_threads.h"

namespace vbrl {

struct PolicySearchResult;

struct PolicySearchConfig {
  int tries = 600;          // candidate changes, each replaying the episodes it can change
  int starts = 600;         // training starts at d = 1 (and N / 6, N / 3, N / 3 at d = 0, 0.3, 0.6)
  std::uint64_t seed = 1;   // training starts and candidate draws
  int threads = every_core();  // replays run on this many threads (worker_threads.h); no result depends on it
  // Work budget: no new try once the plays and replays have simulated this many primitives
  // (0: none). Deterministic, unlike a time limit; about 2 million a second on two threads here.
  std::int64_t max_primitives = 0;
  // false: every replay plays its episode again from the start. Slower; the reference that
  // resumed replays must agree with (tests/test_policy_search.cpp).
  bool resume = true;
  // Called after each try with the counts so far (q not filled in), e.g. for a progress line
  // (qrefine); it only observes, so the search is the same with or without it.
  std::function<void(const PolicySearchResult& so_far)> on_try;
};

struct PolicySearchResult {
  QValues q;                // the searched table
  int tries = 0;
  int accepted = 0;         // changes kept
  int starts = 0;           // training starts over all d
  int goals_before = 0;     // goals of the learned table on them
  int goals_after = 0;      // goals of the searched table on them
  std::int64_t primitives = 0;  // simulated by all plays and replays (1/30 s each)
  double seconds = 0;       // wall time of the search
};

// `rules` gives the evaluation rules (chatter, loop decay) and the state layout the episodes
// are played with; robot is the simulated robot (vision, cap). Throws std::invalid_argument
// for a table of another size, a non-finite value, or a config out of range.
PolicySearchResult search_policy(const LearnerConfig& rules, const SimRobotConfig& robot, const QValues& learned,
                                 const PolicySearchConfig& config);

// The counts of a search and its config, as qrefine and learn_in_process report them: tries,
// accepted, starts, goals_before, goals_after, search_s, seed, threads.
nlohmann::json to_json(const PolicySearchResult& result, const PolicySearchConfig& config);

}  // namespace vbrl
