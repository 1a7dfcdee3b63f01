// results_figures.h: the figures of each RESULTS.md section, computed from the raw files of a
// reproduce.sh run directory (results_run.h). The file layout each reader expects is the one
// deploy/reproduce.sh documents above each experiment. Success rates are ratios (0..1), times
// seconds of wall time; a d is named as in the manifest's D_LIST ("0", "0.3", "0.6", "1").
#pragma once

#include <map>
#include <string>
#include <vector>

#include "report/results_run.h"

namespace vbrl::report {

using PerD = std::map<std::string, double>;  // d name -> success rate

// ---- section 1 (and 6): greedy success against learning, one series per preset and curriculum
struct Checkpoint {
  long episodes = 0;
  double train_s = 0;  // training wall time up to here (sum of the learning sim_agent runs)
  PerD success;
};
struct Series {
  std::string preset, curriculum;  // curriculum "lem" or "uniform"
  std::string name;                // "paper LEM", "paper uniform starts", "beyond"
  std::map<std::string, std::vector<Checkpoint>> runs;  // seed -> checkpoints in order
};
std::vector<Series> exp1_series(const RunDirectory& run);
// Per seed and for the mean curve, the first checkpoint with success at d = 0 >= threshold:
// "mean curve: 250 episodes; seed 1: 250, seed 2: not reached".
std::string first_reach(const Series& s, const std::vector<std::string>& seeds, double threshold);
// One figure at checkpoint index i (from 0) over the seeds: success at d, or train_s for d "".
std::vector<double> over_seeds(const Series& s, std::size_t i, const std::string& d);
// The plot CSV of section 1 (x,series,seed,y,panel), x learning episodes or training seconds.
std::string exp1_curve_csv(const RunDirectory& run, bool wall_time);

// ---- section 2: accumulated goals per discount factor
struct GammaRun {
  std::string seed;
  double goals = 0;
  double train_s = 0;
};
std::map<std::string, std::vector<GammaRun>> exp2_runs(const RunDirectory& run);  // gamma -> seeds

// ---- section 3: the traced greedy episodes
struct Behaviour {
  double success = 0;
  std::string drawn;         // the episode ids drawn, "27 32 35"
  long lost_ball_goals = 0;  // goals from a start with the ball out of view
  double mean_goal_s = -1;   // mean simulated length of the goal episodes, -1 for none
};
Behaviour exp3_behaviour(const RunDirectory& run, const std::string& gamma);
// The ids both policies scored from a lost-ball start, at most count of them, ascending, as
// "4,7,43"; from two `draw_paths --list` CSV files.
std::string common_goal_episodes(const std::string& list_a, const std::string& list_b, std::size_t count);

// ---- section 4: where render and geometric states disagree in a P = 0 trace
std::string disagreement(const std::string& trace, const std::string& d);

// ---- section 5: learning speed
struct SpeedRun {
  std::string seed;
  bool reached = false;  // the last d = 0 evaluation was at or above 80%
  long episodes = 0;
  double train_s = 0;
  PerD success;  // d = 0: the stopping evaluation
};
std::vector<SpeedRun> exp5_runs(const RunDirectory& run);

// ---- sections 7 to 9: tables trained through qserver, one seed
struct Evaluation {
  std::string label;  // a preset, a layout, or rules
  long episodes = 0;
  long states = 0;    // table rows (section 8)
  double train_s = 0;
  PerD success;
  std::string outcomes_d1;  // "ball out / robot out / 60 s" counts of the d = 1 evaluation
};
// sim_agent JSON lines PREFIX-dD.json at every d.
Evaluation evaluate_files(const RunDirectory& run, const std::string& prefix);
std::vector<Evaluation> exp7_rows(const RunDirectory& run);
std::vector<Evaluation> exp8_rows(const RunDirectory& run);
std::vector<Evaluation> exp9_rows(const RunDirectory& run);

// ---- sections 10, 12, 13: in-process runs over seeds, one JSON object per run
struct InProcess {
  std::string seed;
  nlohmann::json json;
};
// "beyond:paper" -> "beyond"; the states after the colon.
std::string preset_of(const std::string& preset_states);
std::string states_of(const std::string& preset_states);
std::vector<InProcess> runs_of(const RunDirectory& run, const std::string& folder, const std::string& name,
                               const std::vector<std::string>& seeds);
// An object's value at d in each run: runs[i].json[key][d].
std::vector<double> at_d(const std::vector<InProcess>& runs, const std::string& key, const std::string& d);
// A number of each run: runs[i].json[key], or runs[i].json[object][key].
std::vector<double> field(const std::vector<InProcess>& runs, const std::string& key, const std::string& object = "");
// Section 10's split of the d = 1 evaluation by whether an episode saw an aligned view, per seed:
// the share that did, the success of those, the success of the rest.
struct Aligned {
  std::vector<double> share, after, without;
};
Aligned aligned_split(const std::vector<InProcess>& runs, long starts);

// ---- section 11: "a / b / c / d" of an object's value per d in one JSON, "-" where absent
std::string per_d_text(const nlohmann::json& json, const std::string& key, const std::vector<std::string>& ds);

}  // namespace vbrl::report
