// learn_in_process: a quick trial of a learning configuration without DDS. The server's
// Learner and K simulated robots (SimRobot, geometric vision) on the agent link run in one
// thread (trainer/in_process_learning.h), the robots taking turns action by action, so a run
// is deterministic for its options and 15000 episodes take seconds. Then the greedy table is evaluated with the protocol of docs/EVALUATION.md
// (seeded starts at d = 0, 0.3, 0.6, 1). --preset picks the learning as qserver's does
// (server/preset.h; beyond by default), --states overrides its layout. deploy/reproduce.sh
// runs it for docs/RESULTS.md sections 10, 12 and 13 (the presets' learning over several
// seeds); the other sections of RESULTS.md come from the real qserver and sim_agent processes.
//
// Prints one JSON object: the options, training wall time (s), success per d, the outcomes
// of the d = 1 evaluation and how many of its episodes saw an aligned view and how many of
// those scored ("aligned_d1"); with --eval-loop-decays, also the same table's success per d
// under each of those loop-rule decays ("success_loop_decay_<L>"). With --search-tries N the
// learned table is then refined by the policy search (policy_search.h): "learned_success" is
// the learned table's success, "search" the search's counts, and everything else measures
// the searched table. --keeper-curriculum LEVELS has the learning meet scripted keepers as it
// succeeds (opponent_curriculum.h; "keeper_curriculum": its stage and where each began), and
// --eval-keepers LEVELS evaluates the final table again against each ("success_keeper", and
// the d = 1 outcomes "outcomes_keeper_d1"). --trace FILE writes the final d = 1 evaluation's primitives (start j is
// run_episode j, agent "eval") in sim_agent --trace's CSV format, for draw_paths and table1_log;
// --trace-difficulty D traces an evaluation of its own at D instead ("traced"). --eval-look
// default|hard evaluates through robot_emulator's camera (emulated_camera.h), with what
// real_agent would do to its frames (--eval-lens-k1, --eval-min-level, --eval-min-margin,
// --eval-fit-heights; the thresholds and the fit also apply to --eval-vision render), so
// what a camera costs a table is measured on the simulator's starts and rules. --learn-noise P
// and --search-noise P have the learning and the search see geometric frames disturbed with
// per-frame probability P (vision_noise.h), where they otherwise see noise-free ones.
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/cli_checks.h"
#include "server/config_overrides.h"
#include "server/learner.h"
#include "server/store.h"
#include "trainer/policy_search.h"
#include "server/preset.h"
#include "robot_agent/emulator/emulated_camera.h"
#include "robot_agent/sim/sim_robot.h"
#include "robot_agent/sim/trace_csv_writer.h"
#include "trainer/in_process_learning.h"
#include "trainer/spec_evaluation.h"

namespace {

struct Options {
  long long episodes = 15000;  // learning episodes over all robots
  int robots = 8;
  int learn_threads = 1;       // threads simulating the robots while learning; no result depends on it
  int eval_starts = 300;       // per d
  std::vector<std::string> eval_loop_decays;  // more evaluations of the same table, as given
  std::uint64_t eval_seed = 2026;
  std::string trace_path;  // the final d = 1 evaluation's primitives as a trace CSV; empty: none
  double trace_difficulty = 1.0;  // other than 1: trace an evaluation of its own at this d instead
  // The final evaluations' vision (learning and the search see geometric frames, noise-free
  // unless learn_noise / search_noise): "render" draws and segments each frame, eval_noise disturbs it (sim_agent --noise).
  std::string eval_vision = "geometric";
  double eval_noise = 0.0;
  // The final evaluations through robot_emulator's camera (emulated_camera.h: its lines, look
  // and JPEG on each drawn frame; implies render): "default" or "hard" (its --look), empty:
  // none. What real_agent would do with those frames: take the lens out (--lens-k1), and its
  // detector's thresholds and fit (--min-level, --min-margin, --fit-heights; these also for render).
  std::string eval_look;
  std::string table;  // a store whose table is evaluated instead of learning one (qserver --store, qctl save)
  double eval_lens_k1 = 0.0;
  vbrl::BlobDetectorConfig eval_detector;
  // The learning's and the search's own vision noise, geometric frames disturbed as by
  // sim_agent --vision geometric --noise P (vision_noise.h's perturb_features): 0, the
  // noise-free frames, by default.
  double learn_noise = 0.0;
  double search_noise = 0.0;
  std::string eval_keeper;  // the final evaluations against a scripted keeper (keeper_script.h); empty: none
  // More evaluations of the same table, one per keeper level as given ("none": the empty field).
  std::vector<std::string> eval_keepers;
  // LEM's keeper axis while learning (opponent_curriculum.h): its levels, empty: none; the
  // rest of its config as given.
  std::string keeper_curriculum;
  vbrl::OpponentCurriculumConfig opponents;
  vbrl::PolicySearchConfig search = [] {  // tries 0: Q-learning alone
    vbrl::PolicySearchConfig none;
    none.tries = 0;
    return none;
  }();
};

// The policy search (policy_search.h) from the learned table, seeded like the learning. The
// learned table's success (docs/EVALUATION.md) goes to "learned_success"; the learner then holds the
// searched table, which every later evaluation measures.
// rc is the noise-free robot; the search's candidates play with o.search_noise.
void search(vbrl::Learner& learner, const vbrl::SimRobotConfig& rc, Options o, nlohmann::json& out) {
  out["learned_success"] = vbrl::evaluate_every_d(learner, rc, o.eval_starts, o.eval_seed);
  o.search.seed = learner.config().seed;
  vbrl::SimRobotConfig searched = rc;
  searched.noise = o.search_noise;
  const vbrl::PolicySearchResult r = vbrl::search_policy(learner.config(), searched, learner.table().values(), o.search);
  learner.replace_table(r.q);
  out["search"] = vbrl::to_json(r, o.search);
}

// --table: the store's checkpoint into the learner, whose layout must be the store's; false
// (and why on stderr) when the store cannot be read or is of another layout.
bool load_table(vbrl::Learner& learner, const std::string& path) {
  try {
    const vbrl::Checkpoint c = vbrl::read_checkpoint_file(path);
    if (!(c.states == learner.config().states)) {
      std::cerr << "learn_in_process: --table " << path << ": its layout is " << c.states.name() << ", the preset's "
                << learner.config().states.name() << " (give the --preset or --states it learned with)\n";
      return false;
    }
    learner.replace_table(c.q);
    return true;
  } catch (const std::exception& e) {
    std::cerr << "learn_in_process: --table: " << e.what() << "\n";
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  vbrl::ConfigOverrides given;
  std::string states, preset = "beyond";
  using C = vbrl::LearnerConfig;
  CLI::App app{"learn_in_process: Learner + simulated robots in one thread, then the evaluation of docs/EVALUATION.md (no DDS)"};
  app.add_option("--episodes", o.episodes, "learning episodes over all robots")->check(CLI::PositiveNumber);
  app.add_option("--robots", o.robots, "simulated robots taking turns")->check(CLI::Range(1, 1024));
  app.add_option("--learn-threads", o.learn_threads, "threads simulating the robots' actions while learning (the same result for any)")
      ->check(CLI::Range(1, 64));
  given.add(app, "--seed", &C::seed, "seed of exploration, missions and vision noise");
  app.add_option("--preset", preset, "learning preset (as qserver --preset)")->check(CLI::IsMember(vbrl::preset_names()));
  app.add_option("--states", states, "state layout (as qserver --states; default: the preset's)");
  vbrl::add_learning_options(app, given);
  given.add(app, "--initial-q", &C::initial_q, "optimistic initial value of every Q(s, a) (0: the paper's)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::NonNegativeNumber);
  given.add(app, "--out-reward", &C::out_reward, "reward of a step that ends the episode with the ball or the robot out (0: the paper's)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(-1.0, 0.0));
  app.add_option("--eval-starts", o.eval_starts, "evaluation starts per d")->check(CLI::PositiveNumber);
  app.add_option("--eval-seed", o.eval_seed, "seed of the evaluation starts");
  app.add_option("--eval-loop-decays", o.eval_loop_decays, "also evaluate the learned table with each of these loop-rule decays")
      ->delimiter(',')
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--search-tries", o.search.tries, "then search the greedy policy: candidate changes (0: no search)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--search-starts", o.search.starts, "the search's training starts at d = 1")->check(CLI::Range(6, 100000));
  app.add_option("--search-threads", o.search.threads, "the search's replay threads")->check(CLI::Range(1, 64));
  app.add_option("--search-max-primitives", o.search.max_primitives, "the search's work budget in simulated primitives (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--eval-vision", o.eval_vision, "the final evaluations' vision (learning and search: geometric, --learn-noise, --search-noise)")
      ->check(CLI::IsMember({"geometric", "render"}));
  app.add_option("--table", o.table,
                 "evaluate (and search) this store's table instead of learning one, e.g. a main job's runs/train-*/vbrl.sqlite "
                 "(--preset: the one it learned with, for its layout and evaluation rules)");
  app.add_option("--eval-look", o.eval_look,
                 "the final evaluations through robot_emulator's camera, its --look default or hard (lines, look, JPEG; implies --eval-vision render)")
      ->check(CLI::IsMember({"default", "hard"}));
  app.add_option("--eval-lens-k1", o.eval_lens_k1, "with --eval-look, take the lens out of each frame as real_agent --lens-k1 (hard: -0.12)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(-vbrl::kMaxLensK1, vbrl::kMaxLensK1));
  app.add_option("--eval-min-level", o.eval_detector.min_level, "the final evaluations' detector: real_agent --min-level")->check(CLI::Range(0, 255));
  app.add_option("--eval-min-margin", o.eval_detector.min_margin, "the final evaluations' detector: real_agent --min-margin")->check(CLI::Range(0, 255));
  app.add_option("--eval-fit-heights", o.eval_detector.fit_heights, "the final evaluations' detector: real_agent --fit-heights (true|false)");
  app.add_option("--eval-noise", o.eval_noise, "the final evaluations' vision noise (sim_agent --noise; learning and search: --learn-noise, --search-noise)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--learn-noise", o.learn_noise,
                 "the learning's vision noise: geometric frames disturbed with this per-frame probability (sim_agent --noise; default 0)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--search-noise", o.search_noise,
                 "the policy search's vision noise: its candidates played through geometric frames disturbed so (default 0)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--keeper", o.eval_keeper,
                 "the final evaluations against a scripted keeper on the goal line: still, or following the ball at this "
                 "fraction of the top speed (0.25, 0.5, 1; learning: --keeper-curriculum's, search: no keeper)")
      ->check([](const std::string& v) { return vbrl::parse_keeper_level(v) ? "" : "still or a fraction in (0, 1]"; });
  app.add_option("--eval-keepers", o.eval_keepers,
                 "also evaluate the final table against each of these keepers (none, still, or a fraction in (0, 1]): "
                 "\"success_keeper\" {level: {d: rate}}, \"outcomes_keeper_d1\" {level: {outcome: episodes}}")
      ->delimiter(',')
      ->check([](const std::string& v) { return v == "none" || vbrl::parse_keeper_level(v) ? "" : "none, still or a fraction in (0, 1]"; });
  app.add_option("--trace-difficulty", o.trace_difficulty,
                 "with --trace, trace an evaluation of its own at this d instead of the d = 1 one (\"traced\": its success and outcomes)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--keeper-curriculum", o.keeper_curriculum,
                 "learn against scripted keepers of growing speed once the start curriculum is at its last stage, e.g. "
                 "none,still,0.25,0.5,1 (opponent_curriculum.h; default: no keeper while learning)");
  app.add_option("--keeper-advance-success", o.opponents.advance_success,
                 "the keeper curriculum's success over its window to move to the next keeper")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--keeper-window", o.opponents.window, "learning episodes the keeper curriculum judges a level on")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--keeper-replay", o.opponents.replay, "probability that a learning episode meets an earlier keeper level")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--trace", o.trace_path,
                 "write the final d = 1 evaluation's primitives to this CSV (sim_agent --trace's format: draw_paths, table1_log)");
  CLI11_PARSE(app, argc, argv);
  if (o.eval_lens_k1 != 0.0 && o.eval_look.empty()) {
    std::cerr << "learn_in_process: --eval-lens-k1 takes a lens out of the emulator's camera: give --eval-look too\n";
    return 2;
  }
  vbrl::LearnerConfig config = given.apply(vbrl::preset_config(preset));
  try {
    if (!states.empty()) config.states = vbrl::StateLayout::parse(states);
  } catch (const std::invalid_argument& e) {
    std::cerr << "learn_in_process: --states: " << e.what() << "\n";
    return 2;
  }

  vbrl::SimRobotConfig rc;
  rc.discretiser.layout = config.states;
  std::optional<vbrl::OpponentCurriculum> opponents;
  try {
    if (!o.keeper_curriculum.empty()) {
      o.opponents.levels = vbrl::parse_keeper_levels(o.keeper_curriculum);
      o.opponents.seed = config.seed;
      opponents.emplace(o.opponents);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "learn_in_process: --keeper-curriculum: " << e.what() << "\n";
    return 2;
  }
  vbrl::Learner learner(config);  // the chatter rule acts on evaluation episodes only
  const auto t0 = std::chrono::steady_clock::now();
  if (!o.table.empty()) {
    if (!load_table(learner, o.table)) return 2;
  } else {
    vbrl::SimRobotConfig learning_robot = rc;
    learning_robot.noise = o.learn_noise;
    vbrl::learn_in_process(learner, learning_robot, {o.episodes, o.robots, config.seed, o.learn_threads, opponents ? &*opponents : nullptr});
  }
  const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json out{{"config", vbrl::to_json(config)}, {"episodes", o.episodes}, {"robots", o.robots},
                     {"train_s", train_s}, {"stage", learner.curriculum().stage()}};
  if (o.learn_noise > 0) out["learn_noise"] = o.learn_noise;
  if (o.search_noise > 0) out["search_noise"] = o.search_noise;
  if (opponents) out["keeper_curriculum"] = opponents->to_json();
  if (o.search.tries > 0) search(learner, rc, o, out);
  rc.vision = vbrl::vision_mode(o.eval_look.empty() ? o.eval_vision : "render");
  rc.noise = o.eval_noise;
  rc.detector = o.eval_detector;
  if (!o.eval_look.empty()) {
    const vbrl::EmulatedCameraConfig camera = o.eval_look == "hard" ? vbrl::hard_camera() : vbrl::EmulatedCameraConfig{};
    rc.look = vbrl::emulated_camera_look(rc.camera, camera, o.eval_lens_k1);
    out["eval_look"] = {{"look", o.eval_look}, {"lens_k1", o.eval_lens_k1}};
  }
  if (rc.vision != vbrl::VisionMode::kGeometric) {
    out["eval_detector"] = {{"min_level", rc.detector.min_level}, {"min_margin", rc.detector.min_margin},
                             {"fit_heights", rc.detector.fit_heights}};
  }
  if (!o.eval_keeper.empty()) {
    rc.keeper = vbrl::parse_keeper_level(o.eval_keeper);
    out["eval_keeper"] = rc.keeper->name();
  }
  if (rc.vision != vbrl::VisionMode::kGeometric || rc.noise > 0) {
    out["eval_vision"] = vbrl::vision_mode_name(rc.vision);
    out["eval_noise"] = o.eval_noise;
  }
  vbrl::EvalTally d1;
  std::optional<vbrl::TraceCsvWriter> trace;
  vbrl::EvalTracer tracer;
  if (!o.trace_path.empty()) {
    try {
      trace.emplace(o.trace_path, config.states);
    } catch (const std::runtime_error& e) {
      std::cerr << "learn_in_process: --trace: " << e.what() << "\n";
      return 2;
    }
    tracer = [&trace](int j, const vbrl::PrimitiveTrace& t) { trace->write(j, "eval", t); };
  }
  const bool trace_d1 = o.trace_difficulty == 1.0;
  out["success"] = vbrl::evaluate_every_d(learner, rc, o.eval_starts, o.eval_seed, &d1, trace_d1 ? tracer : vbrl::EvalTracer{});
  if (tracer && !trace_d1) {
    vbrl::EvalTally traced;
    const double success = vbrl::evaluate(learner, rc, o.trace_difficulty, o.eval_starts, o.eval_seed, traced, tracer);
    out["traced"] = {{"d", o.trace_difficulty}, {"success", success}, {"outcomes", traced.outcomes}};
  }
  out["outcomes_d1"] = d1.outcomes;
  out["aligned_d1"] = d1.aligned;
  for (const std::string& level : o.eval_keepers) {
    rc.keeper = level == "none" ? std::nullopt : vbrl::parse_keeper_level(level);
    vbrl::EvalTally keeper_d1;
    out["success_keeper"][level] = vbrl::evaluate_every_d(learner, rc, o.eval_starts, o.eval_seed, &keeper_d1);
    out["outcomes_keeper_d1"][level] = keeper_d1.outcomes;
  }
  for (const std::string& decay : o.eval_loop_decays) {
    learner.set_loop_decay(std::stod(decay));
    out["success_loop_decay_" + decay] = vbrl::evaluate_every_d(learner, rc, o.eval_starts, o.eval_seed);
  }
  std::cout << out.dump() << "\n";
  return 0;
}
