// co_learn: the shooter and the goalkeeper learning against each other in one process
// (trainer/co_learning.h), no DDS. First the shooter learns alone as learn_in_process does
// (--shooter-preset rich-far in the keeper-aware layout, with LEM's keeper axis
// --keeper-curriculum); then, for each scheme of --schemes, a copy of that shooter and an
// empty keeper co-learn --episodes episodes, and both are evaluated greedily from the same
// seeded starts (docs/EVALUATION.md's d = 0, 0.3, 0.6, 1, --eval-starts each): the shooter
// against no keeper, each scripted keeper and the learned keeper; the learned keeper against
// the co-learned shooter and against the shooter as it was before co-learning.
//
// Prints one JSON object: the configs, "pretrained" {"success": {opponent: {d: rate}}}, and
// per scheme {"success": {opponent: {d: rate}}, "keeper_saves": {d: rate},
// "keeper_saves_vs_pretrained": {d: rate}, "train_s"}. With --curve-prefix P, each scheme's
// co-learning curve goes to P<scheme>.csv (co_learning.h's columns).
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/cli_checks.h"
#include "server/config_overrides.h"
#include "server/learner.h"
#include "server/preset.h"
#include "trainer/co_learning.h"
#include "trainer/in_process_learning.h"
#include "trainer/keeper_learning.h"
#include "trainer/opponent_curriculum.h"
#include "trainer/solo_shooter.h"
#include "trainer/spec_evaluation.h"

namespace {

struct Options {
  // rich-far's layout with the keeper bins, learning against scripted keepers of growing speed
  vbrl::SoloShooterOptions shooter{"rich-far", "bearing=6,walls=1,keeper=1", 90000, 1, 1, "none,still,0.25,0.5,1"};
  std::vector<std::string> schemes = {"simultaneous", "alternating", "frozen"};  // the preset first (co_learning.h)
  vbrl::CoLearningConfig co;
  int eval_starts = 500;
  std::uint64_t eval_seed = 2026;
  std::vector<std::string> eval_keepers = {"none", "still", "0.25", "0.5", "1"};
  std::string curve_prefix;  // empty: no curve files
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The shooter greedy against each scripted keeper of the options: {level: {d: success}}.
nlohmann::json against_scripted(vbrl::Learner& shooter, vbrl::SimRobotConfig rc, const Options& o) {
  nlohmann::json out;
  for (const std::string& level : o.eval_keepers) {
    rc.keeper = level == "none" ? std::nullopt : vbrl::parse_keeper_level(level);
    out[level] = vbrl::evaluate_every_d(shooter, rc, o.eval_starts, o.eval_seed);
  }
  return out;
}

nlohmann::json one_minus(const nlohmann::json& per_d) {
  nlohmann::json out;
  for (const auto& [d, rate] : per_d.items()) out[d] = 1.0 - rate.get<double>();
  return out;
}

vbrl::Learner copy_of(const vbrl::Learner& learner) {
  vbrl::Learner copy(learner.config());
  copy.restore(learner.checkpoint());
  return copy;
}

// One scheme from the pre-trained shooter: co-learning, the curve, the evaluations.
nlohmann::json run_scheme(const vbrl::Learner& pretrained, const vbrl::LearnerConfig& keeper_config, const vbrl::SimRobotConfig& rc,
                          vbrl::CoLearningConfig co, const std::string& scheme, const Options& o) {
  co.scheme = *vbrl::parse_scheme(scheme);
  vbrl::Learner shooter = copy_of(pretrained);
  vbrl::Learner before = copy_of(pretrained);
  vbrl::Learner keeper(keeper_config);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<vbrl::CoLearningRow> curve = vbrl::co_learn(shooter, keeper, rc, co);
  nlohmann::json out{{"train_s", seconds_since(t0)}, {"shooter_learn_episodes", shooter.learn_episodes() - pretrained.learn_episodes()},
                     {"keeper_learn_episodes", keeper.learn_episodes()}};
  if (!o.curve_prefix.empty()) {
    const std::string path = o.curve_prefix + scheme + ".csv";
    std::ofstream file(path);
    file << vbrl::curve_csv(curve);
    if (!file) throw std::runtime_error("co_learn: cannot write " + path);
    out["curve"] = path;
  }
  out["success"] = against_scripted(shooter, rc, o);
  out["keeper_saves"] = vbrl::evaluate_keeper_every_d(shooter, keeper, rc, co.body, o.eval_starts, o.eval_seed);
  out["success"]["learned"] = one_minus(out["keeper_saves"]);
  out["keeper_saves_vs_pretrained"] = vbrl::evaluate_keeper_every_d(before, keeper, rc, co.body, o.eval_starts, o.eval_seed);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  vbrl::ConfigOverrides given;
  using C = vbrl::LearnerConfig;
  CLI::App app{"co_learn: a shooter and a goalkeeper learn against each other, in one thread (no DDS)"};
  vbrl::add_solo_shooter_options(app, o.shooter);
  app.add_option("--schemes", o.schemes, "co-learning schemes, each from the same solo shooter")
      ->delimiter(',')
      ->check(CLI::IsMember({"simultaneous", "alternating", "frozen"}));
  app.add_option("--episodes", o.co.episodes, "co-learning episodes per scheme")->check(CLI::PositiveNumber);
  app.add_option("--block", o.co.block, "alternating: episodes per turn (the keeper's first)")->check(CLI::PositiveNumber);
  app.add_option("--script-replay", o.co.replay, "a learning shooter's share of episodes against a scripted keeper level")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  given.add(app, "--seed", &C::seed, "the keeper's exploration seed; also seeds the co-learning's starts and draws");
  vbrl::add_learning_options(app, given);
  app.add_option("--eval-starts", o.eval_starts, "evaluation starts per d")->check(CLI::PositiveNumber);
  app.add_option("--eval-seed", o.eval_seed, "seed of the evaluation starts");
  app.add_option("--curve-prefix", o.curve_prefix, "write each scheme's co-learning curve to PREFIX<scheme>.csv");
  app.add_option("--curve-every", o.co.curve_every, "co-learning episodes per curve row")->check(CLI::PositiveNumber);
  app.add_option("--curve-starts", o.co.curve_starts, "greedy match starts at d = 1 per curve row (0: none)")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  std::optional<vbrl::SoloShooter> solo;
  try {
    solo.emplace(o.shooter);
    if (!o.shooter.keeper_curriculum.empty()) o.co.replay_levels = vbrl::parse_keeper_levels(o.shooter.keeper_curriculum);
  } catch (const std::invalid_argument& e) {
    std::cerr << "co_learn: " << e.what() << "\n";
    return 2;
  }
  const vbrl::LearnerConfig keeper_config = given.apply(vbrl::keeper_learner_config());
  o.co.seed = keeper_config.seed;
  o.co.curve_seed = o.eval_seed;

  const vbrl::SimRobotConfig& rc = solo->robot();
  vbrl::Learner& shooter = solo->learner();
  const double shooter_train_s = solo->learn();
  nlohmann::json out{{"shooter", {{"config", vbrl::to_json(solo->config())}, {"episodes", o.shooter.episodes}, {"train_s", shooter_train_s},
                                  {"keeper_curriculum", o.shooter.keeper_curriculum}}},
                     {"keeper", {{"config", vbrl::to_json(keeper_config)}}},
                     {"co_learning", {{"episodes", o.co.episodes}, {"block", o.co.block}, {"replay", o.co.replay}}},
                     {"eval_starts", o.eval_starts}, {"eval_seed", o.eval_seed}};
  if (solo->opponents()) out["shooter"]["keeper_curriculum_state"] = solo->opponents()->to_json();
  out["pretrained"]["success"] = against_scripted(shooter, rc, o);
  try {
    for (const std::string& scheme : o.schemes) out["schemes"][scheme] = run_scheme(shooter, keeper_config, rc, o.co, scheme, o);
  } catch (const std::exception& e) {
    std::cerr << "co_learn: " << e.what() << "\n";
    return 1;
  }
  std::cout << out.dump() << "\n";
  return 0;
}
