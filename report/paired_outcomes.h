// paired_outcomes.h: one table played on the same starts by two paths, compared start by start
// (deploy/path_eval.sh): robot_emulator's ground truth (--log, ground_truth_log.h: each
// episode's last outcome other than "running") against sim_agent's trace (--trace,
// trace_csv.h: a goal is the ball ended past the goal line between the posts, the
// simulator's own rule), episode k of the one the start k - 1 of the other (the trace counts
// run_episode from 0). A success rate of 200 episodes moves by several points between two
// paths when only their timing differs, so the comparison that tells a path's bias from that
// is the paired one: the starts only one path scored, and McNemar's exact test on them.
#pragma once

#include <map>
#include <string>

namespace vbrl::report {

// The episodes robot_emulator --log FILE ended, by episode number (from 1): true for a goal.
// An episode still running at the file's end is left out. Throws InputError (trace_csv.h).
std::map<long, bool> read_emulator_outcomes(const std::string& path);

struct PairedOutcomes {
  int both = 0;         // starts both paths scored
  int only_first = 0;   // scored by the first path alone
  int only_second = 0;  // scored by the second alone
  int neither = 0;
  int starts() const { return both + only_first + only_second + neither; }
  // McNemar's exact two-sided p: the chance, were either path as likely to be the one that
  // scored a discordant start, of a split at least this uneven (binomial(n, 1/2), n the
  // discordant starts; 1 when there are none).
  double mcnemar_p() const;
};

// The starts both maps hold, paired by key.
PairedOutcomes pair_outcomes(const std::map<long, bool>& first, const std::map<long, bool>& second);

}  // namespace vbrl::report
