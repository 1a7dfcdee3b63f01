// results_render_keepers.cpp: RESULTS.md section 14, several robots: a goalkeeper. Issue 29's
// figures from reproduce.sh's exp14/: the keeper-blind rich-far shooter and the keeper-aware
// shooter (layout key keeper=1, LEM's keeper axis) against no keeper and the scripted keepers
// (learn_in_process --eval-keepers), and the learned goalkeeper's saves beside the scripted
// keepers' against the frozen rich-far shooter (learn_keeper); the shooter and the keeper
// learning against each other (co_learn, with its curve as a figure), and one against two
// shooters on one table (team_play, goals per minute of field time).
#include <sstream>

#include "report/results_figures.h"
#include "report/results_render.h"
#include "report/results_stats.h"
#include "report/trace_csv.h"

namespace vbrl::report {

namespace {

constexpr Figure kPct = Figure::Percent;
constexpr Figure kSec = Figure::Seconds;

std::string joined_words(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

std::string repeated(const std::string& cell, std::size_t times) {
  std::string text;
  for (std::size_t i = 0; i < times; ++i) text += cell;
  return text;
}

// runs[i].json[key][level][d] over the seeds; InputError naming the seed where one is missing.
std::vector<double> at_level(const std::vector<InProcess>& runs, const std::string& key, const std::string& level,
                             const std::string& d) {
  std::vector<double> values;
  for (const InProcess& r : runs) {
    const nlohmann::json& per_level = r.json.value(key, nlohmann::json::object());
    if (!per_level.contains(level) || !per_level[level].contains(d))
      throw InputError("section 14, seed " + r.seed + ": no \"" + key + "\" of keeper " + level + " at d = " + d);
    values.push_back(per_level[level][d].get<double>());
  }
  return values;
}

std::string level_name(const std::string& level) {
  if (level == "none") return "no keeper";
  if (level == "still") return "still";
  return "v = " + level;
}

std::string quick_note(const RunDirectory& run) {
  if (run.setting("mode") != "quick") return "";
  return "**Quick run** (`--quick`): seeds `" + run.setting("SEEDS14") + "`, " + run.setting("STARTS14") +
         " starts per d and few learning episodes; it checks the pipeline, not the figures.\n\n";
}

void shooters_table(const RunDirectory& run, std::ostream& o) {
  const std::vector<std::string> seeds = run.list("SEEDS14"), levels = run.list("KEEPER_LEVELS"), ds = run.list("KEEPER_D");
  o << "| shooter | learning episodes | training wall time, s |";
  for (const std::string& level : levels) o << " " << level_name(level) << " d = " << joined_words(ds, " / ") << " |";
  o << "\n|---|---:|---:|" << repeated("---|", levels.size()) << "\n";
  for (const auto& [name, label] : {std::pair{"blind", "rich-far (keeper-blind)"}, std::pair{"aware", "`keeper=1`, keeper curriculum"}}) {
    const std::vector<InProcess> runs = runs_of(run, "exp14", name, seeds);
    o << "| " << label << " | " << format_spread(field(runs, "episodes"), Figure::Count) << " | " << format_spread(field(runs, "train_s"), kSec) << " |";
    for (const std::string& level : levels) {
      std::vector<std::string> cells;
      for (const std::string& d : ds) cells.push_back(format_spread(at_level(runs, "success_keeper", level, d), kPct));
      o << " " << joined_words(cells, " / ") << " |";
    }
    o << "\n";
  }
  o << "\n";
}

void goalie_table(const RunDirectory& run, std::ostream& o) {
  const std::vector<InProcess> runs = runs_of(run, "exp14", "goalie", run.list("SEEDS14"));
  const std::vector<std::string> ds = run.list("D_LIST");
  o << "| keeper |";
  for (const std::string& d : ds) o << " d = " << d << " |";
  o << " mean |\n|---|" << repeated("---:|", ds.size() + 1) << "\n";
  std::vector<std::string> keepers = run.list("KEEPER_LEVELS");
  std::erase(keepers, "none");
  keepers.push_back("learned");
  for (const std::string& keeper : keepers) {
    o << "| " << (keeper == "learned" ? "**learned**" : level_name(keeper)) << " |";
    for (const std::string& d : ds) o << " " << format_spread(at_level(runs, "save_rate", keeper, d), kPct) << " |";
    o << " " << format_spread(field(runs, keeper, "save_rate_mean"), kPct) << " |\n";
  }
  o << "\nThe shooter alone (no keeper), greedy success per d:";
  for (const std::string& d : ds) {
    std::vector<double> values;
    for (const InProcess& r : runs) values.push_back(number_at(r.json.at("shooter").at("success_no_keeper"), d, "seed " + r.seed));
    o << " d = " << d << " " << format_spread(values, kPct) << (d == ds.back() ? "." : ",");
  }
  o << " Wall time: the shooter's learning " << format_spread(field(runs, "train_s", "shooter"), kSec) << " s, the keeper's "
    << format_spread(field(runs, "train_s", "keeper"), kSec) << " s.\n\n";
}

// The co-learning runs' JSON, one per seed of SEEDS14X (exp14/colearn-sSEED.json).
std::vector<InProcess> colearn_runs(const RunDirectory& run) { return runs_of(run, "exp14", "colearn", run.list("SEEDS14X")); }

// A scheme's object of each co-learning run; InputError naming the seed where it is missing.
std::vector<nlohmann::json> scheme_of(const std::vector<InProcess>& runs, const std::string& scheme) {
  std::vector<nlohmann::json> out;
  for (const InProcess& r : runs) {
    const nlohmann::json& schemes = r.json.value("schemes", nlohmann::json::object());
    if (!schemes.contains(scheme)) throw InputError("section 14, co-learning seed " + r.seed + ": no scheme \"" + scheme + "\"");
    out.push_back(schemes[scheme]);
  }
  return out;
}

// objects[i][key][opponent][d] (opponent "" : objects[i][key][d]) over the seeds.
std::vector<double> cell(const std::vector<nlohmann::json>& objects, const std::string& key, const std::string& opponent,
                         const std::string& d) {
  std::vector<double> values;
  for (const nlohmann::json& o : objects) {
    const nlohmann::json* at = &o.at(key);
    if (!opponent.empty()) at = &at->at(opponent);
    values.push_back(number_at(*at, d, "section 14, " + key + " " + opponent));
  }
  return values;
}

void colearn_table(const RunDirectory& run, std::ostream& o) {
  const std::vector<InProcess> runs = colearn_runs(run);
  const std::vector<std::string> ds = run.list("KEEPER_D"), levels = run.list("KEEPER_LEVELS");
  std::vector<nlohmann::json> before;
  for (const InProcess& r : runs) before.push_back(r.json.at("pretrained"));
  o << "| shooter | keeper saves against the solo shooter, d = " << joined_words(ds, " / ") << " |";
  for (const std::string& level : levels) o << " " << level_name(level) << " |";
  o << " learned keeper |\n|---|---|" << repeated("---|", levels.size() + 1) << "\n";
  auto row = [&](const std::string& label, const std::vector<nlohmann::json>& objects, bool with_keeper) {
    o << "| " << label << " | ";
    std::vector<std::string> saves;
    if (with_keeper)
      for (const std::string& d : ds) saves.push_back(format_spread(cell(objects, "keeper_saves_vs_pretrained", "", d), kPct));
    o << (with_keeper ? joined_words(saves, " / ") : "-") << " |";
    for (const std::string& level : levels) {
      std::vector<std::string> cells;
      for (const std::string& d : ds) cells.push_back(format_spread(cell(objects, "success", level, d), kPct));
      o << " " << joined_words(cells, " / ") << " |";
    }
    std::vector<std::string> learned;
    if (with_keeper)
      for (const std::string& d : ds) learned.push_back(format_spread(cell(objects, "success", "learned", d), kPct));
    o << " " << (with_keeper ? joined_words(learned, " / ") : "-") << " |\n";
  };
  row("solo (before co-learning)", before, false);
  for (const std::string& scheme : run.list("COLEARN_SCHEMES")) row(scheme, scheme_of(runs, scheme), true);
  o << "\nShooter cells: greedy success at d = " << joined_words(ds, " / ") << " against each keeper. Wall time of the solo shooter "
    << format_spread(field(runs, "train_s", "shooter"), kSec) << " s; of the co-learning, per scheme:";
  for (const std::string& scheme : run.list("COLEARN_SCHEMES")) {
    std::vector<double> seconds;
    for (const nlohmann::json& s : scheme_of(runs, scheme)) seconds.push_back(s.at("train_s").get<double>());
    o << " " << scheme << " " << format_spread(seconds, kSec) << " s";
  }
  o << ".\n\n";
}

// team_play's figures of a table with n shooters on the field against a keeper, over the seeds.
std::vector<double> team_cell(const std::vector<InProcess>& runs, const std::string& table, const std::string& keeper,
                              const std::string& n, const std::string& key) {
  std::vector<double> values;
  for (const InProcess& r : runs) {
    const nlohmann::json& at = r.json.at("tables").at(table).at(keeper).at(n);
    if (!at.contains(key)) throw InputError("section 14, team seed " + r.seed + ": no " + key + " of table " + table);
    values.push_back(at[key].get<double>());
  }
  return values;
}

void team_table(const RunDirectory& run, std::ostream& o) {
  const std::vector<InProcess> runs = runs_of(run, "exp14", "team", run.list("SEEDS14X"));
  const std::string keeper = run.setting("TEAM_KEEPER");
  std::vector<std::string> keepers = {"none", "still"};
  if (keeper != "none" && keeper != "still") keepers.push_back(keeper);
  o << "| table | shooters on the field |";
  for (const std::string& k : keepers) o << " " << level_name(k) << ": goals per minute |";
  o << " contact, s per minute (" << level_name(keeper) << ") |\n|---|---:|" << repeated("---:|", keepers.size() + 1) << "\n";
  for (const auto& [table, label] : {std::pair{"solo", "learned alone"}, std::pair{"one", "then one shooter against the keeper"},
                                     std::pair{"two", "then two shooters against the keeper"}}) {
    for (const std::string n : {"1", "2"}) {
      o << "| " << label << " | " << n << " |";
      for (const std::string& k : keepers) o << " " << format_spread(team_cell(runs, table, k, n, "goals_per_minute"), Figure::Rate) << " |";
      o << " " << (n == "2" ? format_spread(team_cell(runs, table, keeper, n, "contact_s_per_minute"), kSec) : std::string("-")) << " |\n";
    }
  }
  o << "\n";
}

}  // namespace

std::string colearn_curve_csv(const RunDirectory& run) {
  std::ostringstream out;
  out << "x,series,seed,y,panel\n";
  for (const std::string& seed : run.list("SEEDS14X")) {
    for (const std::string& scheme : run.list("COLEARN_SCHEMES")) {
      const std::string file = "exp14/colearn-s" + seed + "-" + scheme + ".csv";
      const auto rows = run.csv(file);
      if (rows.size() < 2 || rows[0].size() < 7 || rows[0][4] != "shooter_success" || rows[0][6] != "greedy_goals_d1")
        throw InputError(run.path(file) + ": not a co_learn curve (episodes,...,shooter_success,keeper_saves,greedy_goals_d1)");
      for (std::size_t i = 1; i < rows.size(); ++i) {
        if (rows[i].size() < 7) throw InputError(run.path(file) + ":" + std::to_string(i + 1) + ": fewer than 7 fields");
        out << rows[i][0] << ",shooter's goals in its learning episodes," << seed << ',' << rows[i][4] << ',' << scheme << '\n';
        out << rows[i][0] << ",keeper's saves in the learning episodes," << seed << ',' << rows[i][5] << ',' << scheme << '\n';
        out << rows[i][0] << ",greedy shooter's goals at d = 1 against the greedy keeper," << seed << ',' << rows[i][6] << ',' << scheme
            << '\n';
      }
    }
  }
  return out.str();
}

std::string render_keeper_section(const RunDirectory& run) {
  const std::string seeds = run.setting("SEEDS14"), starts = run.setting("STARTS14"), eval_seed = run.setting("EVAL_SEED");
  const std::string levels = joined_words(run.list("KEEPER_LEVELS"), ",");
  std::ostringstream o;
  o << "## 14. Several robots: a goalkeeper\n\n" << quick_note(run)
    << "A goalkeeper on the goal line (docs/DESIGN.md, \"LEM's keeper axis\" and \"The learning goalkeeper\"): the scripted\n"
    << "keeper (`robot_agent/sim/keeper_script.h`) stands still or follows the ball at a fraction v of the top speed.\n"
    << "Seeds `" << seeds << "`, mean (min-max) over them; greedy success (shooters) and saves (keepers) over " << starts
    << " starts per d from seed " << eval_seed << " (docs/EVALUATION.md).\n\n"
    << "**The shooters against the keepers.** Keeper-blind: `build/bin/learn_in_process --preset rich-far --states "
    << run.setting("BLIND_STATES") << " --seed N --episodes " << run.setting("BLIND_EPISODES") << " --eval-starts " << starts
    << " --eval-seed " << eval_seed << " --eval-keepers " << levels << "`, learning without a keeper. Keeper-aware: the same\n"
    << "with `--states " << run.setting("AWARE_STATES") << " --keeper-curriculum " << levels << " --episodes " << run.setting("AWARE_EPISODES")
    << "`: the shooter sees where the keeper stands against the ball's line, and once the start curriculum reaches d = 1\n"
    << "each learning episode meets the current keeper level (LEM's keeper axis).\n\n";
  shooters_table(run, o);
  o << "**The learning goalkeeper.** `build/bin/learn_keeper --shooter-episodes " << run.setting("BLIND_EPISODES") << " --shooter-seed N --episodes "
    << run.setting("GOALIE_EPISODES") << " --seed N --eval-starts " << starts << " --eval-seed " << eval_seed << "`: the rich-far\n"
    << "shooter (keeper-blind, learned alone on the field as above) is frozen, and a keeper of the shooter's build learns from its\n"
    << "own camera (layout `goalie`) against its greedy policy. Saves: the share of starts the shooter does not score from, for the\n"
    << "scripted keepers and the learned one against the same shooter.\n\n";
  goalie_table(run, o);
  if (run.list("SEEDS14X").empty()) {
    o << "Co-learning and two shooters were not run (SEEDS14X is empty).\n\n";
    return o.str();
  }
  const std::string seeds_x = run.setting("SEEDS14X");
  const std::vector<std::string> curve = run.list("COLEARN_CURVE");
  o << "**Learning against each other.** `build/bin/co_learn --shooter-seed N --seed N --shooter-episodes " << run.setting("AWARE_EPISODES")
    << " --episodes " << run.setting("COLEARN_EPISODES") << " --schemes " << joined_words(run.list("COLEARN_SCHEMES"), ",")
    << " --eval-starts " << run.setting("COLEARN_STARTS") << " --eval-seed " << eval_seed << "`, seeds `" << seeds_x
    << "`: the keeper-aware shooter learns\nalone as above, then a copy of it and an empty keeper learn together, per scheme "
    << "(docs/DESIGN.md, \"Co-learning and two shooters\"):\nsimultaneous, both every episode; alternating, turns of 2500 episodes, the "
    << "other role frozen. Greedy, " << run.setting("COLEARN_STARTS") << " starts per d.\n\n";
  colearn_table(run, o);
  o << "![co-learning](figures/exp14_colearning.png)\n\nThe co-learning curve: per "
    << (curve.empty() ? std::string("?") : curve[0]) << " co-learning episodes, the share of the learning episodes that met the keeper "
    << "and scored, and the greedy shooter's goals against the greedy keeper from "
    << (curve.size() > 1 ? curve[1] : std::string("?")) << " starts at d = 1 (mean line, min-max band over the seeds).\n\n";
  o << "**Two shooters, one table.** `build/bin/team_play --seed N --shooter-episodes " << run.setting("BLIND_EPISODES")
    << " --team-episodes " << run.setting("TEAM_EPISODES") << " --keeper " << run.setting("TEAM_KEEPER")
    << " --eval-keepers none,still --eval-starts " << starts << " --eval-seed " << eval_seed << "`, seeds `" << seeds_x
    << "`: a keeper-aware shooter\nlearned alone, then two copies of its table learn on against the keeper, one with one shooter on the field "
    << "and one with two sharing it.\nEach table is evaluated greedily at d = 1 with one and with two shooters; goals per minute of field "
    << "time, and for two the seconds per minute the robots touch.\n\n";
  team_table(run, o);
  return o.str();
}

}  // namespace vbrl::report
