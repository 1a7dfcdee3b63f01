// test_learn_in_process.cpp: the learn_in_process tool (trainer/learn_in_process.cpp), run as a
// user would: the same options give the same learned result and evaluation (every in-process
// comparison relies on it), with and without the policy search, and bad options are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "report/trace_csv.h"
#include "server/preset.h"
#include "server/store.h"
#include "tests/process.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;
using test::bin;
using test::last_json_line;
using test::read_file;
using test::run;

fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vbrl_test_lip_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// The tool run twice with the same options: both JSON results, from dir/a.out and dir/b.out.
std::pair<nlohmann::json, nlohmann::json> run_twice(const std::vector<std::string>& args, const fs::path& dir) {
  EXPECT_EQ(run(args, dir / "a.out"), 0);
  EXPECT_EQ(run(args, dir / "b.out"), 0);
  return {last_json_line(dir / "a.out"), last_json_line(dir / "b.out")};
}

TEST(LearnInProcess, SameOptionsGiveTheSameResult) {
  const fs::path dir = scratch_dir("watkins");
  const std::vector<std::string> args = {bin("learn_in_process"), "--episodes", "400", "--robots", "4",
                                         "--eval-starts", "40", "--seed", "5", "--states", "relative=1"};
  const auto [a, b] = run_twice(args, dir);
  EXPECT_EQ(a["success"], b["success"]);
  EXPECT_EQ(a["outcomes_d1"], b["outcomes_d1"]);
  EXPECT_EQ(a["stage"], b["stage"]);
  EXPECT_EQ(a["config"]["states"], "positions=3,orientations=3,touching=0,relative=1");
  EXPECT_GT(a["success"]["0"].get<double>(), 0.5);  // 400 LEM episodes master the easiest starts
  int ended = 0;
  for (const auto& [outcome, count] : a["outcomes_d1"].items()) ended += count.get<int>();
  EXPECT_EQ(ended, 40);
  // The d = 1 episodes that saw an aligned view, and their goals: a subset of the evaluation.
  EXPECT_EQ(a["aligned_d1"], b["aligned_d1"]);
  const int aligned = a["aligned_d1"]["episodes"], aligned_goals = a["aligned_d1"]["goals"];
  EXPECT_LE(aligned, 40);
  EXPECT_LE(aligned_goals, aligned);
  EXPECT_LE(aligned_goals, a["outcomes_d1"].value("goal", 0));
  // --eval-loop-decays evaluates the same table again: its own decay gives the same figures.
  std::vector<std::string> again = args;
  again.insert(again.end(), {"--eval-loop-decays", "0.9,1"});
  ASSERT_EQ(run(again, dir / "c.out"), 0);
  const nlohmann::json c = last_json_line(dir / "c.out");
  EXPECT_EQ(c["success"], a["success"]);
  EXPECT_EQ(c["success_loop_decay_0.9"], a["success"]);  // 0.9 is the default preset's decay
  ASSERT_TRUE(c["success_loop_decay_1"].is_object());
  EXPECT_EQ(c["success_loop_decay_1"].size(), 4u);
  // --search-tries refines the learned table (trainer/policy_search.h): deterministic too, on
  // any number of threads; the learned table's figures move to "learned_success".
  std::vector<std::string> searched = args;
  searched.insert(searched.end(), {"--search-tries", "30", "--search-starts", "12"});
  ASSERT_EQ(run(searched, dir / "s1.out"), 0);
  searched.insert(searched.end(), {"--search-threads", "1"});
  ASSERT_EQ(run(searched, dir / "s2.out"), 0);
  const nlohmann::json s1 = last_json_line(dir / "s1.out"), s2 = last_json_line(dir / "s2.out");
  EXPECT_EQ(s1["learned_success"], a["success"]);
  EXPECT_EQ(s1["success"], s2["success"]);
  EXPECT_EQ(s1["search"]["accepted"], s2["search"]["accepted"]);
  EXPECT_EQ(s1["search"]["starts"], 22);
  EXPECT_GE(s1["search"]["goals_after"].get<int>(), s1["search"]["goals_before"].get<int>());
  EXPECT_NE(run({bin("learn_in_process"), "--search-starts", "3"}, dir / "bad_starts.out"), 0);
  EXPECT_EQ(run({bin("learn_in_process"), "--states", "positions=4"}, dir / "bad.out"), 2);
  EXPECT_NE(run({bin("learn_in_process"), "--eval-loop-decays", "0.9,2"}, dir / "bad_decay.out"), 0);
  fs::remove_all(dir);
}

// --preset rich learns as qserver --preset rich does: SARSA(lambda) on the bearing=6,walls=1 states,
// as deterministic as Watkins' Q(lambda); --states still overrides the preset's layout.
// --trace writes the final d = 1 evaluation in sim_agent --trace's format: the report tools'
// reader takes it, one episode per start, and its goals are the evaluation's. --learn-threads
// changes nothing of the result.
TEST(LearnInProcess, TraceHoldsTheD1EvaluationAndThreadsChangeNothing) {
  const fs::path dir = scratch_dir("trace");
  const std::vector<std::string> args = {bin("learn_in_process"), "--episodes", "300", "--robots", "4",
                                         "--eval-starts", "30", "--seed", "3", "--preset", "rich"};
  std::vector<std::string> traced = args;
  traced.insert(traced.end(), {"--trace", (dir / "d1.csv").string(), "--learn-threads", "2"});
  ASSERT_EQ(run(args, dir / "a.out"), 0);
  ASSERT_EQ(run(traced, dir / "b.out"), 0);
  nlohmann::json a = last_json_line(dir / "a.out"), b = last_json_line(dir / "b.out");
  a.erase("train_s");
  b.erase("train_s");
  EXPECT_EQ(a, b);
  const auto episodes = report::read_trace((dir / "d1.csv").string());
  ASSERT_EQ(episodes.size(), 30u);
  int goals = 0;
  for (const auto& [id, episode] : episodes) {
    EXPECT_EQ(episode.agent, "eval");
    goals += episode.goal();
  }
  EXPECT_EQ(goals, a["outcomes_d1"].value("goal", 0));
  EXPECT_NE(run({bin("learn_in_process"), "--episodes", "10", "--eval-starts", "1", "--trace", "/nonexistent-dir/d1.csv"},
                dir / "c.out"), 0);
  fs::remove_all(dir);
}

TEST(LearnInProcess, PresetRichIsSarsaOnBearingSectors) {
  const fs::path dir = scratch_dir("rich");
  const std::vector<std::string> args = {bin("learn_in_process"), "--preset", "rich", "--episodes", "400",
                                         "--robots", "4", "--eval-starts", "40", "--seed", "5"};
  const auto [a, b] = run_twice(args, dir);
  EXPECT_EQ(a["success"], b["success"]);
  EXPECT_EQ(a["config"]["sarsa"], true);
  EXPECT_EQ(a["config"]["lambda"], 0.95);
  EXPECT_EQ(a["config"]["gamma"], 0.95);
  EXPECT_EQ(a["config"]["state_count"], 2640);
  EXPECT_GT(a["success"]["0"].get<double>(), 0.5);
  std::vector<std::string> paper_states = args;
  paper_states.insert(paper_states.end(), {"--states", "paper"});
  ASSERT_EQ(run(paper_states, dir / "c.out"), 0);
  EXPECT_EQ(last_json_line(dir / "c.out")["config"]["state_count"], 319);
  EXPECT_NE(run({bin("learn_in_process"), "--preset", "nope"}, dir / "bad.out"), 0);
  fs::remove_all(dir);
}

// --eval-vision render --eval-noise P: learning (geometric, noise-free) is unchanged, the final
// evaluations draw and segment disturbed frames, seeded like the rest: twice the same result.
TEST(LearnInProcess, EvaluationThroughNoisyDrawnFramesLearnsTheSameAndRepeats) {
  const fs::path dir = scratch_dir("eval_vision");
  const std::vector<std::string> args = {bin("learn_in_process"), "--preset", "rich", "--episodes", "200",
                                         "--robots", "4", "--eval-starts", "8", "--seed", "2"};
  std::vector<std::string> noisy = args;
  noisy.insert(noisy.end(), {"--eval-vision", "render", "--eval-noise", "0.3"});
  ASSERT_EQ(run(args, dir / "clean.out"), 0);
  const auto [a, b] = run_twice(noisy, dir);
  const nlohmann::json clean = last_json_line(dir / "clean.out");
  EXPECT_FALSE(clean.contains("eval_vision"));
  EXPECT_EQ(a["eval_vision"], "render");
  EXPECT_EQ(a["eval_noise"], 0.3);
  EXPECT_EQ(a["config"], clean["config"]);
  EXPECT_EQ(a["stage"], clean["stage"]);
  EXPECT_EQ(a["success"], b["success"]);
  EXPECT_EQ(a["outcomes_d1"], b["outcomes_d1"]);
  EXPECT_NE(run({bin("learn_in_process"), "--episodes", "10", "--eval-vision", "fisheye"}, dir / "bad.out"), 0);
  EXPECT_NE(run({bin("learn_in_process"), "--episodes", "10", "--eval-noise", "1.5"}, dir / "bad2.out"), 0);
  fs::remove_all(dir);
}

// --table evaluates a stored table instead of learning one, here through robot_emulator's hard
// camera with real_agent's options: twice the same, the options written out. A store of another layout, a lens without a look and an unknown look are refused.
TEST(LearnInProcess, AStoredTableEvaluatedThroughTheEmulatorsCameraRepeats) {
  const fs::path dir = scratch_dir("table_look");
  const std::string store = (dir / "table.sqlite").string();
  {
    Checkpoint c;  // the paper's layout, beyond's
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> value(0.0, 0.5);
    for (int s = 0; s < c.q.rows(); ++s)
      for (int a = 0; a < c.q.cols(); ++a) c.q(s, a) = value(rng);
    c.config = to_json(preset_config("beyond"));
    Store(store).save_checkpoint(c);
  }
  const std::vector<std::string> args = {bin("learn_in_process"), "--table", store, "--eval-starts", "3", "--eval-look", "hard",
                                         "--eval-min-level", "60", "--eval-min-margin", "45", "--eval-fit-heights", "true"};
  const auto [a, b] = run_twice(args, dir);
  EXPECT_EQ(a["success"], b["success"]);
  EXPECT_EQ(a["outcomes_d1"], b["outcomes_d1"]);
  EXPECT_EQ(a["eval_vision"], "render");
  EXPECT_EQ(a["eval_look"]["look"], "hard");
  EXPECT_EQ(a["eval_detector"]["min_level"], 60);
  EXPECT_EQ(a["eval_detector"]["fit_heights"], true);
  int ended = 0;
  for (const auto& [outcome, count] : a["outcomes_d1"].items()) ended += count.get<int>();
  EXPECT_EQ(ended, 3);
  EXPECT_EQ(run({bin("learn_in_process"), "--table", store, "--preset", "rich", "--eval-starts", "4"}, dir / "layout.out"), 2);
  EXPECT_NE(read_file(dir / "layout.out").find("its layout is paper"), std::string::npos) << read_file(dir / "layout.out");
  EXPECT_EQ(run({bin("learn_in_process"), "--table", store, "--eval-lens-k1", "-0.12"}, dir / "lens.out"), 2);
  EXPECT_NE(run({bin("learn_in_process"), "--table", store, "--eval-look", "fisheye"}, dir / "look.out"), 0);
  EXPECT_NE(run({bin("learn_in_process"), "--table", (dir / "missing.sqlite").string()}, dir / "missing.out"), 0);
  fs::remove_all(dir);
}

// rich-far-gate (gate=2) with --learn-noise and --search-noise: learning and the search see disturbed
// geometric frames, seeded like the rest, so twice the same result; the options are written out.
TEST(LearnInProcess, GatedMemoryLearningUnderNoiseRepeats) {
  const fs::path dir = scratch_dir("gate_noise");
  const std::vector<std::string> args = {bin("learn_in_process"), "--preset", "rich-far-gate",
                                         "--episodes", "300", "--robots", "4", "--eval-starts", "12", "--seed", "3"};
  std::vector<std::string> noisy = args;
  noisy.insert(noisy.end(), {"--learn-noise", "0.4", "--search-tries", "10", "--search-starts", "12", "--search-noise", "0.4"});
  ASSERT_EQ(run(args, dir / "clean.out"), 0);
  const auto [a, b] = run_twice(noisy, dir);
  const nlohmann::json clean = last_json_line(dir / "clean.out");
  EXPECT_EQ(a["config"]["states"], "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,gate=2");
  EXPECT_EQ(a["learn_noise"], 0.4);
  EXPECT_EQ(a["search_noise"], 0.4);
  EXPECT_FALSE(clean.contains("learn_noise"));
  EXPECT_EQ(a["learned_success"], b["learned_success"]);
  for (const char* count : {"accepted", "goals_before", "goals_after", "primitives"}) EXPECT_EQ(a["search"][count], b["search"][count]);
  EXPECT_EQ(a["success"], b["success"]);
  EXPECT_EQ(a["outcomes_d1"], b["outcomes_d1"]);
  EXPECT_NE(run({bin("learn_in_process"), "--episodes", "10", "--learn-noise", "-0.1"}, dir / "bad.out"), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vbrl
