// team_play: two shooters of one team on one field sharing one table, against a scripted
// keeper (trainer/team_play.h), in one process without DDS. First the shooter learns alone as
// learn_in_process does (--shooter-preset rich-far in the keeper-aware layout, with LEM's
// keeper axis). Then, from copies of that table, --team-episodes more learning episodes
// against --keeper: once with one shooter, once with two on the same table (so both tables
// had the same learning episodes of the first shooter's). Each table, before and after, is
// evaluated greedily at --difficulty from --eval-starts seeded starts (the same first-shooter
// starts for one and two shooters) against --keeper and --eval-keepers.
//
// Prints one JSON object: per table ("solo" = before, "one" = one shooter learned on,
// "two" = two shooters learned on) and per keeper, for one and for two shooters on the field:
// goals, episodes, field seconds, goals per minute of field time, success, and for two the
// seconds of robot-robot contact per minute and the share of episodes with any contact.
// "team_learning": the same counts over the learning episodes, in --curve-every chunks.
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/cli_checks.h"
#include "server/learner.h"
#include "server/preset.h"
#include "trainer/in_process_learning.h"
#include "trainer/opponent_curriculum.h"
#include "trainer/solo_shooter.h"
#include "trainer/team_play.h"

namespace {

struct Options {
  // rich-far's layout with the keeper bins, learning against scripted keepers of growing speed;
  // its seed is also the teammate's start poses'.
  vbrl::SoloShooterOptions shooter{"rich-far", "bearing=6,walls=1,keeper=1", 90000, 1, 1, "none,still,0.25,0.5,1"};
  std::string keeper = "0.25";  // the team's opponent while learning on, and the first evaluated
  std::vector<std::string> eval_keepers = {"none", "still"};
  long long team_episodes = 20000;
  long long curve_every = 2000;
  double difficulty = 1.0;
  int eval_starts = 500;
  std::uint64_t eval_seed = 2026;
};

nlohmann::json to_json(const vbrl::TeamTally& t, int shooters) {
  nlohmann::json j{{"episodes", t.episodes}, {"goals", t.goals}, {"field_s", t.primitives / 30.0},
                   {"goals_per_minute", t.goals_per_minute()}, {"success", t.episodes ? double(t.goals) / double(t.episodes) : 0.0}};
  if (shooters == 2) {
    j["contact_s_per_minute"] = t.contact_seconds_per_minute();
    j["contact_episode_share"] = t.episodes ? double(t.contact_episodes) / double(t.episodes) : 0.0;
  }
  return j;
}

std::optional<vbrl::KeeperLevel> level_of(const std::string& name) { return name == "none" ? std::nullopt : vbrl::parse_keeper_level(name); }

// The table greedy with one and with two shooters on the field, against each keeper.
nlohmann::json evaluate(vbrl::Learner& learner, const vbrl::SimRobotConfig& rc, const Options& o) {
  nlohmann::json out;
  std::vector<std::string> keepers = {o.keeper};
  keepers.insert(keepers.end(), o.eval_keepers.begin(), o.eval_keepers.end());
  for (const std::string& k : keepers) {
    for (int shooters : {1, 2}) {
      const vbrl::TeamConfig tc{shooters, level_of(k), o.shooter.seed};
      out[k][std::to_string(shooters)] = to_json(vbrl::evaluate_team(learner, rc, tc, o.difficulty, o.eval_starts, o.eval_seed), shooters);
    }
  }
  return out;
}

vbrl::Learner copy_of(const vbrl::Learner& learner) {
  vbrl::Learner copy(learner.config());
  copy.restore(learner.checkpoint());
  return copy;
}

// Learning on with `shooters` on the field against o.keeper, in chunks: the chunks' counts.
nlohmann::json learn_on(vbrl::Learner& learner, const vbrl::SimRobotConfig& rc, int shooters, const Options& o) {
  nlohmann::json chunks = nlohmann::json::array();
  vbrl::TeamField field(learner, rc, {shooters, level_of(o.keeper), o.shooter.seed}, vbrl::Mode::kLearn);
  for (long long done = 0; done < o.team_episodes;) {
    vbrl::TeamTally t;
    const long long chunk = std::min(o.curve_every, o.team_episodes - done);
    for (long long i = 0; i < chunk; ++i) field.learn(std::uint32_t(done + i + 1), t);
    done += chunk;
    nlohmann::json row = to_json(t, shooters);
    row["learn_episodes"] = done;
    chunks.push_back(row);
  }
  return chunks;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"team_play: two shooters of one table against a keeper, in one thread (no DDS)"};
  vbrl::add_solo_shooter_options(app, o.shooter, "--seed");
  auto keeper_check = [](const std::string& v) { return v == "none" || vbrl::parse_keeper_level(v) ? "" : "none, still or a fraction in (0, 1]"; };
  app.add_option("--keeper", o.keeper, "the keeper the team learns on against")->check(keeper_check);
  app.add_option("--eval-keepers", o.eval_keepers, "more keepers each table is evaluated against")->delimiter(',')->check(keeper_check);
  app.add_option("--team-episodes", o.team_episodes, "learning episodes after the solo learning, per table")->check(CLI::NonNegativeNumber);
  app.add_option("--curve-every", o.curve_every, "learning episodes per team_learning row")->check(CLI::PositiveNumber);
  app.add_option("--difficulty", o.difficulty, "the evaluation's start difficulty d")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--eval-starts", o.eval_starts, "evaluation starts per cell")->check(CLI::PositiveNumber);
  app.add_option("--eval-seed", o.eval_seed, "seed of the evaluation starts");
  CLI11_PARSE(app, argc, argv);

  std::optional<vbrl::SoloShooter> shooter;
  try {
    shooter.emplace(o.shooter);
  } catch (const std::invalid_argument& e) {
    std::cerr << "team_play: " << e.what() << "\n";
    return 2;
  }
  const vbrl::LearnerConfig& config = shooter->config();
  const vbrl::SimRobotConfig& rc = shooter->robot();
  vbrl::Learner& solo = shooter->learner();
  const double solo_train_s = shooter->learn();
  nlohmann::json out{{"config", vbrl::to_json(config)}, {"shooter_episodes", o.shooter.episodes}, {"keeper", o.keeper},
                     {"team_episodes", o.team_episodes}, {"difficulty", o.difficulty}, {"eval_starts", o.eval_starts},
                     {"eval_seed", o.eval_seed},
                     {"solo_train_s", solo_train_s}};
  try {
    out["tables"]["solo"] = evaluate(solo, rc, o);
    for (int shooters : {1, 2}) {
      vbrl::Learner on = copy_of(solo);
      const std::string name = shooters == 1 ? "one" : "two";
      out["team_learning"][name] = learn_on(on, rc, shooters, o);
      out["tables"][name] = evaluate(on, rc, o);
      out["rejected"][name] = on.rejected_total();
    }
  } catch (const std::exception& e) {
    std::cerr << "team_play: " << e.what() << "\n";
    return 1;
  }
  std::cout << out.dump() << "\n";
  return 0;
}
