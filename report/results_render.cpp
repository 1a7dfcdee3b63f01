// results_render.cpp: RESULTS.md's header, summary, method and targets table, and sections 1
// to 6 (the paper's experiments and the presets side by side).
#include "report/results_render.h"

#include <cmath>
#include <sstream>

#include "report/results_figures.h"
#include "report/results_stats.h"
#include "report/trace_csv.h"

namespace vbrl::report {

namespace {

constexpr Figure kPct = Figure::Percent;
constexpr Figure kSec = Figure::Seconds;

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

std::string pct(double ratio) { return format_value(ratio, kPct); }

std::string utc(std::time_t t, const char* format) {
  char text[64];
  std::strftime(text, sizeof text, format, std::gmtime(&t));
  return text;
}

std::string final_row(const RunDirectory& run, const Series& s) {
  const std::size_t last = s.runs.begin()->second.size() - 1;
  std::vector<std::string> parts;
  for (const std::string& d : run.list("D_LIST")) parts.push_back("d = " + d + " " + format_spread(over_seeds(s, last, d), kPct));
  return joined(parts, ", ");
}

// The searched tables' figure of section 12 for a preset, over the seeds.
std::vector<InProcess> searched_runs(const RunDirectory& run, const std::string& preset) {
  return runs_of(run, "exp12", preset, run.list("SEEDS10"));
}

std::vector<double> total_s(const std::vector<InProcess>& runs) {
  std::vector<double> t = field(runs, "train_s"), s = field(runs, "search_s", "search");
  for (std::size_t i = 0; i < t.size(); ++i) t[i] += s[i];
  return t;
}

// Section 4's track table at the noise level whose misdetection at d = 0 is nearest 15%.
std::pair<std::string, nlohmann::json> track_at_15(const RunDirectory& run) {
  std::pair<std::string, nlohmann::json> best;
  double best_error = 2;
  for (const std::string& p : run.list("NOISE_LEVELS")) {
    const nlohmann::json j = run.json("exp4/" + run.setting("exp4_track") + "-noise" + p + "-d0.json");
    const double error = std::abs(j.at("misdetection_ratio").get<double>() - 0.15);
    if (error < best_error) best = {p, j}, best_error = error;
  }
  return best;
}

// Section 13's row of a start table: "d = 0 a -> b, ..." over SEEDS13.
std::string orbit_row(const RunDirectory& run, const std::string& start, const std::string& before_key) {
  const std::vector<InProcess> runs = runs_of(run, "exp13", start, run.list("SEEDS13"));
  std::vector<std::string> parts;
  for (const std::string& d : run.list("D_LIST"))
    parts.push_back("d = " + d + " " + format_spread(at_d(runs, before_key, d), kPct) + " -> " + format_spread(at_d(runs, "success", d), kPct));
  return joined(parts, ", ");
}

// Section 11's views in reproduce.sh's order: camera layouts, geometry sectors, tracker sectors.
std::vector<std::pair<std::string, std::string>> expert_views(const RunDirectory& run) {
  std::vector<std::pair<std::string, std::string>> views;
  for (const std::string& l : run.list("EXPERT_LAYOUTS")) views.push_back({"camera", l});
  for (const std::string& k : run.list("EXPERT_SECTORS")) views.push_back({"geometry", k});
  for (const std::string& k : run.list("EXPERT_TRACKER_SECTORS")) views.push_back({"tracker", k});
  return views;
}

void summary_expert(const RunDirectory& run, std::ostream& o) {
  const std::vector<std::string> ds = run.list("D_LIST");
  std::vector<double> camera_d1;
  std::vector<std::string> polar[2];
  const auto views = expert_views(run);
  for (const auto& [kind, arg] : views) {
    const nlohmann::json j = run.json("exp11/" + kind + "-" + arg + ".json");
    if (kind == "camera") camera_d1.push_back(j.at("success").at("1").get<double>());
    else polar[kind == "tracker"].push_back(arg + " sectors " + pct(j.at("per_primitive_success").at("1").get<double>()));
  }
  const auto& [kind, arg] = views.front();
  o << "- What a table can hold (section 11): a true-geometry expert scores "
    << per_d_text(run.json("exp11/" + kind + "-" + arg + ".json"), "expert_success", ds) << "\n  at d = " << joined(ds, ", ")
    << "; copied into tables of camera states it scores " << format_spread(camera_d1, kPct) << " at d = 1\n  (mean (min-max) over the layouts "
    << run.setting("EXPERT_LAYOUTS") << "); into tables of true full-circle geometry,\n  " << joined(polar[0], ", ")
    << "; into the same bins of the robot's own dead-reckoned memory,\n  " << joined(polar[1], ", ") << ".\n";
}

// ---- header, summary, method ----------------------------------------------------------------

void header(const RunDirectory& run, std::time_t written_at, std::ostream& o) {
  const std::string command = run.setting("command");
  const long started = run.integer("started");
  o << "# vbrl results: a reproduction of Asada et al.'s experiments\n\n"
    << "Written by `" << command << "` on " << utc(written_at, "%Y-%m-%d %H:%M UTC") << ", commit " << run.setting("commit")
    << ", in " << (long(written_at) - started) << " s (build " << (run.integer("built") - started) << " s) on\n"
    << run.setting("cores") << " cores (" << run.setting("cpu") << "). Every number below was measured by\n"
    << "that run; `" << command << "` makes it again (a full run replaces `docs/RESULTS.md` and `docs/figures/`;\n"
    << "`--quick`, fewer seeds, episodes and starts, writes into its run directory). Raw data (stores, traces, JSON lines, CSVs, logs): `" << run.root() << "/`; this file\n"
    << "was computed from them by `build/bin/results_report render` (report/results_report.cpp).\n\n";
  if (const std::string reused = run.setting("REUSED"); !reused.empty()) {
    o << "Sections 10 to 14 (in one process, no DDS) are copied from the earlier run `" << reused << "` (`VBRL_REPRO_REUSE`):\n"
      << "the code they run has not changed since, bit for bit (tests/test_determinism.cpp's pinned tables are the same);\n"
      << "their wall times are that run's.\n";
    const std::string ran = run.setting("REUSE_RAN");
    if (!ran.empty()) o << "What that run lacked was run here, at this commit: `" << ran << "`.\n";
    o << "\n";
  }
}

void summary(const RunDirectory& run, const std::vector<Series>& series, std::ostream& o) {
  const std::vector<std::string> ds = run.list("D_LIST"), seeds = run.list("SEEDS"), noise = run.list("NOISE_LEVELS");
  o << "## Summary (numbers from the sections below)\n\n"
    << "- Final greedy success after " << run.list("CHECKPOINTS").back() << " learning episodes, mean (min-max) over seeds "
    << joined(seeds, " ") << ":\n";
  for (const Series& s : series) o << "  " << s.name << ": " << final_row(run, s) << ".\n";
  o << "- " << series.front().name << " reaches 80% greedy success at d = 0 after: " << first_reach(series.front(), seeds, 0.8) << "\n";
  for (const Series& s : series)
    if (s.preset == series.front().preset && s.curriculum == "uniform") o << "  (uniform starts: " << first_reach(s, seeds, 0.8) << ").\n";
  o << "- Discount factor: see section 2 for whether gamma 0.999 scores fewer goals than 0.6 and 0.8.\n";
  const nlohmann::json lo = run.json("exp4/noise" + noise.front() + "-d0.json"), hi = run.json("exp4/noise" + noise.back() + "-d0.json");
  o << "- Noisy vision: misdetection ratio at d = 0 from " << percent2(lo.at("misdetection_ratio").get<double>()) << " (P = "
    << noise.front() << ") to " << percent2(hi.at("misdetection_ratio").get<double>()) << " (P = " << noise.back()
    << "); greedy success at d = 0 from " << pct(lo.at("success_rate").get<double>()) << " to "
    << pct(hi.at("success_rate").get<double>()) << ".\n";
  const std::string track = run.setting("exp4_track");
  if (!track.empty()) {
    const auto [p, j] = track_at_15(run);
    o << "  " << track << "'s table at d = 0: " << pct(j.at("success_rate").get<double>()) << " at P = " << p << " ("
      << percent2(j.at("misdetection_ratio").get<double>()) << " misdetection, its level nearest 15%).\n";
  }
  std::vector<double> episodes, times;
  long reached = 0;
  const std::vector<SpeedRun> speed = exp5_runs(run);
  for (const SpeedRun& r : speed) {
    if (!r.reached) continue;
    ++reached;
    episodes.push_back(double(r.episodes));
    times.push_back(r.train_s);
  }
  o << "- Learning speed (default configuration): 80% at d = 0 in " << reached << " of " << speed.size() << " seeds, after "
    << format_spread(episodes, Figure::Count) << " learning episodes and " << format_spread(times, kSec)
    << " s of training (mean (min-max) over the seeds that reached it).\n";
  const Aligned a = aligned_split(runs_of(run, "exp10", "beyond", run.list("SEEDS10")), run.integer("STARTS10"));
  o << "- Where d = 1 fails (section 10, beyond, 319 states, " << run.setting("EPISODES10") << " episodes in one process): "
    << format_spread(a.share, kPct) << " of the\n  d = 1 episodes saw an aligned view (ball and goal in view, the ball in the goal's position bin); "
    << format_spread(a.after, kPct) << "\n  of those scored, " << format_spread(a.without, kPct) << " of the rest.\n";
  summary_expert(run, o);
  o << "- The policy search (section 12, in one process, seeds `" << run.setting("SEEDS10") << "`), learned -> searched, mean (min-max):\n";
  for (const std::string& ps : run.list("EXP10_PRESETS")) {
    const std::vector<InProcess> runs = searched_runs(run, preset_of(ps));
    std::vector<std::string> parts;
    for (const std::string& d : ds)
      parts.push_back("d = " + d + " " + format_spread(at_d(runs, "learned_success", d), kPct) + " -> " +
                      format_spread(at_d(runs, "success", d), kPct));
    o << "  " << preset_of(ps) << ": " << joined(parts, ", ") << "; training " << format_spread(total_s(runs), kSec) << " s in all.\n";
  }
  o << "  Through qserver (section 7, seed " << seeds.front() << "), d = 1 after " << run.list("BUDGET_CHECKPOINTS").back()
    << " episodes, learned -> searched:\n  ";
  std::vector<std::string> parts;
  const std::vector<Evaluation> rows = exp7_rows(run);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    if (rows[i + 1].label != rows[i].label + " + search") continue;
    parts.push_back(rows[i].label + " " + pct(rows[i].success.at("1")) + " -> " + pct(rows[i + 1].success.at("1")) + " (" +
                    fixed(rows[i + 1].train_s, 0) + " s of training)");
  }
  o << joined(parts, "; ") << ".\n";
  o << "- What a table of camera states can hold (section 13, `" << run.setting("ORBIT_LAYOUT") << "`, seeds `"
    << run.setting("SEEDS13") << "`), before -> after the search:\n  a hand-written orbit table: " << orbit_row(run, "orbit", "hand_success")
    << "; the layout learned by Watkins' Q(lambda) (beyond's learning): " << orbit_row(run, "learned", "learned_success") << ".\n\n";
}

void method(const RunDirectory& run, const std::vector<Series>& series, std::ostream& o) {
  o << "## How it was measured\n\n"
    << "- Mode: **" << run.setting("mode") << "**. Seeds (qserver `--seed`): " << run.setting("SEEDS") << ". Learning with "
    << run.setting("ROBOTS") << " simulated robots in one\n  `sim_agent` process (experiment 7: " << run.setting("BUDGET_ROBOTS")
    << ", as the main job), geometric vision, one `qserver` at a time\n  on a loopback-only DDS domain (" << run.setting("domain_base") << "..).\n"
    << "- Success rate: the protocol of docs/EVALUATION.md, greedy (`sim_agent --eval`), starts drawn with `--seed " << run.setting("EVAL_SEED") << "` at\n"
    << "  `--difficulty` d, goals / episodes. " << run.setting("EVAL_N") << " starts per d at intermediate checkpoints, "
    << run.setting("FINAL_EVAL_N") << " at the last checkpoint\n  of experiment 1 and for the final numbers of experiment 5, unless a table says otherwise.\n"
    << "- Wall time: training only (the learning `sim_agent` runs), evaluation excluded; the server keeps\n"
    << "  running (and learning) between chunks. Measured on a machine shared with other jobs, so take\n  times as indicative.\n";
  o << "- Presets compared (`qserver --preset`): " << run.setting("PRESETS") << "; uniform-start curves for: " << run.setting("UNIFORM_PRESETS") << ".\n";
  o << "- Server configuration of each experiment-1 series, as qserver logged it at start-up (seed " << run.list("SEEDS").front() << "):\n\n";
  for (const Series& s : series)
    o << "  - " << s.name << ": `" << run.logged_config("exp1/" + s.preset + "-" + s.curriculum + "-s" + run.list("SEEDS").front() + "/qserver.log") << "`\n";
  o << "\n";
}

// Met by every seed, by the mean only, or not.
std::string status(const std::vector<double>& values, double target) {
  const Spread s = *spread_of(values);
  if (s.min >= target) return "met";
  return s.mean >= target ? "met on average" : "not met";
}

// Issue 3's targets for the two tracks, each judged on section 12 (over seeds, learning and
// search in one process), with section 7's single run through qserver beside it.
void targets(const RunDirectory& run, std::ostream& o) {
  const std::string seeds = run.setting("SEEDS10");
  const std::vector<InProcess> beyond = searched_runs(run, "beyond"), rich = searched_runs(run, "rich");
  std::map<std::string, Evaluation> qserver;
  for (const Evaluation& e : exp7_rows(run)) qserver[e.label] = e;
  auto row = [&](const std::string& target, const std::string& preset, const std::vector<InProcess>& runs, const std::string& d, double bound) {
    const std::vector<double> v = at_d(runs, "success", d);
    o << "| " << target << " | " << status(v, bound) << " | section 12: " << format_spread(v, kPct) << " over seeds `" << seeds << "`";
    const auto it = qserver.find(preset + " + search");
    if (it != qserver.end()) o << "; section 7 (one run through qserver): " << pct(it->second.success.at(d));
    o << " |\n";
  };
  o << "## Where issue 3's targets for the two tracks stand\n\n"
    << "Issue 3 set targets for two presets beyond the paper's, each within 2 minutes of training wall time on\n"
    << "this 2-core machine (learning and the policy search together). Each is judged on section 12's searched tables\n"
    << "(over seeds; *met*: every seed, *met on average*: the mean only), with section 7's single run beside it.\n\n"
    << "| target | status | evidence |\n|---|---|---|\n";
  row("`beyond` (319 states): 95% at d = 0", "beyond", beyond, "0", 0.95);
  row("`beyond`: 70% at d = 0.3", "beyond", beyond, "0.3", 0.70);
  row("`beyond`: 30% at d = 1", "beyond", beyond, "1", 0.30);
  const std::string track = run.setting("exp4_track");
  if (!track.empty()) {
    const auto [p, j] = track_at_15(run);
    const double rate = j.at("success_rate").get<double>();
    o << "| `" << track << "`: 80% at d = 0 at about 15% misdetection | " << (rate >= 0.8 ? "met" : "not met") << " | section 4: "
      << pct(rate) << " at P = " << p << " (" << percent2(j.at("misdetection_ratio").get<double>()) << " misdetection) |\n";
  }
  row("`rich` (richer states): 70% at d = 1", "rich", rich, "1", 0.70);
  for (const auto& [name, runs] : {std::pair{"beyond", &beyond}, std::pair{"rich", &rich}}) {
    const std::vector<double> t = total_s(*runs);
    o << "| `" << name << "`: within 2 minutes of training | " << (spread_of(t)->max <= 120 ? "met" : spread_of(t)->mean <= 120 ? "met on average" : "not met")
      << " | section 12: " << format_spread(t, kSec) << " s, learning and search |\n";
  }
  o << "\n";
}

// ---- sections 1 to 6 ---------------------------------------------------------------------------

void section1(const RunDirectory& run, const std::vector<Series>& series, std::ostream& o) {
  const std::string checkpoints = run.setting("CHECKPOINTS");
  const std::vector<std::string> seeds = run.list("SEEDS");
  o << "## 1. Learning from easy missions against uniform random starts\n\n"
    << "Greedy success after " << checkpoints << " learning episodes (evaluated at each of d = " << joined(run.list("D_LIST"), ", ") << ").\n"
    << "Line: mean over seeds " << run.setting("SEEDS") << "; band: min-max over them; dashed: 50% and 80%.\n\n"
    << "![greedy success against learning episodes](figures/exp1_success_vs_episodes.png)\n\n"
    << "![greedy success against training wall time](figures/exp1_success_vs_walltime.png)\n\n"
    << "Learning episodes until the greedy success at d = 0 first reaches a threshold (first checkpoint at\n"
    << "or above it; checkpoints at " << checkpoints << " episodes):\n\n| series | 50% at d = 0 | 80% at d = 0 |\n|---|---|---|\n";
  for (const Series& s : series) o << "| " << s.name << " | " << first_reach(s, seeds, 0.5) << " | " << first_reach(s, seeds, 0.8) << " |\n";
  o << "\nGreedy success at every checkpoint, mean (min-max) over the seeds:\n\n"
    << "| series | episodes | training s | d = 0 | d = 0.3 | d = 0.6 | d = 1 |\n|---|---:|---:|---:|---:|---:|---:|\n";
  for (const Series& s : series) {
    const std::vector<Checkpoint>& first = s.runs.begin()->second;
    for (std::size_t i = 0; i < first.size(); ++i) {
      o << "| " << s.name << " | " << first[i].episodes << " | " << format_spread(over_seeds(s, i, ""), kSec) << " |";
      for (const std::string& d : run.list("D_LIST")) o << " " << format_spread(over_seeds(s, i, d), kPct) << " |";
      o << "\n";
    }
  }
  o << "\n";
}

void section2(const RunDirectory& run, std::ostream& o) {
  const std::string episodes = run.setting("GAMMA_EPISODES");
  const auto runs = exp2_runs(run);
  o << "## 2. Discount factor (paper Fig. 4)\n\n"
    << "Accumulated goals in the learning episodes (the store's episode log, learning rows), configuration\n"
    << run.list("PRESETS").front() << " (LEM) with `--gamma` set; " << episodes << " learning episodes per run, seeds " << run.setting("SEEDS") << ".\n\n"
    << "![accumulated goals against learning episodes for three discount factors](figures/exp2_goals_vs_gamma.png)\n\n"
    << "| gamma | goals in " << episodes << " learning episodes, mean (min-max) | per seed | training s, mean |\n|---|---:|---|---:|\n";
  std::map<std::string, double> mean;
  double max_0999 = -1, min_others = -1;
  for (const std::string& gamma : run.list("GAMMAS")) {
    std::vector<double> goals, times;
    std::vector<std::string> per_seed;
    for (const GammaRun& r : runs.at(gamma)) {
      goals.push_back(r.goals);
      times.push_back(r.train_s);
      per_seed.push_back(r.seed + ": " + fixed(r.goals, 0));
      if (gamma == "0.999") max_0999 = std::max(max_0999, r.goals);
      else min_others = min_others < 0 ? r.goals : std::min(min_others, r.goals);
    }
    mean[gamma] = spread_of(goals)->mean;
    o << "| " << gamma << " | " << format_spread(goals, Figure::Count) << " | " << joined(per_seed, ", ") << " | "
      << fixed(spread_of(times)->mean, 1) << " |\n";
  }
  const bool holds = mean["0.999"] < mean["0.6"] && mean["0.999"] < mean["0.8"];
  o << "\nThe paper's ordering (0.999 scores fewer than 0.6 and 0.8) "
    << (holds ? "**holds**: gamma 0.999 scored fewer goals on average than both 0.6 and 0.8"
              : "**does not hold**: gamma 0.999 did not score fewer goals on average than both 0.6 and 0.8")
    << " (" << fixed(mean["0.999"], 0) << " against\n" << fixed(mean["0.6"], 0) << " and " << fixed(mean["0.8"], 0) << " goals), "
    << (max_0999 < min_others ? std::string("and every 0.999 seed scored fewer than every 0.6 and 0.8 seed")
                              : "but the seed ranges overlap (best 0.999 seed " + fixed(max_0999, 0) + " goals, worst 0.6/0.8 seed " +
                                    fixed(min_others, 0) + ")")
    << ".\n\n";
}

void section3(const RunDirectory& run, std::ostream& o) {
  const std::string d = run.setting("BEHAVIOUR_D"), n = run.setting("BEHAVIOUR_N");
  const bool common = !run.text("exp3/common.txt").empty() && run.text("exp3/common.txt") != "\n";
  o << "## 3. Behaviours (paper Fig. 5)\n\n"
    << "Greedy episodes of the policies of experiment 2 (seed " << run.list("SEEDS").front() << ", after " << run.setting("GAMMA_EPISODES")
    << " LEM episodes), from\n" << n << " seeded starts at d = " << d << " traced with `sim_agent --eval --trace`. Shown: "
    << (common ? "the same starts for both discount factors, chosen as the first starts both policies score from with the ball out of "
                 "view in the first frame (finding, then dribbling and shooting)"
               : "for each policy, its first episodes that start with the ball out of view and end in a goal (then other goals, then "
                 "any; no start was scored by both)")
    << ".\nRobot path dark blue while the ball is in view and orange while it is lost; grey outlines every 0.5 s.\n\n";
  for (const std::string gamma : {"0.999", "0.6"}) {
    const Behaviour b = exp3_behaviour(run, gamma);
    o << "- gamma " << gamma << ": greedy success at d = " << d << " over the " << n << " traced starts " << pct(b.success)
      << "; episodes drawn: " << b.drawn << "; " << b.lost_ball_goals << " goals from a lost-ball start, mean length of the goal episodes "
      << (b.mean_goal_s < 0 ? std::string("n/a") : fixed(b.mean_goal_s, 1) + " s") << ".\n";
  }
  o << "\n![paths, gamma 0.999](figures/exp3_paths_gamma0.999.png)\n\n![paths, gamma 0.6](figures/exp3_paths_gamma0.6.png)\n\n";
}

void section4(const RunDirectory& run, std::ostream& o) {
  const std::vector<std::string> noise = run.list("NOISE_LEVELS");
  const std::string n = run.setting("NOISE_N"), n03 = run.setting("NOISE_N_D03"), seed = run.list("SEEDS").front();
  const std::string last = run.list("CHECKPOINTS").back();
  auto cells = [&](const std::string& file) {
    const nlohmann::json j = run.json(file);
    return percent2(j.at("misdetection_ratio").get<double>()) + " | " + pct(j.at("success_rate").get<double>());
  };
  o << "## 4. Noisy vision (paper Table 1)\n\n"
    << "The policy of experiment 1 (" << run.list("PRESETS").front() << " LEM, seed " << seed << ", " << last << " episodes, trained without noise and with\n"
    << "geometric vision), evaluated greedily in render mode (`--vision render --noise P`: the camera image is\n"
    << "drawn and segmented). Misdetection ratio: frames whose state differs from the noise-free geometric\n"
    << "state, over all frames of the evaluation (sim_agent's `misdetection_ratio`).\n\n"
    << "| noise P | misdetection ratio, d = 0 | greedy success, d = 0 (" << n << " starts) | misdetection ratio, d = 0.3 | greedy success, d = 0.3 ("
    << n03 << " starts) |\n|---:|---:|---:|---:|---:|\n";
  for (const std::string& p : noise)
    o << "| " << p << " | " << cells("exp4/noise" + p + "-d0.json") << " | " << cells("exp4/noise" + p + "-d0.3.json") << " |\n";
  o << "\n";
  const std::string track = run.setting("exp4_track");
  if (!track.empty()) {
    o << "The `" << track << "` preset's table of experiment 1 (seed " << seed << ", " << last << " episodes), the track whose\n"
      << "target is 80% at d = 0 at about 15% misdetection, through the same noise levels (its own rules in evaluation):\n\n"
      << "| noise P | misdetection ratio, d = 0 | greedy success, d = 0 (" << n << " starts) |\n|---:|---:|---:|\n";
    for (const std::string& p : noise) o << "| " << p << " | " << cells("exp4/" + track + "-noise" + p + "-d0.json") << " |\n";
    o << "\n";
  }
  if (run.exists("exp4/noise0-d0.json")) {
    o << "At P = 0 the render pipeline's state differs from the geometric one in "
      << percent2(run.json("exp4/noise0-d0.json").at("misdetection_ratio").get<double>()) << " of the frames at d = 0 and "
      << percent2(run.json("exp4/noise0-d0.3.json").at("misdetection_ratio").get<double>())
      << " at d = 0.3 (docs/EVALUATION.md asks for agreement in at least 99% of frames).\n";
    for (const std::string d : {"0", "0.3"}) o << disagreement(run.path("exp4/noise0-d" + std::string(d) + "-trace.csv"), d);
    o << "\n";
  }
  std::string p = run.text("exp4/table1-noise.txt");
  while (!p.empty() && p.back() == '\n') p.pop_back();
  const std::string starts = run.setting("TABLE1_STARTS");
  o << "One successful episode at P = " << p << " (the level whose measured ratio at d = 0 is nearest the paper's\n"
    << "15%), from " << starts << " traced starts at d = 0. Row t: the state the camera gave after primitive t and the\n"
    << "motor command (L, R) of primitive t + 1; state step counts changes of the seen state; * marks a\n"
    << "sub-state that differs from the noise-free one, errors counts them.\n\n";
  const std::string table = run.text("exp4/table1.md");
  if (table.empty()) {
    std::string why = run.text("exp4/table1.err");
    while (!why.empty() && why.back() == '\n') why.pop_back();
    o << "(no successful episode among the " << starts << " traced starts: " << why << ")\n";
  } else {
    o << table;
  }
  o << "\n";
}

void section5(const RunDirectory& run, std::ostream& o) {
  const std::vector<SpeedRun> runs = exp5_runs(run);
  o << "## 5. Learning speed (default configuration)\n\n"
    << "`qserver` with its defaults (no `--preset`), " << run.setting("ROBOTS") << " robots; greedy success at d = 0 (" << run.setting("EVAL_N")
    << " starts) after every\n" << run.setting("SPEED_CHUNK") << " learning episodes, stopping at the first evaluation at or above 80% (at most "
    << run.setting("SPEED_MAX") << "\nepisodes); then the same policy at d = 0.3, 0.6 and 1 (" << run.setting("FINAL_EVAL_N")
    << " starts each; the d = 0 column is the\nstopping evaluation). Configuration as logged: `"
    << run.logged_config("exp5/s" + runs.front().seed + "/qserver.log") << "`\n\n"
    << "| seed | 80% at d = 0 reached | learning episodes | training wall time, s | d = 0 | d = 0.3 | d = 0.6 | d = 1 |\n"
    << "|---|---|---:|---:|---:|---:|---:|---:|\n";
  std::vector<double> episodes, times;
  std::map<std::string, std::vector<double>> success;
  long reached = 0;
  for (const SpeedRun& r : runs) {
    o << "| " << r.seed << " | " << (r.reached ? "yes" : "no") << " | " << r.episodes << " | " << fixed(r.train_s, 1) << " |";
    for (const std::string& d : run.list("D_LIST")) {
      o << " " << pct(r.success.at(d)) << " |";
      success[d].push_back(r.success.at(d));
    }
    o << "\n";
    reached += r.reached;
    episodes.push_back(double(r.episodes));
    times.push_back(r.train_s);
  }
  o << "| mean (min-max) | " << reached << " of " << runs.size() << " | " << format_spread(episodes, Figure::Count) << " | "
    << format_spread(times, kSec) << " |";
  for (const std::string& d : run.list("D_LIST")) o << " " << format_spread(success[d], kPct) << " |";
  o << "\n\n";
}

void section6(const RunDirectory& run, const std::vector<Series>& series, std::ostream& o) {
  o << "## 6. Presets side by side\n\n";
  o << "Final greedy success after " << run.list("CHECKPOINTS").back() << " learning episodes (experiment 1), mean (min-max) over seeds "
    << run.setting("SEEDS") << ":\n\n| series | d = 0 | d = 0.3 | d = 0.6 | d = 1 | training wall time, s |\n|---|---:|---:|---:|---:|---:|\n";
  for (const Series& s : series) {
    const std::size_t last = s.runs.begin()->second.size() - 1;
    o << "| " << s.name << " |";
    for (const std::string& d : run.list("D_LIST")) o << " " << format_spread(over_seeds(s, last, d), kPct) << " |";
    o << " " << format_spread(over_seeds(s, last, ""), kSec) << " |\n";
  }
  o << "\n";
}

}  // namespace

std::string render_paper_sections(const RunDirectory& run) {
  const std::vector<Series> series = exp1_series(run);
  std::ostringstream o;
  section1(run, series, o);
  section2(run, o);
  section3(run, o);
  section4(run, o);
  section5(run, o);
  section6(run, series, o);
  return o.str();
}

std::string render_results(const RunDirectory& run, std::time_t written_at) {
  const std::vector<Series> series = exp1_series(run);
  if (series.empty()) throw InputError(run.path("exp1") + ": no series");
  std::ostringstream o;
  header(run, written_at, o);
  summary(run, series, o);
  method(run, series, o);
  targets(run, o);
  o << render_paper_sections(run) << render_track_sections(run) << render_keeper_section(run);
  return o.str();
}

}  // namespace vbrl::report
