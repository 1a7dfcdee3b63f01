// bench_sim: how fast one SimRobot simulates, in action primitives (1/30 s of simulated
// time) per second of wall time on one thread, in geometric and in render vision mode. Each
// iteration executes one uniformly random action (repeated until the state changes or the
// cap, as sim_agent does); an ended episode restarts at sample_start(1.0). No DDS, no
// server: the robot side's ceiling. Run by deploy/bench.sh (rows: sim.*).
#include <CLI/CLI.hpp>
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <random>

#include "bench/bench_rows.h"
#include "robot_agent/sim_robot.h"

namespace vbrl::bench {
namespace {

constexpr std::uint64_t kSeed = 7;

void BM_SimRobot(benchmark::State& state) {
  SimRobotConfig config;
  config.vision = state.range(0) ? VisionMode::kRender : VisionMode::kGeometric;
  SimRobot robot(config);
  std::mt19937_64 rng(kSeed);
  std::uniform_int_distribution<int> random_action(0, kNumActions - 1);
  std::uint64_t episode = 0;
  robot.begin_episode(sample_start(1.0, rng), ++episode);
  std::int64_t primitives = 0, episodes = 0;
  for (auto _ : state) {
    const ActionResult r = robot.execute(random_action(rng));
    primitives += r.primitives;
    if (r.terminated || r.truncated) {
      robot.begin_episode(sample_start(1.0, rng), ++episode);
      ++episodes;
    }
  }
  state.counters["primitives_per_s"] = benchmark::Counter(double(primitives), benchmark::Counter::kIsRate);
  state.counters["episodes"] = double(episodes);
}

void register_all() {
  benchmark::RegisterBenchmark("sim_robot_geometric", BM_SimRobot)->Arg(0)->UseRealTime()->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("sim_robot_render", BM_SimRobot)->Arg(1)->UseRealTime()->Unit(benchmark::kMicrosecond);
}

void write_rows(const KeepingReporter& runs, const RowFile& rows) {
  const char* how = "SimRobot::execute, random actions, restarts at d = 1, one thread";
  rows.add("sim.geometric_primitives_per_s", runs.counter("sim_robot_geometric/0/real_time", "primitives_per_s"), "primitives/s", how);
  rows.add("sim.render_primitives_per_s", runs.counter("sim_robot_render/1/real_time", "primitives_per_s"), "primitives/s",
           std::string(how) + ", 320x240 render + detect (and the geometric ground truth) per primitive; from d = 1 the "
                              "ball or goal is often out of view, so frames cost less than vision.* ones");
}

}  // namespace
}  // namespace vbrl::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::string rows_path;
  CLI::App app{"bench_sim: simulated action primitives per second, geometric and render vision"};
  app.add_option("--rows", rows_path, "append the figures as rows for deploy/bench.sh to this file");
  CLI11_PARSE(app, argc, argv);
  cv::setNumThreads(0);
  vbrl::bench::register_all();
  return vbrl::bench::run_and_write_rows("bench_sim", rows_path, vbrl::bench::write_rows);
}
