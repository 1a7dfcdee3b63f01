// bench_sim: how fast one SimRobot simulates, in action primitives (1/30 s of simulated
// time) per second of wall time on one thread, in geometric and in render vision mode. Each
// iteration executes one uniformly random action (repeated until the state changes or the
// cap, as sim_agent does); an ended episode restarts at sample_start(1.0). No DDS, no
// server: the robot side's ceiling. Run by deploy/bench.sh (rows: sim.*).
// The geometric primitive's two halves are also timed apart on one recorded stretch of play
// (the same random actions, each held 3 primitives): the physics alone (SimWorld::step: four
// exact-arc substeps, the ball contact, the end rules) and the camera alone
// (geometric_features() of each recorded pose and ball, the camera placed with the heading
// pair the physics carried, as SimBody places it), each in primitives per second.
// Every figure comes twice: per second of wall time (the rows the earlier runs printed) and
// per second of the thread's CPU time (rows *_per_cpu_s), which a shared, loaded machine
// does not halve: the target of issue 31 (5 M geometric primitives/s on one core) is read there.
#include <CLI/CLI.hpp>
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "bench/bench_rows.h"
#include "common/random_draws.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/sim_robot.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl::bench {
namespace {

constexpr std::uint64_t kSeed = 7;

void BM_SimRobot(benchmark::State& state) {
  SimRobotConfig config;
  config.vision = state.range(0) ? VisionMode::kRender : VisionMode::kGeometric;
  SimRobot robot(config);
  std::mt19937_64 rng(kSeed);
  std::uint64_t episode = 0;
  robot.begin_episode(sample_start(1.0, rng), ++episode);
  std::int64_t primitives = 0, episodes = 0;
  for (auto _ : state) {
    const ActionResult r = robot.execute(index_draw(rng, kNumActions));
    primitives += r.primitives;
    if (r.terminated || r.truncated) {
      robot.begin_episode(sample_start(1.0, rng), ++episode);
      ++episodes;
    }
  }
  state.counters["primitives_per_s"] = benchmark::Counter(double(primitives), benchmark::Counter::kIsRate);
  state.counters["primitives_per_iteration"] = benchmark::Counter(double(primitives), benchmark::Counter::kAvgIterations);
  state.counters["episodes"] = double(episodes);
}

// One recorded stretch of play: the command of every primitive and the scene after it.
struct Recording {
  std::vector<StartConfig> starts;       // one per episode, in order
  std::vector<WheelCommand> commands;    // per primitive
  std::vector<bool> episode_ends;        // per primitive: the world ended after it
  std::vector<RobotPose> poses;          // per primitive, after it
  std::vector<HeadingTrig> headings;     // per primitive: the pose's heading pair as the physics carried it
  std::vector<double> ball_x, ball_y;
};

const Recording& recording() {
  static const Recording r = [] {
    constexpr int kPrimitives = 200000, kHold = 3;
    Recording rec;
    std::mt19937_64 rng(kSeed);
    SimWorld world;
    rec.starts.push_back(sample_start(1.0, rng));
    world.reset(rec.starts.back());
    WheelCommand command = wheel_command(0);
    for (int i = 0; i < kPrimitives; ++i) {
      if (i % kHold == 0) command = wheel_command(index_draw(rng, kNumActions));
      const bool ended = world.step(command) != Outcome::kRunning;
      rec.commands.push_back(command);
      rec.episode_ends.push_back(ended);
      rec.poses.push_back(world.robot());
      rec.headings.push_back(world.robot_trig());
      rec.ball_x.push_back(world.ball_x());
      rec.ball_y.push_back(world.ball_y());
      if (ended) {
        rec.starts.push_back(sample_start(1.0, rng));
        world.reset(rec.starts.back());
      }
    }
    return rec;
  }();
  return r;
}

void BM_Physics(benchmark::State& state) {
  const Recording& rec = recording();
  SimWorld world;
  std::size_t i = 0, episode = 0;
  world.reset(rec.starts[0]);
  double checksum = 0;
  for (auto _ : state) {
    world.step(rec.commands[i]);
    if (rec.episode_ends[i]) world.reset(rec.starts[++episode]);
    if (++i == rec.commands.size()) {
      i = episode = 0;
      checksum += world.robot().x;
      world.reset(rec.starts[0]);
    }
  }
  benchmark::DoNotOptimize(checksum);
  state.counters["primitives_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Camera(benchmark::State& state) {
  const Recording& rec = recording();
  const SimRobotConfig config;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(geometric_features(CameraView(config.camera, rec.poses[i], rec.headings[i]), rec.ball_x[i], rec.ball_y[i]));
    if (++i == rec.poses.size()) i = 0;
  }
  state.counters["primitives_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void register_all() {
  benchmark::RegisterBenchmark("sim_physics_only", BM_Physics)->UseRealTime()->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark("sim_camera_only", BM_Camera)->UseRealTime()->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark("sim_robot_geometric", BM_SimRobot)->Arg(0)->UseRealTime()->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("sim_robot_render", BM_SimRobot)->Arg(1)->UseRealTime()->Unit(benchmark::kMicrosecond);
}

// Primitives per second of the benchmark thread's CPU time: primitives per iteration over the
// CPU time per iteration (in the run's time unit, hence the multiplier).
double primitives_per_cpu_s(const KeepingReporter& runs, const std::string& name, double primitives_per_iteration) {
  const benchmark::BenchmarkReporter::Run& run = runs.run(name);
  return primitives_per_iteration / (run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit));
}

void write_rows(const KeepingReporter& runs, const RowFile& rows) {
  const char* how = "SimRobot::execute, random actions, restarts at d = 1, one thread";
  rows.add("sim.geometric_primitives_per_s", runs.counter("sim_robot_geometric/0/real_time", "primitives_per_s"), "primitives/s", how);
  rows.add("sim.physics_primitives_per_s", runs.counter("sim_physics_only/real_time", "primitives_per_s"), "primitives/s",
           "SimWorld::step alone (4 substeps, contact, end rules) on a recorded stretch of random play, each action held "
           "3 primitives, restarts at d = 1, one thread");
  rows.add("sim.camera_primitives_per_s", runs.counter("sim_camera_only/real_time", "primitives_per_s"), "primitives/s",
           "geometric_features() alone (the camera's projection, clipping and moments) of each pose of the same recording, "
           "one thread");
  rows.add("sim.render_primitives_per_s", runs.counter("sim_robot_render/1/real_time", "primitives_per_s"), "primitives/s",
           std::string(how) + ", 320x240 render + detect (and the geometric ground truth) per primitive; from d = 1 the "
                              "ball or goal is often out of view, so frames cost less than vision.* ones");
  const char* per_cpu = ", per second of the thread's CPU time (the one-core figure on a shared machine)";
  rows.add("sim.geometric_primitives_per_cpu_s",
           primitives_per_cpu_s(runs, "sim_robot_geometric/0/real_time",
                                runs.counter("sim_robot_geometric/0/real_time", "primitives_per_iteration")),
           "primitives/s", std::string(how) + per_cpu);
  rows.add("sim.physics_primitives_per_cpu_s", primitives_per_cpu_s(runs, "sim_physics_only/real_time", 1.0), "primitives/s",
           std::string("SimWorld::step alone, as sim.physics_primitives_per_s") + per_cpu);
  rows.add("sim.camera_primitives_per_cpu_s", primitives_per_cpu_s(runs, "sim_camera_only/real_time", 1.0), "primitives/s",
           std::string("geometric_features() alone, as sim.camera_primitives_per_s") + per_cpu);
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
