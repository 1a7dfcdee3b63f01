// test_crash.cpp: crash safety (issue 19, item 1). qserver is killed with SIGKILL 200 times at
// random moments while four simulated robots learn (tests/kill_loop.h); every restart must open
// its store, each kill must lose at most about one checkpoint period of learning, and the
// table learned through all the kills must be as good as that of an unkilled run of the same
// number of learning episodes. Domains 60-69. And qserver stopped by SIGTERM at the same moment
// as its agents, 30 times: every stop exits 0 with its last checkpoint stored (domain 133).
#include <gtest/gtest.h>

#include <signal.h>

#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "tests/kill_loop.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// Greedy success at d = 0.3 on 200 fixed starts, against the server on `domain`.
double eval_success(int domain, const fs::path& out) {
  EXPECT_EQ(run({bin("sim_agent"), "--domain", std::to_string(domain), "--eval", "--difficulty", "0.3", "--episodes", "200", "--count", "8",
                 "--seed", "2026", "--json"},
                out, 300s),
            0)
      << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false).value("success_rate", -1.0);
}

std::int64_t learn_episodes(const fs::path& store) {
  const std::optional<Checkpoint> c = Store(store.string(), Store::Mode::kReadOnly).load_checkpoint();
  return c ? c->counters.at("learn_episodes").get<std::int64_t>() : 0;
}

// Greedy success at d = 0.3 of a table learned without kills: `episodes` learning episodes of
// `robots` robots, qserver and sim_agent on seed `seed`, on `domain`.
double unkilled_success(int domain, int seed, int robots, std::int64_t episodes) {
  const fs::path dir = temp_dir("crash-unkilled-" + std::to_string(seed));
  Process server({bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string(), "--seed", std::to_string(seed)},
                 dir / "qserver.out");
  EXPECT_EQ(run({bin("sim_agent"), "--domain", std::to_string(domain), "--count", std::to_string(robots), "--episodes",
                 std::to_string(episodes), "--seed", std::to_string(seed)},
                dir / "learn.out", 300s),
            0)
      << read_file(dir / "learn.out");
  const double success = eval_success(domain, dir / "eval.out");
  EXPECT_EQ(server.stop(), 0) << server.output();
  return success;
}

TEST(Crash, KillsDuringLearningLoseAtMostACheckpointPeriodEachAndLearningGoesOn) {
  KillLoopConfig config;
  config.domain = 60;
  config.dir = temp_dir("crash");
  if (const char* kills = std::getenv("VBRL_CRASH_KILLS")) config.kills = std::atoi(kills);
  const KillLoopResult result = run_kill_loop(config);  // throws if a restart did not open its store

  std::vector<double> updates_lost, seconds_lost;
  std::size_t came_up = 0;
  for (const KillSample& s : result.samples) {
    came_up += s.came_up;
    seconds_lost.push_back(s.seconds_lost);
    if (!s.updates_lost) continue;
    updates_lost.push_back(double(*s.updates_lost));
  }
  const auto [updates_median, updates_max] = median_and_max(updates_lost);
  const auto [seconds_median, seconds_max] = median_and_max(seconds_lost);
  std::cout << result.samples.size() << " kills survived (" << result.samples.size() - came_up << " while starting), " << updates_lost.size() << " with the counter asked just before: updates lost per kill median "
            << updates_median << " max " << updates_max << "; seconds of learning lost per kill median " << seconds_median << " max "
            << seconds_max << " (checkpoint period " << config.checkpoint_period_s << " s); " << result.stored_updates << " updates kept\n";
  EXPECT_EQ(result.samples.size(), std::size_t(config.kills));
  EXPECT_GE(came_up, result.samples.size() / 2) << "too few kills came after the server had opened its store";
  EXPECT_GE(updates_lost.size(), result.samples.size() / 2) << "the server answered before too few kills";
  // The bound is a time: a checkpoint period, plus one checkpoint's write and the tick's
  // lateness, which a loaded machine stretches (2 cores shared with builds: up to 0.8 s seen
  // in 1000 kills at a 0.1 s period). The typical kill loses about one period; none loses more
  // than qserver's default bound, 1 s.
  EXPECT_LE(seconds_median, 2 * config.checkpoint_period_s);
  EXPECT_LE(seconds_max, 1.0);
  EXPECT_GT(result.stored_updates, 0);

  // The table learned through the kills, evaluated, against unkilled runs of as many learning
  // episodes (the ones the store kept), on three seeds.
  const std::int64_t episodes = learn_episodes(config.dir / "vbrl.sqlite");
  ASSERT_GT(episodes, 0);
  double killed_success = 0;
  {
    Process server(kill_loop_server_args(config), config.dir / "qserver-final.out");
    killed_success = eval_success(config.domain, config.dir / "eval-killed.out");
    EXPECT_EQ(server.stop(), 0) << server.output();
  }
  std::vector<double> unkilled;
  for (int seed = 1; seed <= 3; ++seed) unkilled.push_back(unkilled_success(config.domain + seed, seed, config.robots, episodes));
  const double unkilled_mean = (unkilled[0] + unkilled[1] + unkilled[2]) / 3;
  std::cout << episodes << " learning episodes kept: greedy success at d = 0.3 " << killed_success << " through the kills; unkilled, seeds 1-3: "
            << unkilled[0] << " " << unkilled[1] << " " << unkilled[2] << " (mean " << unkilled_mean << ")\n";
  // Noise: at about 800 episodes one learning run's success at d = 0.3 spreads with an sd of
  // about 0.08 over seeds (0.64-0.87 over seeds 1-6 at 810 episodes, 200 starts each), so the
  // killed run against the mean of three has an sd of about 0.09; 0.25 is 2.7 of them. A run
  // a quarter as long scores about 0.39 (0.21-0.52 over seeds 1-6 at 200 episodes): lost
  // learning fails the test.
  EXPECT_GE(killed_success, unkilled_mean - 0.25);
}

// qserver and a sim_agent of 8 robots stopped by SIGTERM at the same moment (as a service
// manager stops both): the agents' leaving (instances unregistered, readers and writers gone)
// fires the server's listeners while it shuts down, which must stop them before what they use
// goes away. Every stop must exit 0 (it crashed with SIGSEGV about 1 in 3 before), and store
// the learning the server had answered when it was told to stop.
TEST(Crash, SimultaneousSigtermOfServerAndAgentsExitsCleanlyWithItsLastCheckpoint) {
  constexpr int kDomain = 133;
  const int runs = std::getenv("VBRL_SIGTERM_RUNS") ? std::atoi(std::getenv("VBRL_SIGTERM_RUNS")) : 30;
  const fs::path dir = temp_dir("sigterm");
  StatusClient client(kDomain);
  int clean = 0;
  for (int run = 0; run < runs; ++run) {
    const fs::path store = dir / ("run-" + std::to_string(run) + ".sqlite");
    Process server({bin("qserver"), "--domain", std::to_string(kDomain), "--store", store.string(), "--progress", "60"},
                   dir / "qserver.out");
    Process agents({bin("sim_agent"), "--domain", std::to_string(kDomain), "--count", "8", "--episodes", "100000", "--seed",
                    std::to_string(run + 1), "--connect-timeout", "60"},
                   dir / "agents.out");
    ASSERT_TRUE(server.started() && agents.started());
    // The robots learning in full swing: the server has answered, and goes on for a second.
    std::optional<std::int64_t> updates;
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (!(updates && *updates > 0) && std::chrono::steady_clock::now() < deadline) {
      updates = client.updates(100ms);
      std::this_thread::sleep_for(50ms);
    }
    ASSERT_TRUE(updates && *updates > 0) << "run " << run << ": the server never answered\n" << server.output() << agents.output();
    std::this_thread::sleep_for(1s);
    const std::optional<std::int64_t> answered = client.updates(1s);
    ASSERT_TRUE(answered) << "run " << run << ": no status before the stop\n" << server.output();
    ::kill(server.pid(), SIGTERM);
    ::kill(agents.pid(), SIGTERM);
    const int server_exit = server.wait(30s);
    const int agents_exit = agents.wait(30s);
    EXPECT_EQ(server_exit, 0) << "run " << run << ": qserver died (-1: by a signal) stopping with its agents\n" << server.output();
    EXPECT_EQ(agents_exit, 0) << "run " << run << ": sim_agent\n" << agents.output();
    const auto [stored_updates, stored_at] = stored_progress(store);  // throws when the store cannot be opened
    EXPECT_GE(stored_updates, *answered) << "run " << run << ": the last checkpoint lacks updates answered before the stop";
    clean += server_exit == 0;
  }
  std::cout << clean << " of " << runs << " simultaneous stops exited cleanly\n";
}

}  // namespace
}  // namespace vbrl::test
