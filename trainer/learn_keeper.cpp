// learn_keeper: the learning goalkeeper of issue 29 against a frozen shooter, in one process
// without DDS (trainer/keeper_learning.h). First the shooter learns alone as learn_in_process
// does (--shooter-preset, default rich-far, in_process_learning.h); its table is then frozen
// and played greedily. The keeper learns against it from empty, then every keeper is
// evaluated against it from the same seeded starts (docs/EVALUATION.md's d = 0, 0.3, 0.6, 1,
// --eval-starts each): the scripted levels (keeper_script.h) and the learned keeper, greedy.
// The learning options (--gamma, --lambda, ...) are the keeper's. With
// --scripted-shooter-share P, that share of the keeper's learning episodes is played against
// the true-geometry expert shooter (research/expert_against_keeper.h) instead; the learned
// keeper is then also evaluated against the expert ("save_rate_vs_expert").
//
// Prints one JSON object: both configs, training times (s), the shooter's success with no
// keeper, "save_rate" {keeper: {d: shots not scored / starts}} and "save_rate_mean" (over
// the four d), and "outcomes" {keeper: {d: {outcome: episodes}}}.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "common/start_sampler.h"
#include "research/expert_against_keeper.h"
#include "server/config_overrides.h"
#include "server/learner.h"
#include "server/preset.h"
#include "trainer/in_process_learning.h"
#include "trainer/keeper_learning.h"
#include "trainer/solo_shooter.h"
#include "trainer/spec_evaluation.h"

namespace {

struct Options {
  vbrl::SoloShooterOptions shooter;  // rich-far, its own layout, 45000 episodes, no keeper
  vbrl::KeeperLearningConfig keeper;
  int eval_starts = 500;
  std::uint64_t eval_seed = 2026;
  std::vector<std::string> scripted = {"still", "0.25", "0.5", "1"};
  std::string trace_path;  // the learned keeper's d = 1 evaluation, a line per primitive; empty: none
};

// One primitive of the learned keeper's d = 1 evaluation: the start, the time, the ball, the
// shooter's and the keeper's poses, the keeper's dead-reckoned x, its state and action.
void write_trace_line(std::ofstream& out, int j, const vbrl::SimWorld& w, int index, const vbrl::KeeperPlayer& k,
                      const vbrl::StateLayout& layout) {
  const vbrl::RobotPose &s = w.robot(), &kp = w.pose_of(index);
  out << j << ',' << w.primitives() << ',' << w.ball_x() << ',' << w.ball_y() << ',' << s.x << ',' << s.y << ',' << s.heading_deg
      << ',' << kp.x << ',' << kp.y << ',' << k.body().believed_x() << ",\"" << layout.label(k.state()) << "\","
      << vbrl::action_label(k.action()) << '\n';
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double mean_over_d(const nlohmann::json& per_d) {
  double sum = 0;
  for (const auto& [d, name] : vbrl::kEvalDifficulties) sum += per_d.at(name).get<double>();
  return sum / std::size(vbrl::kEvalDifficulties);
}

// The learned keeper greedy against the expert shooter, from the evaluation's starts per d.
nlohmann::json evaluate_against_expert(vbrl::Learner& keeper, const Options& o) {
  nlohmann::json saves;
  vbrl::KeeperPlayer player(keeper, o.keeper.body, vbrl::Mode::kEval, o.keeper.repeat_cap);
  for (const auto& [d, name] : vbrl::kEvalDifficulties) {
    std::mt19937_64 rng(o.eval_seed);
    int saved = 0;
    for (int j = 0; j < o.eval_starts; ++j) {
      saved += vbrl::play_expert_against_keeper({}, vbrl::sample_start(d, rng), std::uint32_t(j) + 1, player) != vbrl::Outcome::kGoal;
    }
    saves[name] = double(saved) / o.eval_starts;
  }
  return saves;
}

// A scripted keeper against the shooter: evaluate() per d, saves = 1 - goals.
void evaluate_scripted(vbrl::Learner& shooter, vbrl::SimRobotConfig rc, const std::string& level, const Options& o,
                       nlohmann::json& out) {
  rc.keeper = vbrl::parse_keeper_level(level);
  for (const auto& [d, name] : vbrl::kEvalDifficulties) {
    vbrl::EvalTally tally;
    out["save_rate"][level][name] = 1.0 - vbrl::evaluate(shooter, rc, d, o.eval_starts, o.eval_seed, tally);
    out["outcomes"][level][name] = tally.outcomes;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  vbrl::ConfigOverrides given;
  using C = vbrl::LearnerConfig;
  CLI::App app{"learn_keeper: a goalkeeper learns against a frozen shooter's greedy policy, in one thread (no DDS)"};
  vbrl::add_solo_shooter_options(app, o.shooter);
  app.add_option("--episodes", o.keeper.episodes, "the keeper's learning episodes")->check(CLI::PositiveNumber);
  given.add(app, "--seed", &C::seed, "the keeper's exploration seed; also seeds its learning starts");
  vbrl::add_learning_options(app, given);
  given.add(app, "--initial-q", &C::initial_q, "the keeper's initial Q(s, a)")->check(vbrl::cli::FiniteNumber)->check(CLI::NonNegativeNumber);
  app.add_option("--eval-starts", o.eval_starts, "evaluation starts per d")->check(CLI::PositiveNumber);
  app.add_option("--eval-seed", o.eval_seed, "seed of the evaluation starts");
  app.add_option("--scripted", o.scripted, "scripted keeper levels evaluated beside the learned one")
      ->delimiter(',')
      ->check([](const std::string& v) { return vbrl::parse_keeper_level(v) ? "" : "still or a fraction in (0, 1]"; });
  app.add_option("--scripted-shooter-share", o.keeper.scripted_share,
                 "share of the keeper's learning episodes against the true-geometry expert shooter instead of the frozen one")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--trace", o.trace_path, "write the learned keeper's d = 1 evaluation, a CSV line per primitive");
  CLI11_PARSE(app, argc, argv);

  std::optional<vbrl::SoloShooter> solo;
  try {
    solo.emplace(o.shooter);
  } catch (const std::invalid_argument& e) {
    std::cerr << "learn_keeper: " << e.what() << "\n";
    return 2;
  }
  const vbrl::LearnerConfig keeper_config = given.apply(vbrl::keeper_learner_config());
  o.keeper.seed = keeper_config.seed;
  o.keeper.scripted = [](const vbrl::StartConfig& start, std::uint32_t episode, vbrl::KeeperPlayer& keeper) {
    return vbrl::play_expert_against_keeper({}, start, episode, keeper);
  };

  vbrl::SimRobotConfig rc = solo->robot();
  vbrl::Learner& shooter = solo->learner();
  const double shooter_train_s = solo->learn();
  nlohmann::json out{{"shooter", {{"config", vbrl::to_json(solo->config())}, {"episodes", o.shooter.episodes}, {"train_s", shooter_train_s}}},
                     {"keeper", {{"config", vbrl::to_json(keeper_config)}, {"episodes", o.keeper.episodes}}},
                     {"eval_starts", o.eval_starts}, {"eval_seed", o.eval_seed}};
  out["shooter"]["success_no_keeper"] = vbrl::evaluate_every_d(shooter, rc, o.eval_starts, o.eval_seed);
  for (const std::string& level : o.scripted) evaluate_scripted(shooter, rc, level, o, out);

  vbrl::Learner keeper(keeper_config);
  const auto t0 = std::chrono::steady_clock::now();
  vbrl::learn_keeper(shooter, keeper, rc, o.keeper);
  out["keeper"]["train_s"] = seconds_since(t0);
  out["keeper"]["learn_saves"] = keeper.learn_goals();
  std::ofstream trace;
  vbrl::KeeperMatch::Observer tracer;
  if (!o.trace_path.empty()) {
    trace.open(o.trace_path);
    if (!trace) {
      std::cerr << "learn_keeper: --trace: cannot write " << o.trace_path << "\n";
      return 2;
    }
    trace << "start,primitive,ball_x,ball_y,shooter_x,shooter_y,shooter_heading,keeper_x,keeper_y,keeper_believed_x,keeper_state,keeper_action\n";
    tracer = [&](int j, const vbrl::SimWorld& w, int index, const vbrl::KeeperPlayer& k) {
      write_trace_line(trace, j, w, index, k, keeper_config.states);
    };
  }
  nlohmann::json outcomes;
  out["save_rate"]["learned"] =
      vbrl::evaluate_keeper_every_d(shooter, keeper, rc, o.keeper.body, o.eval_starts, o.eval_seed, &outcomes, tracer);
  out["outcomes"]["learned"] = outcomes;
  if (o.keeper.scripted_share > 0) {
    out["keeper"]["scripted_shooter_share"] = o.keeper.scripted_share;
    out["save_rate_vs_expert"]["learned"] = evaluate_against_expert(keeper, o);
  }
  for (const auto& [name, per_d] : out["save_rate"].items()) out["save_rate_mean"][name] = mean_over_d(per_d);
  std::cout << out.dump() << "\n";
  return 0;
}
