// results_figures.cpp: each section's figures from the raw files of a run directory.
#include "report/results_figures.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "report/results_stats.h"
#include "report/trace_csv.h"

namespace vbrl::report {

namespace {

std::string series_name(const std::string& preset, const std::string& curriculum) {
  if (curriculum == "uniform") return preset + " uniform starts";
  if (preset == "paper" || preset == "default") return preset + " LEM";
  return preset;
}

double success_in(const RunDirectory& run, const std::string& file) {
  return number_at(run.json(file), "success_rate", run.path(file));
}

// Training wall time: the NAME.time files of the learning runs, summed in order.
double summed_seconds(const RunDirectory& run, const std::vector<std::string>& names) {
  double total = 0;
  for (const std::string& name : names) total += run.seconds(name);
  return total;
}

}  // namespace

std::vector<Series> exp1_series(const RunDirectory& run) {
  std::vector<Series> all;
  const std::vector<std::string> checkpoints = run.list("CHECKPOINTS");
  for (const std::string& preset : run.list("PRESETS")) {
    for (const std::string curriculum : {"lem", "uniform"}) {
      Series s{preset, curriculum, series_name(preset, curriculum), {}};
      for (const std::string& seed : run.list("SEEDS")) {
        const std::string dir = "exp1/" + preset + "-" + curriculum + "-s" + seed + "/";
        if (!run.exists(dir)) continue;
        std::vector<std::string> chunks;
        for (const std::string& e : checkpoints) {
          chunks.push_back(dir + "train-" + e);
          Checkpoint c{std::stol(e), summed_seconds(run, chunks), {}};
          for (const std::string& d : run.list("D_LIST")) c.success[d] = success_in(run, dir + "eval-" + e + "-d" + d + ".json");
          s.runs[seed].push_back(c);
        }
      }
      if (!s.runs.empty()) all.push_back(s);
    }
  }
  return all;
}

std::vector<double> over_seeds(const Series& s, std::size_t i, const std::string& d) {
  std::vector<double> values;
  for (const auto& [seed, checkpoints] : s.runs) values.push_back(d.empty() ? checkpoints.at(i).train_s : checkpoints.at(i).success.at(d));
  return values;
}

std::string first_reach(const Series& s, const std::vector<std::string>& seeds, double threshold) {
  std::string mean = "not reached";
  const std::size_t n = s.runs.begin()->second.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (spread_of(over_seeds(s, i, "0"))->mean >= threshold) {
      mean = std::to_string(s.runs.begin()->second[i].episodes) + " episodes";
      break;
    }
  }
  std::string text = "mean curve: " + mean + ";";
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    std::string hit = "not reached";
    const auto it = s.runs.find(seeds[k]);
    if (it != s.runs.end()) {
      for (const Checkpoint& c : it->second) {
        if (c.success.at("0") >= threshold) {
          hit = std::to_string(c.episodes);
          break;
        }
      }
    }
    text += (k ? ", seed " : " seed ") + seeds[k] + ": " + hit;
  }
  return text;
}

std::string exp1_curve_csv(const RunDirectory& run, bool wall_time) {
  std::ostringstream out;
  out << "x,series,seed,y,panel\n";
  for (const Series& s : exp1_series(run))
    for (const auto& [seed, checkpoints] : s.runs)
      for (const Checkpoint& c : checkpoints)
        for (const auto& [d, rate] : c.success)
          out << (wall_time ? fixed(c.train_s, 3) : std::to_string(c.episodes)) << ',' << s.name << ',' << seed << ','
              << rate << ',' << d << '\n';
  return out.str();
}

std::map<std::string, std::vector<GammaRun>> exp2_runs(const RunDirectory& run) {
  std::map<std::string, std::vector<GammaRun>> all;
  for (const std::string& gamma : run.list("GAMMAS")) {
    for (const std::string& seed : run.list("SEEDS")) {
      const std::string dir = "exp2/gamma" + gamma + "-s" + seed + "/";
      const auto rows = run.csv(dir + "goals.csv");
      if (rows.empty() || rows.back().size() < 4) throw InputError(run.path(dir + "goals.csv") + ": no rows x,series,seed,y");
      all[gamma].push_back({seed, parse_csv_number(rows.back()[3], run.path(dir + "goals.csv")), run.seconds(dir + "train")});
    }
  }
  return all;
}

namespace {

// The rows of a `draw_paths --list` CSV (header run_episode,agent,primitives,seconds,goal,
// start_ball_lost,...) without its header.
std::vector<std::vector<std::string>> listed_episodes(const std::string& file) {
  auto rows = read_csv_file(file);
  if (rows.empty()) throw InputError(file + ": no header");
  rows.erase(rows.begin());
  for (const auto& r : rows)
    if (r.size() < 6) throw InputError(file + ": a row with fewer than 6 fields");
  return rows;
}

}  // namespace

Behaviour exp3_behaviour(const RunDirectory& run, const std::string& gamma) {
  const std::string prefix = "exp3/gamma" + gamma;
  Behaviour b;
  b.success = success_in(run, prefix + ".json");
  std::string drawn = run.text(prefix + "-chosen.txt");
  if (drawn.rfind("episodes ", 0) == 0) drawn = drawn.substr(9);
  while (!drawn.empty() && (drawn.back() == '\n' || drawn.back() == ' ')) drawn.pop_back();
  b.drawn = drawn;
  std::vector<double> goal_s;
  for (const auto& r : listed_episodes(run.path(prefix + "-episodes.csv"))) {
    if (r[4] != "1") continue;
    goal_s.push_back(parse_csv_number(r[3], run.path(prefix + "-episodes.csv")));
    if (r[5] == "1") ++b.lost_ball_goals;
  }
  if (!goal_s.empty()) b.mean_goal_s = spread_of(goal_s)->mean;
  return b;
}

std::string common_goal_episodes(const std::string& list_a, const std::string& list_b, std::size_t count) {
  auto scored = [&](const std::string& file) {
    std::set<long> ids;
    for (const auto& r : listed_episodes(file))
      if (r[4] == "1" && r[5] == "1") ids.insert(std::lround(parse_csv_number(r[0], file)));
    return ids;
  };
  const std::set<long> a = scored(list_a), b = scored(list_b);
  std::string text;
  std::size_t n = 0;
  for (long id : a) {
    if (n == count || !b.count(id)) continue;
    text += (n++ ? "," : "") + std::to_string(id);
  }
  return text;
}

std::string disagreement(const std::string& trace, const std::string& d) {
  std::map<std::pair<std::string, std::string>, long> frames;
  std::map<std::pair<std::string, std::string>, std::set<long>> episodes;
  long total = 0;
  for (const auto& [id, e] : read_trace(trace)) {
    for (const TraceRow& r : e.rows) {
      if (!r.misdetected) continue;
      ++total;
      ++frames[{r.state, r.true_state}];
      episodes[{r.state, r.true_state}].insert(id);
    }
  }
  if (total == 0) return "At d = " + d + " no frame disagreed.\n";
  const auto top = std::max_element(frames.begin(), frames.end(), [](auto& x, auto& y) { return x.second < y.second; });
  const long n_ep = long(episodes[top->first].size());
  std::string text = "At d = " + d + ", " + std::to_string(top->second) + " of the " + std::to_string(total) +
                     " disagreeing frames (" + fixed(100.0 * double(top->second) / double(total), 0) + "%) are one pair, `" +
                     top->first.first + "` seen where the geometric state is `" + top->first.second + "`, in " +
                     std::to_string(n_ep) + (n_ep == 1 ? " episode" : " episodes");
  if (2 * top->second >= total)
    text += ": robots that stall on that threshold multiply one boundary case (tests/test_vision_agreement.cpp checks "
            "the agreement over its own episodes)";
  return text + ".\n";
}

std::vector<SpeedRun> exp5_runs(const RunDirectory& run) {
  std::vector<SpeedRun> all;
  const long chunk = run.integer("SPEED_CHUNK"), max = run.integer("SPEED_MAX");
  for (const std::string& seed : run.list("SEEDS")) {
    const std::string dir = "exp5/s" + seed + "/";
    SpeedRun r{seed, false, 0, 0, {}};
    std::vector<std::string> chunks;
    for (long e = chunk; e <= max && run.exists(dir + "eval-" + std::to_string(e) + "-d0.json"); e += chunk) {
      chunks.push_back(dir + "train-" + std::to_string(e));
      r.episodes = e;
    }
    if (chunks.empty()) throw InputError(run.path(dir) + ": no evaluation eval-" + std::to_string(chunk) + "-d0.json");
    r.train_s = summed_seconds(run, chunks);
    r.success["0"] = success_in(run, dir + "eval-" + std::to_string(r.episodes) + "-d0.json");
    r.reached = r.success["0"] >= 0.8;
    for (const std::string d : {"0.3", "0.6", "1"}) r.success[d] = success_in(run, dir + "eval-final-d" + d + ".json");
    all.push_back(r);
  }
  return all;
}

Evaluation evaluate_files(const RunDirectory& run, const std::string& prefix) {
  Evaluation e;
  for (const std::string& d : run.list("D_LIST")) {
    const std::string file = prefix + "-d" + d + ".json";
    const nlohmann::json j = run.json(file);
    e.success[d] = number_at(j, "success_rate", run.path(file));
    if (d == "1") {
      auto count = [&](const char* key) { return fixed(number_at(j, key, run.path(file)), 0); };
      e.outcomes_d1 = count("ball_out") + " / " + count("robot_out") + " / " + count("truncated");
    }
  }
  return e;
}

std::vector<Evaluation> exp7_rows(const RunDirectory& run) {
  std::vector<Evaluation> rows;
  for (const std::string& preset : run.list("BUDGET_PRESETS")) {
    const std::string dir = "exp7/" + preset + "/";
    std::vector<std::string> chunks;
    for (const std::string& e : run.list("BUDGET_CHECKPOINTS")) {
      chunks.push_back(dir + "train-" + e);
      Evaluation row = evaluate_files(run, dir + "eval-" + e);
      row.label = preset;
      row.episodes = std::stol(e);
      row.train_s = summed_seconds(run, chunks);
      rows.push_back(row);
    }
    Evaluation searched = evaluate_files(run, dir + "eval-searched");
    searched.label = preset + " + search";
    searched.episodes = rows.back().episodes;
    searched.train_s = rows.back().train_s + number_at(run.json(dir + "qrefine.json"), "search_s", run.path(dir + "qrefine.json"));
    rows.push_back(searched);
  }
  return rows;
}

namespace {

std::string dir_name(std::string layout) {
  std::replace_if(layout.begin(), layout.end(), [](char c) { return c == '=' || c == ','; }, '_');
  return layout;
}

}  // namespace

std::vector<Evaluation> exp8_rows(const RunDirectory& run) {
  std::vector<Evaluation> rows;
  const std::string episodes = run.setting("LAYOUT_EPISODES");
  for (const std::string& layout : run.list("LAYOUTS")) {
    const std::string dir = "exp8/" + dir_name(layout) + "/";
    Evaluation row = evaluate_files(run, dir + "eval");
    row.label = layout;
    row.episodes = std::stol(episodes);
    row.states = nlohmann::json::parse(run.logged_config(dir + "qserver.log")).at("state_count").get<long>();
    row.train_s = run.seconds(dir + "train-" + episodes);
    rows.push_back(row);
  }
  return rows;
}

std::vector<Evaluation> exp9_rows(const RunDirectory& run) {
  std::vector<Evaluation> rows;
  const std::string last = run.list("BUDGET_CHECKPOINTS").back();
  for (const std::string& preset : run.list("BUDGET_PRESETS")) {
    for (const std::string rules : {"chatter+loop", "chatter", "loop", "none"}) {
      const std::string prefix = std::string("exp7/") + preset + "/eval-" + (rules == std::string("chatter+loop") ? last : rules);
      Evaluation row = evaluate_files(run, prefix);
      row.label = preset + "," + rules;
      rows.push_back(row);
    }
  }
  return rows;
}

std::string preset_of(const std::string& preset_states) { return preset_states.substr(0, preset_states.find(':')); }
std::string states_of(const std::string& preset_states) { return preset_states.substr(preset_states.find(':') + 1); }

std::vector<InProcess> runs_of(const RunDirectory& run, const std::string& folder, const std::string& name,
                               const std::vector<std::string>& seeds) {
  std::vector<InProcess> runs;
  for (const std::string& seed : seeds) runs.push_back({seed, run.json(folder + "/" + name + "-s" + seed + ".json")});
  return runs;
}

std::vector<double> at_d(const std::vector<InProcess>& runs, const std::string& key, const std::string& d) {
  std::vector<double> values;
  for (const InProcess& r : runs) {
    if (!r.json.contains(key) || !r.json[key].contains(d)) throw InputError("seed " + r.seed + ": no \"" + key + "\" at d = " + d);
    values.push_back(r.json[key][d].get<double>());
  }
  return values;
}

std::vector<double> field(const std::vector<InProcess>& runs, const std::string& key, const std::string& object) {
  std::vector<double> values;
  for (const InProcess& r : runs)
    values.push_back(number_at(object.empty() ? r.json : r.json.value(object, nlohmann::json::object()), key, "seed " + r.seed));
  return values;
}

Aligned aligned_split(const std::vector<InProcess>& runs, long starts) {
  Aligned a;
  for (const InProcess& r : runs) {
    const double seen = number_at(r.json.at("aligned_d1"), "episodes", "seed " + r.seed);
    const double seen_goals = number_at(r.json.at("aligned_d1"), "goals", "seed " + r.seed);
    const double goals = std::round(r.json.at("success").at("1").get<double>() * double(starts));
    a.share.push_back(seen / double(starts));
    a.after.push_back(seen > 0 ? seen_goals / seen : 0.0);
    a.without.push_back(double(starts) > seen ? (goals - seen_goals) / (double(starts) - seen) : 0.0);
  }
  return a;
}

std::string per_d_text(const nlohmann::json& json, const std::string& key, const std::vector<std::string>& ds) {
  std::string text;
  for (const std::string& d : ds) {
    if (!text.empty()) text += " / ";
    const bool has = json.contains(key) && json[key].contains(d);
    text += has ? format_value(json[key][d].get<double>(), Figure::Percent) : "-";
  }
  return text;
}

}  // namespace vbrl::report
