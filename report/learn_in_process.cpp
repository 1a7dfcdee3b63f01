// learn_in_process: a quick trial of a learning configuration without DDS. The server's
// Learner and K simulated robots (SimRobot, geometric vision) run in one thread, the robots
// taking turns action by action, so a run is deterministic for its options and 15000
// episodes take seconds. Then the greedy table is evaluated with the SPEC protocol
// (seeded starts at d = 0, 0.3, 0.6, 1). deploy/reproduce.sh runs it for docs/RESULTS.md
// section 10 (the presets' learning over several seeds), and the README's multi-seed
// comparisons of layouts and rules were measured with it; every other section of RESULTS.md
// comes from the real qserver and sim_agent processes.
//
// Prints one JSON object: the options, training wall time (s), success per d, the outcomes
// of the d = 1 evaluation and how many of its episodes saw an aligned view and how many of
// those scored ("aligned_d1"); with --eval-loop-decays, also the same table's success per d
// under each of those loop-rule decays ("success_loop_decay_<L>").
//
// --expert also runs the true-geometry controller of expert_controller.h from the same
// evaluation starts ("expert_success"). --clone-expert N learns nothing: the table is the
// expert's action frequencies, Q(s, a) = n(s, a) / n(s), counted per primitive over N expert
// episodes (starts at d = 0, 0.3, 0.6, 1 in turn) in the chosen layout, and is evaluated
// like a learned one; "clone" reports the states seen, the share of primitives on which the
// expert did what its state's most frequent action says (what a table can copy), and the
// same table's success when it picks every primitive's action itself ("per_primitive_success",
// no repetition until the state changes).
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "expert_controller.h"
#include "geometric_camera.h"
#include "learner.h"
#include "preset.h"
#include "sim_robot.h"
#include "start_sampler.h"

namespace {

struct Options {
  long long episodes = 15000;  // learning episodes over all robots
  int robots = 8;
  int eval_starts = 300;       // per d
  std::vector<std::string> eval_loop_decays;  // more evaluations of the same table, as given
  std::uint64_t eval_seed = 2026;
  bool expert = false;           // also evaluate the true-geometry expert
  long long clone_episodes = 0;  // > 0: the table copies the expert instead of learning
};

// One robot in learning: its episode, the seq of its last report and the action in flight.
struct Learning {
  vbrl::SimRobot robot;
  std::string id;
  std::uint32_t episode = 0;
  std::uint32_t seq = 0;
  int action = -1;
  bool busy = false;
};

vbrl::StateMsg report(const std::string& id, std::uint32_t episode, std::uint32_t seq, int state,
                      const vbrl::StateLayout& layout, int mode) {
  vbrl::StateMsg m;
  m.agent_id = id;
  m.episode = episode;
  m.seq = seq;
  m.state = state;
  m.mode = mode;
  m.layout = layout.code();
  return m;
}

void fill(vbrl::StateMsg& m, const vbrl::ActionResult& r) {
  m.state = r.state;
  m.reward = r.reward;
  m.terminated = r.terminated;
  m.truncated = r.truncated;
  m.capped = r.capped;
  m.primitives = r.primitives;
}

// Runs `episodes` learning episodes; the robots take one action each in turn.
void train(vbrl::Learner& learner, const vbrl::SimRobotConfig& rc, const Options& o, std::uint64_t seed) {
  const vbrl::StateLayout& layout = rc.discretiser.layout;
  std::vector<Learning> robots;
  for (int i = 0; i < o.robots; ++i) robots.push_back({vbrl::SimRobot(rc), "robot-" + std::to_string(i)});
  long long started = 0, finished = 0;
  while (finished < o.episodes) {
    for (Learning& r : robots) {
      if (!r.busy) {
        if (started >= o.episodes) continue;
        ++started;
        r.episode += 1;
        r.seq = 0;
        const auto mission = learner.on_mission_request(r.id, r.episode, nullptr);
        const int first = r.robot.begin_episode(mission->start, std::uint64_t(started) * 7919 + seed);
        r.action = *learner.on_state(report(r.id, r.episode, 0, first, layout, 0)).action;
        r.busy = true;
        continue;
      }
      const vbrl::ActionResult result = r.robot.execute(r.action);
      vbrl::StateMsg m = report(r.id, r.episode, ++r.seq, 0, layout, 0);
      fill(m, result);
      const vbrl::Answer a = learner.on_state(m);
      if (result.terminated || result.truncated) {
        r.busy = false;
        ++finished;
      } else {
        r.action = *a.action;
      }
    }
  }
}

// An aligned view: the ball and the goal both in view, the ball in the goal's image
// position bin (the robot behind the ball as seen from the goal, give or take a bin).
bool aligned(const vbrl::StateLayout& layout, int state) {
  const vbrl::BinnedState s = layout.state(state);
  return s.ball_visible && s.goal_visible && s.ball_pos == s.goal_pos;
}

// SPEC evaluation: greedy, starts drawn from eval_seed at difficulty d; counts outcomes, and
// the episodes and goals of those that saw an aligned view at least once.
double evaluate(vbrl::Learner& learner, const vbrl::SimRobotConfig& rc, double d, const Options& o,
                nlohmann::json& outcomes, nlohmann::json& aligned_episodes) {
  std::mt19937_64 rng(o.eval_seed);
  vbrl::SimRobot robot(rc);
  int goals = 0;
  for (int j = 0; j < o.eval_starts; ++j) {
    const vbrl::StartConfig start = vbrl::sample_start(d, rng);
    vbrl::StateMsg m = report("eval", std::uint32_t(1000000 + j), 0, robot.begin_episode(start, std::uint64_t(j) + 1),
                              rc.discretiser.layout, 1);
    vbrl::Answer a = learner.on_state(m);
    bool seen_aligned = aligned(rc.discretiser.layout, int(m.state));
    while (a.action) {
      const vbrl::ActionResult result = robot.execute(*a.action);
      m.seq += 1;
      fill(m, result);
      seen_aligned = seen_aligned || aligned(rc.discretiser.layout, result.state);
      a = learner.on_state(m);
      if (result.terminated || result.truncated) {
        outcomes[vbrl::outcome_name(result.outcome)] = outcomes.value(vbrl::outcome_name(result.outcome), 0) + 1;
        goals += result.outcome == vbrl::Outcome::kGoal;
        if (seen_aligned) {
          aligned_episodes["episodes"] = aligned_episodes.value("episodes", 0) + 1;
          aligned_episodes["goals"] = aligned_episodes.value("goals", 0) + int(result.outcome == vbrl::Outcome::kGoal);
        }
        break;
      }
    }
  }
  return double(goals) / o.eval_starts;
}

constexpr std::pair<double, const char*> kDifficulties[] = {{0.0, "0"}, {0.3, "0.3"}, {0.6, "0.6"}, {1.0, "1"}};

// The expert alone from the evaluation starts of difficulty d: its success rate.
double evaluate_expert(double d, const Options& o) {
  std::mt19937_64 rng(o.eval_seed);
  int goals = 0;
  for (int j = 0; j < o.eval_starts; ++j)
    goals += vbrl::run_expert_episode({}, vbrl::sample_start(d, rng)).outcome == vbrl::Outcome::kGoal;
  return double(goals) / o.eval_starts;
}

// The expert's action frequencies per state of rc's layout, as a table: Q(s, a) = n(s, a) / n(s).
// Reports the states seen and the share of primitives the rows' most frequent actions cover.
vbrl::QValues clone_expert(const vbrl::SimRobotConfig& rc, const Options& o, std::uint64_t seed, nlohmann::json& report) {
  const int states = rc.discretiser.layout.count();
  vbrl::QValues counts = vbrl::QValues::Zero(states, vbrl::kNumActions);
  vbrl::Discretiser view(rc.discretiser, rc.camera);
  std::mt19937_64 rng(seed);
  for (long long e = 0; e < o.clone_episodes; ++e) {
    view.reset();
    const double d = kDifficulties[e % 4].first;
    vbrl::run_expert_episode({}, vbrl::sample_start(d, rng), [&](const vbrl::SimWorld& w, int action) {
      counts(view.index(vbrl::geometric_features(rc.camera, w.robot(), w.ball_x(), w.ball_y())), action) += 1;
      view.move(vbrl::wheel_command(action));
    });
  }
  const double primitives = counts.sum();
  int seen = 0;
  double covered = 0;
  for (int s = 0; s < states; ++s) {
    const double n = counts.row(s).sum();
    if (n == 0) continue;
    ++seen;
    covered += counts.row(s).maxCoeff();
    counts.row(s) /= n;
  }
  report = {{"episodes", o.clone_episodes}, {"primitives", primitives}, {"states_seen", seen},
            {"majority_share", primitives > 0 ? covered / primitives : 0.0}};
  return counts;
}

// The copied table driving the robot one primitive at a time (no repetition until the state
// changes: each frame's state picks that primitive's action, as the expert decides): what the
// layout can hold of the expert apart from the paper's action semantics.
double evaluate_per_primitive(const vbrl::Learner& learner, const vbrl::SimRobotConfig& rc, double d, const Options& o) {
  std::mt19937_64 rng(o.eval_seed);
  vbrl::Discretiser view(rc.discretiser, rc.camera);
  int goals = 0;
  for (int j = 0; j < o.eval_starts; ++j) {
    vbrl::SimWorld world(rc.physics);
    world.reset(vbrl::sample_start(d, rng));
    view.reset();
    vbrl::Outcome outcome = vbrl::Outcome::kRunning;
    while (outcome == vbrl::Outcome::kRunning) {
      const int state = view.index(vbrl::geometric_features(rc.camera, world.robot(), world.ball_x(), world.ball_y()));
      const vbrl::WheelCommand command = vbrl::wheel_command(learner.greedy_deterministic(state));
      outcome = world.step(command);
      view.move(command);
    }
    goals += outcome == vbrl::Outcome::kGoal;
  }
  return double(goals) / o.eval_starts;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  vbrl::LearnerConfig config;
  std::string states = "paper";
  CLI::App app{"learn_in_process: Learner + simulated robots in one thread, then a SPEC evaluation (no DDS)"};
  app.add_option("--episodes", o.episodes, "learning episodes over all robots")->check(CLI::PositiveNumber);
  app.add_option("--robots", o.robots, "simulated robots taking turns")->check(CLI::Range(1, 1024));
  app.add_option("--seed", config.seed, "seed of exploration, missions and vision noise");
  app.add_option("--states", states, "state layout (as qserver --states)");
  app.add_option("--gamma", config.gamma, "discount factor")->check(CLI::Range(0.0, 0.9999999));
  app.add_option("--lambda", config.lambda, "Watkins Q(lambda) trace decay")->check(CLI::Range(0.0, 1.0));
  app.add_option("--alpha-visits", config.alpha_visits, "visit-count learning rate scale; 0 = constant")->check(CLI::NonNegativeNumber);
  app.add_option("--alpha-floor", config.alpha_floor, "lowest visit-count learning rate")->check(CLI::Range(0.0, 1.0));
  app.add_option("--replay", config.replay, "probability a mission is drawn at an earlier stage")->check(CLI::Range(0.0, 1.0));
  app.add_option("--chatter-rule", config.chatter_rule, "the chatter rule in evaluation (true|false)");
  app.add_option("--loop-decay", config.loop_decay, "the loop rule in evaluation: rank by decay^k Q (1 = off)")->check(CLI::Range(0.0, 1.0));
  app.add_option("--epsilon", config.exploration.start, "exploration rate at the start of each stage")->check(CLI::Range(0.0, 1.0));
  app.add_option("--epsilon-floor", config.exploration.floor, "lowest exploration rate")->check(CLI::Range(0.0, 1.0));
  app.add_option("--epsilon-decay", config.exploration.decay_episodes, "episodes over which epsilon decays by e")->check(CLI::PositiveNumber);
  app.add_option("--stage-window", config.curriculum.window, "episodes judged before an LEM stage can advance")->check(CLI::PositiveNumber);
  app.add_option("--advance-success", config.curriculum.advance_success, "success over the window that advances a stage")->check(CLI::Range(0.0, 1.0));
  app.add_option("--eval-starts", o.eval_starts, "evaluation starts per d")->check(CLI::PositiveNumber);
  app.add_option("--eval-seed", o.eval_seed, "seed of the evaluation starts");
  app.add_option("--eval-loop-decays", o.eval_loop_decays, "also evaluate the learned table with each of these loop-rule decays")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--expert", o.expert, "also evaluate the true-geometry expert controller from the same starts");
  app.add_option("--clone-expert", o.clone_episodes, "copy the expert's most frequent action per state over N episodes instead of learning")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  vbrl::apply_preset("beyond", config, [&](const char* o) { return app.count(o) > 0; });  // the default preset's learning
  try {
    config.states = vbrl::StateLayout::parse(states);
  } catch (const std::invalid_argument& e) {
    std::cerr << "learn_in_process: --states: " << e.what() << "\n";
    return 2;
  }

  vbrl::SimRobotConfig rc;
  rc.discretiser.layout = config.states;
  vbrl::Learner learner(config);  // the chatter rule acts on evaluation episodes only
  nlohmann::json clone_report;
  const auto t0 = std::chrono::steady_clock::now();
  if (o.clone_episodes > 0)
    learner.replace_table(clone_expert(rc, o, config.seed, clone_report));
  else
    train(learner, rc, o, config.seed);
  const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json out{{"config", vbrl::to_json(config)}, {"episodes", o.clone_episodes > 0 ? 0 : o.episodes},
                     {"robots", o.robots}, {"train_s", train_s}, {"stage", learner.curriculum().stage()}};
  if (o.clone_episodes > 0) {
    out["clone"] = clone_report;
    for (const auto& [d, name] : kDifficulties) out["clone"]["per_primitive_success"][name] = evaluate_per_primitive(learner, rc, d, o);
  }
  if (o.expert)
    for (const auto& [d, name] : kDifficulties) out["expert_success"][name] = evaluate_expert(d, o);
  for (const auto& [d, name] : kDifficulties) {
    nlohmann::json outcomes = nlohmann::json::object(), aligned_counts = {{"episodes", 0}, {"goals", 0}};
    out["success"][name] = evaluate(learner, rc, d, o, outcomes, aligned_counts);
    if (d == 1.0) {
      out["outcomes_d1"] = outcomes;
      out["aligned_d1"] = aligned_counts;
    }
  }
  for (const std::string& decay : o.eval_loop_decays) {
    learner.set_loop_decay(std::stod(decay));
    nlohmann::json unused_outcomes = nlohmann::json::object(), unused_counts = nlohmann::json::object();
    for (const auto& [d, name] : kDifficulties)
      out["success_loop_decay_" + decay][name] = evaluate(learner, rc, d, o, unused_outcomes, unused_counts);
  }
  std::cout << out.dump() << "\n";
  return 0;
}
