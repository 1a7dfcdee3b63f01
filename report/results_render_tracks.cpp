// results_render_tracks.cpp: RESULTS.md sections 7 to 13, beyond the paper: the two tracks
// trained longer, state layouts, evaluation rules, seeds in one process, the expert copied,
// the policy search, and the hand-written orbit table.
#include <sstream>
#include <tuple>

#include "report/results_figures.h"
#include "report/results_render.h"
#include "report/results_stats.h"

namespace vbrl::report {

std::string search_options(const RunDirectory& run, const std::string& preset, const std::string& prefix) {
  if (preset == "rich") {
    const std::vector<std::string> r = run.list("RICH_SEARCH");  // tries, starts, work budget
    return prefix + "tries " + r.at(0) + " " + prefix + "starts " + r.at(1) + " " + prefix + "max-primitives " + r.at(2);
  }
  return prefix + "tries " + run.setting("SEARCH_TRIES") + " " + prefix + "starts " + run.setting("SEARCH_STARTS");
}

namespace {

constexpr Figure kPct = Figure::Percent;

std::string pct(double r) { return format_value(r, kPct); }

void success_cells(const RunDirectory& run, const PerD& s, std::ostream& o) {
  for (const std::string& d : run.list("D_LIST")) o << " " << pct(s.at(d)) << " |";
}

void section7(const RunDirectory& run, std::ostream& o) {
  const std::string seed = run.list("SEEDS").front();
  o << "## 7. Beyond the paper: the two tracks with a longer training budget\n\n"
    << "Presets " << run.setting("BUDGET_PRESETS") << ", seed " << seed << ", trained by " << run.setting("BUDGET_ROBOTS")
    << " robots in one `sim_agent` (as in the main job) to\n" << run.setting("BUDGET_CHECKPOINTS") << " learning episodes on one server each;\n"
    << "greedy success (" << run.setting("FINAL_EVAL_N") << " starts per d) after each. Targets: see \"Where issue 3's targets\" above.\n"
    << "The outcome columns count the d = 1 evaluation's episodes that ended with the\n"
    << "ball out, the robot out, or the 60 s limit. Rows \"+ search\": the last table after the policy search\n"
    << "(`qrefine " << search_options(run, "beyond", "--") << " --seed " << seed << "`; for rich `qrefine " << search_options(run, "rich", "--")
    << " --seed " << seed << "`; section 12), evaluated through a qserver resumed from the\n"
    << "searched store; their training time is the Q-learning's plus the search's.\n\n"
    << "| preset | learning episodes | training wall time, s | d = 0 | d = 0.3 | d = 0.6 | d = 1 | d = 1: ball out / robot out / 60 s |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const Evaluation& e : exp7_rows(run)) {
    o << "| " << e.label << " | " << e.episodes << " | " << fixed(e.train_s, 1) << " |";
    success_cells(run, e.success, o);
    o << " " << e.outcomes_d1 << " |\n";
  }
  o << "\n";
}

void section8(const RunDirectory& run, std::ostream& o) {
  o << "## 8. State layouts side by side\n\n"
    << "The `beyond` preset's learning (seed " << run.list("SEEDS").front() << ", " << run.setting("LAYOUT_EPISODES") << " learning episodes) on each state layout\n"
    << "(`qserver --preset beyond --states LAYOUT`, `common/state_layout.h`); greedy success, " << run.setting("FINAL_EVAL_N") << " starts per d.\n"
    << "`rich` is the layout of every finer bin (not the preset `rich`, which learns `bearing=6,walls=1` by SARSA(lambda)); `memory=2` keeps a lost\n"
    << "object's last size and the goal's last orientation; `bearing=3` its bearing now, dead-reckoned from the\n"
    << "robot's own wheel commands since it was last seen, in three sectors a side (`common/last_seen_tracker.h`).\n\n"
    << "| layout | table rows | training wall time, s | d = 0 | d = 0.3 | d = 0.6 | d = 1 | d = 1: ball out / robot out / 60 s |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const Evaluation& e : exp8_rows(run)) {
    o << "| `" << e.label << "` | " << e.states << " | " << fixed(e.train_s, 1) << " |";
    success_cells(run, e.success, o);
    o << " " << e.outcomes_d1 << " |\n";
  }
  o << "\n";
}

void section9(const RunDirectory& run, std::ostream& o) {
  o << "## 9. The evaluation rules, paired\n\n"
    << "The final tables of experiment 7 (" << run.list("BUDGET_CHECKPOINTS").back() << " learning episodes) evaluated with both of the presets'\n"
    << "evaluation rules (as in section 7: the chatter rule, and the loop rule with decay 0.9 in beyond, 0.98 in rich) and, on copies of the\n"
    << "same store, with one or both off (`--chatter-rule false`, `--loop-decay 1`): the same table, the same\n"
    << run.setting("FINAL_EVAL_N") << " starts per d; only the greedy answer in a state revisited within an episode differs.\n\n"
    << "| preset | rules on | d = 0 | d = 0.3 | d = 0.6 | d = 1 |\n|---|---|---:|---:|---:|---:|\n";
  for (const Evaluation& e : exp9_rows(run)) {
    const auto comma = e.label.find(',');
    o << "| " << e.label.substr(0, comma) << " | " << e.label.substr(comma + 1) << " |";
    success_cells(run, e.success, o);
    o << "\n";
  }
  o << "\n";
}

// The presets that learn longer than EPISODES10 (EPISODES10_OF, "rich-far:45000"), as text:
// "; rich-far: 45000", or nothing.
std::string longer_learning(const RunDirectory& run) {
  std::string text;
  for (const std::string& entry : run.list("EPISODES10_OF")) {
    const std::size_t colon = entry.find(':');
    text += "; " + entry.substr(0, colon) + ": " + entry.substr(colon + 1);
  }
  return text;
}

void section10(const RunDirectory& run, std::ostream& o) {
  const std::string seeds = run.setting("SEEDS10"), decays = run.setting("EXP10_DECAYS");
  std::string decay_list = decays;
  for (char& c : decay_list) c = c == ' ' ? ',' : c;
  o << "## 10. Seeds: the presets' learning in one process\n\n"
    << "Sections 7 to 9 train one table per configuration. Here the presets' learning runs on seeds\n"
    << "`" << seeds << "` (" << run.setting("EPISODES10") << " learning episodes" << longer_learning(run) << ", 8 simulated robots taking turns, then " << run.setting("STARTS10")
    << " evaluation starts per d from\nseed " << run.setting("EVAL_SEED") << ") in one process each:\n"
    << "`build/bin/learn_in_process --preset P --states S --seed N --eval-loop-decays " << decay_list << "`\n"
    << "(trainer/learn_in_process.cpp: the server's Learner and sim_agent's SimRobot in one thread, no DDS;\n"
    << "deterministic, so a row reruns exactly). The loop rule acts on evaluation only, so each table is\n"
    << "learned once and evaluated with the rule at each decay: each preset's rows share its tables and\n"
    << "its training time. Mean (min-max) over the seeds.\n\n"
    << "| preset | states | loop rule | training s | d = 0 | d = 0.3 | d = 0.6 | d = 1 |\n|---|---|---|---:|---:|---:|---:|---:|\n";
  for (const std::string& ps : run.list("EXP10_PRESETS")) {
    const std::vector<InProcess> runs = runs_of(run, "exp10", preset_of(ps), run.list("SEEDS10"));
    for (const std::string& decay : run.list("EXP10_DECAYS")) {
      o << "| " << preset_of(ps) << " | `" << states_of(ps) << "` | " << (decay == "1" ? "off" : "decay " + decay) << " | "
        << format_spread(field(runs, "train_s"), Figure::Seconds) << " |";
      for (const std::string& d : run.list("D_LIST")) o << " " << format_spread(at_d(runs, "success_loop_decay_" + decay, d), kPct) << " |";
      o << "\n";
    }
  }
  o << "\nWhere d = 1 fails. An episode *saw an aligned view* if at some state the ball and the goal were\n"
    << "both in view with the ball in the goal's image position bin: the robot behind the ball as seen\n"
    << "from the goal, the position the easy missions start from. The same d = 1 evaluations (loop rule\n"
    << "at the preset's decay), split by that; mean (min-max) over the seeds:\n\n"
    << "| preset | states | saw an aligned view | success after one | success without |\n|---|---|---:|---:|---:|\n";
  for (const std::string& ps : run.list("EXP10_PRESETS")) {
    const Aligned a = aligned_split(runs_of(run, "exp10", preset_of(ps), run.list("SEEDS10")), run.integer("STARTS10"));
    o << "| " << preset_of(ps) << " | `" << states_of(ps) << "` | " << format_spread(a.share, kPct) << " | " << format_spread(a.after, kPct)
      << " | " << format_spread(a.without, kPct) << " |\n";
  }
  o << "\n";
}

void section11(const RunDirectory& run, std::ostream& o) {
  const std::vector<std::string> ds = run.list("D_LIST");
  std::string d_text;
  for (const std::string& d : ds) d_text += (d_text.empty() ? "" : ", ") + d;
  o << "## 11. What a table can hold: a true-geometry expert, copied\n\n"
    << "A hand-coded shooter that sees the true geometry (research/expert_controller.h: go to the point\n"
    << "behind the ball on the goal-ball line, circle the ball when close and not behind it, push when\n"
    << "behind) drove " << run.setting("EXPERT_EPISODES") << " episodes (starts at d = " << d_text << " in turn). Each primitive counted the\n"
    << "expert's action in the state it was decided in; the copy is the table Q(s, a) = n(s, a) / n(s),\n"
    << "whose greedy action is each state's most frequent expert action. *Majority share*: the share of\n"
    << "the expert's primitives on which it did its state's most frequent action (1 would mean the state\n"
    << "fixes the action). Camera views are the robot's own discretised image (the layouts of section 8);\n"
    << "their copies are evaluated as a learned table is (the Learner, the `beyond` preset's rules,\n"
    << "one action per state change) and also one primitive at a time. Geometry views are what no\n"
    << "camera gives: the true bearing (K sectors of the full circle) and distance (4 bins for the\n"
    << "ball, 3 for the goal) of both objects, in view or not. Tracker views are the same bins of the\n"
    << "robot's own estimate (common/last_seen_tracker.h: from the image when in view, dead-reckoned\n"
    << "from its own wheel commands when not, unknown until first seen): what a camera layout with\n"
    << "that memory would see. Geometry and tracker copies are evaluated one primitive at a time.\n"
    << run.setting("STARTS10") << " evaluation starts per d from seed " << run.setting("EVAL_SEED") << ", as section 10.\n"
    << "Command: `build/bin/expert_copy --states S` or `--geometry-sectors K` or `--tracker-sectors K`, `--episodes "
    << run.setting("EXPERT_EPISODES") << " --eval-starts " << run.setting("STARTS10") << "`.\n\n";
  std::vector<std::pair<std::string, std::string>> views;
  for (const std::string& l : run.list("EXPERT_LAYOUTS")) views.push_back({"camera", l});
  for (const std::string& k : run.list("EXPERT_SECTORS")) views.push_back({"geometry", k});
  for (const std::string& k : run.list("EXPERT_TRACKER_SECTORS")) views.push_back({"tracker", k});
  const std::string first = "exp11/" + views.front().first + "-" + views.front().second + ".json";
  o << "The expert itself, from the same starts: " << per_d_text(run.json(first), "expert_success", ds) << " at d = " << d_text << ".\n\n"
    << "| view | states | visited | majority share | copy, per state change: d = 0 / 0.3 / 0.6 / 1 | copy, per primitive: d = 0 / 0.3 / 0.6 / 1 |\n"
    << "|---|---:|---:|---:|---|---|\n";
  for (const auto& [kind, arg] : views) {
    const std::string file = "exp11/" + kind + "-" + arg + ".json";
    const nlohmann::json j = run.json(file);
    o << "| " << kind << " " << arg << " | " << fixed(number_at(j, "state_count", file), 0) << " | " << fixed(number_at(j, "states_seen", file), 0)
      << " | " << fixed(number_at(j, "majority_share", file), 2) << " | " << per_d_text(j, "success", ds) << " | "
      << per_d_text(j, "per_primitive_success", ds) << " |\n";
  }
  o << "\n";
}

void section12(const RunDirectory& run, std::ostream& o) {
  const std::vector<std::string> rich = run.list("RICH_SEARCH");
  o << "## 12. The policy search: the learned greedy policy, searched by rollouts\n\n"
    << "A second stage of learning (trainer/policy_search.h): from the learned table, " << run.setting("SEARCH_TRIES") << " times (rich: "
    << rich.at(0) << "), a state\nvisited by a failed episode gets another greedy action, and the change is kept only if the\n"
    << "greedy policy then scores more goals on the search's own training starts (N / 6, N / 3, N / 3 and\n"
    << "N at d = 0, 0.3, 0.6, 1, N = " << run.setting("SEARCH_STARTS") << ", rich: " << rich.at(1)
    << ", not the evaluation's starts); only the episodes that visited the\nstate are replayed. The same presets, seeds (`" << run.setting("SEEDS10")
    << "`), learning (" << run.setting("EPISODES10") << " episodes" << longer_learning(run) << ") and the\nevaluation (" << run.setting("STARTS10") << " starts per d from seed "
    << run.setting("EVAL_SEED") << ", loop rule at the preset's decay) as section 10;\n"
    << "rich's search stops early once its plays and replays have simulated " << rich.at(2) << " primitives.\n"
    << "`build/bin/learn_in_process --preset P --seed N " << search_options(run, "beyond", "--search-") << " --search-threads 2`\n"
    << "(rich: `" << search_options(run, "rich", "--search-") << "`).\n"
    << "Mean (min-max) over the seeds; times are wall seconds on this machine, learning and search on both cores\n"
    << "(`--learn-threads 2`, the same bits as one thread).\n\n"
    << "| preset | states | table | d = 0 | d = 0.3 | d = 0.6 | d = 1 | training s |\n|---|---|---|---:|---:|---:|---:|---:|\n";
  for (const std::string& ps : run.list("EXP10_PRESETS")) {
    const std::vector<InProcess> runs = runs_of(run, "exp12", preset_of(ps), run.list("SEEDS10"));
    std::vector<double> total = field(runs, "train_s");
    const std::vector<double> search_s = field(runs, "search_s", "search");
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += search_s[i];
    for (const auto& [table, key] : {std::pair{"learned", "learned_success"}, std::pair{"searched", "success"}}) {
      o << "| " << preset_of(ps) << " | `" << states_of(ps) << "` | " << table << " |";
      for (const std::string& d : run.list("D_LIST")) o << " " << format_spread(at_d(runs, key, d), kPct) << " |";
      o << " " << format_spread(std::string(table) == "learned" ? field(runs, "train_s") : total, Figure::Seconds) << " |\n";
    }
  }
  o << "\nPer seed, d = 1, learned -> searched (changes kept, of the tries made):\n\n";
  for (const std::string& ps : run.list("EXP10_PRESETS")) {
    const std::vector<InProcess> runs = runs_of(run, "exp12", preset_of(ps), run.list("SEEDS10"));
    o << "- " << preset_of(ps) << ":";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const nlohmann::json& j = runs[i].json;
      o << (i ? ", seed " : " seed ") << runs[i].seed << " " << pct(j.at("learned_success").at("1").get<double>()) << " -> "
        << pct(j.at("success").at("1").get<double>()) << " (" << j.at("search").at("accepted").get<long>() << " of "
        << j.at("search").at("tries").get<long>() << ")";
    }
    o << ".\n";
  }
  o << "\n";
}

void section13(const RunDirectory& run, std::ostream& o) {
  const std::string layout = run.setting("ORBIT_LAYOUT"), starts = run.setting("STARTS10"), search = search_options(run, "rich", "--search-");
  o << "## 13. What a table of camera states can hold: a hand-written policy, searched\n\n"
    << "Section 11's copies measure what a table holds of a controller that decides by the true geometry.\n"
    << "This measures what a table of camera states can hold at all: a policy written for the states\n"
    << "themselves (research/orbit_policy.h) in `" << layout << "` (objects in view in the paper's bins, lost ones\n"
    << "by the bearing the robot dead-reckons for them), so that its table is exactly the policy. It looks\n"
    << "round until it has seen both objects, goes to the ball, circles a near ball with the ball's remembered\n"
    << "bearing held at 60-90 degrees until the goal's remembered bearing comes round to the ball's, then\n"
    << "faces the ball and pushes. The table is written by hand, not learned. It is then searched exactly as\n"
    << "section 12 searches the rich preset's learned tables, with the search seed below; beside it, the same\n"
    << "layout learned by the `beyond` preset's Watkins Q(lambda) (" << run.setting("EPISODES10") << " episodes, that seed) and searched the\n"
    << "same way. Section 12's rich rows are this layout with `walls=1` learned by SARSA(lambda). The evaluation of docs/EVALUATION.md, " << starts << " starts\n"
    << "per d from seed " << run.setting("EVAL_SEED") << ", the `beyond` preset's rules. Commands:\n"
    << "`build/bin/orbit_table --states " << layout << " --seed N --eval-starts " << starts << " " << search << "`\n"
    << "and `build/bin/learn_in_process --preset beyond --states " << layout << " --seed N --eval-starts " << starts << " " << search << "`.\n\n"
    << "| start table | seed | d = 0 | d = 0.3 | d = 0.6 | d = 1 | search s |\n|---|---:|---|---|---|---|---:|\n";
  for (const auto& [start, label, before] : {std::tuple{"orbit", "hand-written orbit", "hand_success"},
                                              std::tuple{"learned", "learned by Watkins' Q(lambda)", "learned_success"}}) {
    for (const InProcess& r : runs_of(run, "exp13", start, run.list("SEEDS13"))) {
      o << "| " << label << " | " << r.seed << " |";
      for (const std::string& d : run.list("D_LIST"))
        o << " " << pct(r.json.at(before).at(d).get<double>()) << " -> " << pct(r.json.at("success").at(d).get<double>()) << " |";
      o << " " << fixed(r.json.at("search").at("search_s").get<double>(), 1) << " |\n";
    }
  }
}

}  // namespace

std::string render_track_sections(const RunDirectory& run) {
  std::ostringstream o;
  section7(run, o);
  section8(run, o);
  section9(run, o);
  section10(run, o);
  section11(run, o);
  section12(run, o);
  section13(run, o);
  return o.str();
}

}  // namespace vbrl::report
