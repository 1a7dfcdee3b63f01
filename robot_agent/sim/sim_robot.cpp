// sim_robot.cpp: the simulated body under the action repeater, counted against the truth.
#include "robot_agent/sim/sim_robot.h"

namespace vbrl {

namespace {
// The robot's odometry is its own wheel kinematics: the simulated motors' speed.
SimRobotConfig with_odometry(SimRobotConfig config) {
  config.discretiser.odometry.wheel_speed = config.physics.wheel_speed;
  return config;
}
}  // namespace

SimRobot::SimRobot(const SimRobotConfig& config)
    : config_(with_odometry(config)),
      body_(config_),
      repeater_(config_.discretiser, config_.camera, config_.repeat_cap) {}

int SimRobot::begin_episode(const StartConfig& start, std::uint64_t noise_seed) {
  const int state = repeater_.begin(body_.reset(start, noise_seed).features);
  count(state);
  return state;
}

ActionResult SimRobot::execute(int action) {
  return repeater_.execute(body_, action, [&](int state) {
    count(state);
    if (!tracer_) return;
    const SimWorld& w = body_.world();
    const int truth = body_.sees_differently() ? body_.true_state() : state;
    tracer_({w.primitives(), action, state, truth, w.robot(), w.ball_x(), w.ball_y()});
  });
}

void SimRobot::count(int state) {
  ++stats_.frames;
  stats_.misdetected += body_.sees_differently() && state != body_.true_state();
}

void SimRobot::restore(const Snapshot& s) {
  body_.restore(s.body);
  repeater_ = s.repeater;
}

}  // namespace vbrl
