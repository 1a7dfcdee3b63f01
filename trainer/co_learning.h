// co_learning.h: issue 29 item 5, the shooter and the goalkeeper learning against each other in
// one process (no DDS). Both are the server's Learner, each with its own table: the shooter's
// agent link on its simulated robot (in_process_agent.h), the keeper's KeeperPlayer
// (keeper_learning.h) driving the keeper's robot on the shooter's field, both stepping
// primitive by primitive on one world, each deciding at its own moments.
//
// Before co-learning the shooter has learned alone (in_process_learning.h, usually with LEM's
// keeper axis, opponent_curriculum.h); the keeper starts from its empty table. Then one
// episode is one shooter episode, and a scheme says who learns in it:
//   simultaneous  both learn every episode (each explores by its own epsilon);
//   alternating   blocks of `block` episodes, the keeper's turn first (it starts from
//                 nothing): in its turn it learns against the shooter's greedy policy, frozen;
//                 in the shooter's turn the shooter learns against the keeper's greedy
//                 policy, frozen; and so on;
//   frozen        the keeper learns, the shooter never does (learn_keeper's setting: the
//                 baseline the other two are measured against).
// A learning shooter's episode starts from its own curriculum's mission and meets the
// learning keeper, or with probability `replay` a scripted level drawn uniformly from
// `replay_levels` (none, still, 0.25, ...), as LEM replays easy missions, so what it learned
// against the scripts is kept. A frozen shooter's episode is greedy (its evaluation rules)
// from a start of d drawn uniformly in [0, 1], as learn_keeper's.
//
// The curve: every `curve_every` episodes a row with both roles' success over those
// episodes (the shooter's goals, the keeper's saves = episodes without a goal; exploration
// included, replays against scripts not counted) and a greedy match of both at d = 1 from
// `curve_starts` seeded starts (the evaluation's starts, spec_evaluation.h). Single-threaded
// and seeded: a run is a function of its options (tests/test_co_learning.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot_agent/sim/keeper_script.h"
#include "server/learner.h"
#include "trainer/keeper_learning.h"

namespace vbrl {

enum class CoLearningScheme { kSimultaneous, kAlternating, kFrozen };
const char* scheme_name(CoLearningScheme s);
// "simultaneous", "alternating", "frozen"; nullopt otherwise.
std::optional<CoLearningScheme> parse_scheme(const std::string& name);

struct CoLearningConfig {
  // Simultaneous is the preset: against the same solo shooter it kept the shooter's scores
  // against no keeper and the scripts and gained most against the learned keeper, while the
  // keeper saved as much as under the others (docs/DESIGN.md, "Co-learning"); alternating
  // lost the shooter's d = 1 scoring.
  CoLearningScheme scheme = CoLearningScheme::kSimultaneous;
  long long episodes = 20000;  // co-learning episodes (shooter episodes, every kind)
  long long block = 2500;      // alternating: episodes per turn
  std::uint64_t seed = 1;      // frozen shooter's starts, replay draws, noise seeds
  double replay = 0.25;        // a learning shooter's share of episodes against a scripted level
  std::vector<std::optional<KeeperLevel>> replay_levels = {std::nullopt, KeeperLevel{0.0}, KeeperLevel{0.25},
                                                           KeeperLevel{0.5}, KeeperLevel{1.0}};
  KeeperBodyConfig body;
  int repeat_cap = 30;          // primitives, both robots
  long long curve_every = 1000; // episodes per curve row
  int curve_starts = 100;       // greedy match starts at d = 1 per row (0: none)
  std::uint64_t curve_seed = 2026;
};

// One row of the co-learning curve.
struct CoLearningRow {
  long long episodes = 0;          // co-learning episodes finished
  bool shooter_learned = false;    // whether the shooter learned in any of the row's episodes
  bool keeper_learned = false;
  long long counted = 0;           // the row's episodes against the learning keeper
  double shooter_success = 0;      // their goals / counted
  double keeper_saves = 0;         // 1 - shooter_success
  double greedy_goals_d1 = -1;     // both greedy at d = 1: goals / curve_starts (-1: not measured)
};

// Who learns in co-learning episode n (from 0) under `config`'s scheme.
struct Turn {
  bool shooter = false, keeper = false;
};
Turn turn_of(const CoLearningConfig& config, long long n);

// Runs the co-learning; returns the curve.
std::vector<CoLearningRow> co_learn(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const CoLearningConfig& config);

// The curve as CSV: a header, then one line per row.
std::string curve_csv(const std::vector<CoLearningRow>& rows);

}  // namespace vbrl
