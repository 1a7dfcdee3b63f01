// results_render_keepers.cpp: RESULTS.md section 14, several robots: a goalkeeper. Issue 29's
// figures from reproduce.sh's exp14/: the keeper-blind rich-far shooter and the keeper-aware
// shooter (layout key keeper=1, LEM's keeper axis) against no keeper and the scripted keepers
// (learn_in_process --eval-keepers), and the learned goalkeeper's saves beside the scripted
// keepers' against the frozen rich-far shooter (learn_keeper).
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

}  // namespace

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
  return o.str();
}

}  // namespace vbrl::report
