// kill_bench: crash safety in figures. Kills qserver with SIGKILL --kills times at random
// moments while simulated robots learn, restarting it on its store each time (tests/kill_loop.h),
// and prints the learning lost per kill (updates and seconds: median and max). Then times the
// two halves of one checkpoint in process, for the paper's and the rich layout: the copy of the
// learner's state, which holds the answer path's mutex, and the write to SQLite, which does not.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <random>

#include "bench/bench_rows.h"
#include "common/cli_checks.h"
#include "common/random_draws.h"
#include "server/learner.h"
#include "server/preset.h"
#include "server/store.h"
#include "tests/kill_loop.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

void kill_rows(const vbrl::test::KillLoopConfig& config, const vbrl::bench::RowFile& rows) {
  const vbrl::test::KillLoopResult result = vbrl::test::run_kill_loop(config);
  std::vector<double> updates, seconds;
  int starting = 0;
  for (const auto& s : result.samples) {
    starting += !s.came_up;
    seconds.push_back(s.seconds_lost);
    if (s.updates_lost) updates.push_back(double(*s.updates_lost));
  }
  const auto [u_median, u_max] = vbrl::test::median_and_max(updates);
  const auto [s_median, s_max] = vbrl::test::median_and_max(seconds);
  const std::string how = "qserver --checkpoint-period " + std::to_string(config.checkpoint_period_s) + ", SIGKILL after " +
                          std::to_string(config.min_up_s) + ".." + std::to_string(config.max_up_s) + " s up, " +
                          std::to_string(config.robots) + " learning robots riding through";
  rows.add("kill.kills_survived", double(result.samples.size()), "kills",
           how + "; no restart failed to open its store; " + std::to_string(starting) + " kills came while a server was starting");
  rows.add("kill.updates_lost_median", u_median, "updates", "updates counter asked just before the kill - stored; " +
                                                                std::to_string(updates.size()) + " kills with an answer");
  rows.add("kill.updates_lost_max", u_max, "updates", "same kills");
  rows.add("kill.seconds_lost_median", s_median, "s", "kill time - the stored checkpoint's time (or the server's start)");
  rows.add("kill.seconds_lost_p99", vbrl::test::quantile(seconds, 0.99), "s", "same kills");
  rows.add("kill.seconds_lost_max", s_max, "s", "same kills; the bound is the checkpoint period plus one write, and CPU starvation");
  rows.add("kill.updates_kept", double(result.stored_updates), "updates", "in the store after the last kill");
}

// A checkpoint's cost after `changed` values moved since the last one (about what a second of
// learning with four robots touches), on a table with every value set.
void checkpoint_rows(const std::string& preset, const fs::path& dir, const vbrl::bench::RowFile& rows) {
  constexpr int kChanged = 500, kCheckpoints = 100;
  vbrl::Learner learner(vbrl::preset_config(preset));
  std::mt19937_64 rng(1);
  vbrl::QValues q(learner.table().states(), vbrl::kNumActions);
  for (Eigen::Index i = 0; i < q.size(); ++i) q.data()[i] = vbrl::unit_draw(rng);
  vbrl::Store store((dir / ("checkpoint-" + preset + ".sqlite")).string());
  std::vector<double> copy_ms, write_ms;
  double full_ms = 0;
  for (int i = 0; i <= kCheckpoints; ++i) {
    for (int k = 0; k < kChanged; ++k) q.data()[vbrl::index_draw(rng, int(q.size()))] = vbrl::unit_draw(rng);
    learner.replace_table(q);
    auto start = Clock::now();
    const vbrl::Checkpoint c = learner.checkpoint();
    const double copied = ms_since(start);
    start = Clock::now();
    store.save_checkpoint(c);
    if (i == 0) {
      full_ms = ms_since(start);  // the first save of a Store rewrites every row
      continue;
    }
    copy_ms.push_back(copied);
    write_ms.push_back(ms_since(start));
  }
  const auto [c_median, c_max] = vbrl::test::median_and_max(copy_ms);
  const auto [w_median, w_max] = vbrl::test::median_and_max(write_ms);
  const std::string what = "preset " + preset + ", " + std::to_string(learner.table().states()) + " states, " +
                           std::to_string(kCheckpoints) + " checkpoints " + std::to_string(kChanged) + " changed values apart";
  rows.add("kill.checkpoint_copy_ms_median_" + preset, c_median, "ms", what + ": Learner::checkpoint(), under the answer path's mutex");
  rows.add("kill.checkpoint_copy_ms_max_" + preset, c_max, "ms", "same");
  rows.add("kill.checkpoint_write_ms_median_" + preset, w_median, "ms",
           what + ": Store::save_checkpoint (changed rows), outside the mutex; WAL, synchronous=NORMAL");
  rows.add("kill.checkpoint_write_ms_max_" + preset, w_max, "ms", "same");
  rows.add("kill.checkpoint_write_ms_full_" + preset, full_ms, "ms", "the first save after start, every row written");
}

}  // namespace

int main(int argc, char** argv) {
  vbrl::test::KillLoopConfig config;
  config.kills = 1000;
  std::string rows_path;
  std::string work = fs::temp_directory_path() / ("vbrl-kill-bench-" + std::to_string(::getpid()));
  CLI::App app{"kill_bench: learning lost per SIGKILL of qserver, and the cost of a checkpoint"};
  app.add_option("--domain", config.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--kills", config.kills, "kills")->check(CLI::Range(1, 100000));
  app.add_option("--checkpoint-period", config.checkpoint_period_s, "qserver --checkpoint-period, s")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::Range(0.01, 3600.0));
  app.add_option("--min-up", config.min_up_s, "shortest server life, s")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.05, 3600.0));
  app.add_option("--max-up", config.max_up_s, "longest server life, s")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.05, 3600.0));
  app.add_option("--robots", config.robots, "learning robots (sim_agent --count)")->check(CLI::Range(1, 64));
  app.add_option("--dir", work, "work directory (store and logs; created)");
  app.add_option("--rows", rows_path, "rows file for deploy/bench.sh");
  CLI11_PARSE(app, argc, argv);
  if (config.max_up_s < config.min_up_s) {
    std::cerr << "kill_bench: --max-up must be at least --min-up\n";
    return 2;
  }
  try {
    config.dir = work;
    fs::create_directories(config.dir);
    const vbrl::bench::RowFile rows(rows_path);
    checkpoint_rows("beyond", config.dir, rows);
    checkpoint_rows("rich", config.dir, rows);
    kill_rows(config, rows);
  } catch (const std::exception& e) {
    std::cerr << "kill_bench: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
