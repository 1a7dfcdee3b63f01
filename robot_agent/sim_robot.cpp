// sim_robot.cpp: observe (render/detect or project, discretise) and the repeated primitive.
#include "robot_agent/sim_robot.h"

#include "robot_agent/geometric_camera.h"
#include "common/vision_noise.h"

namespace vbrl {

const char* vision_mode_name(VisionMode m) { return m == VisionMode::kRender ? "render" : "geometric"; }

namespace {
// The robot's odometry is its own wheel kinematics: the simulated motors' speed.
SimRobotConfig with_odometry(SimRobotConfig config) {
  config.discretiser.odometry.wheel_speed = config.physics.wheel_speed;
  return config;
}
}  // namespace

SimRobot::SimRobot(const SimRobotConfig& config)
    : config_(with_odometry(config)),
      world_(config.physics),
      discretiser_(config_.discretiser, config.camera),
      truth_discretiser_(config_.discretiser, config.camera) {
  if (config_.vision == VisionMode::kRender) renderer_ = std::make_unique<CameraRenderer>(config_.camera);
}

int SimRobot::begin_episode(const StartConfig& start, std::uint64_t noise_seed) {
  world_.reset(start);
  discretiser_.reset();
  truth_discretiser_.reset();
  noise_rng_.seed(noise_seed);
  state_ = observe();
  return state_;
}

SimRobot::Snapshot SimRobot::snapshot() const {
  std::optional<std::mt19937_64> rng;
  if (config_.noise > 0) rng = noise_rng_;
  return {world_, discretiser_, truth_discretiser_, rng, state_, true_state_};
}

void SimRobot::restore(const Snapshot& s) {
  world_ = s.world;
  discretiser_ = s.discretiser;
  truth_discretiser_ = s.truth_discretiser;
  if (s.noise_rng) noise_rng_ = *s.noise_rng;
  state_ = s.state;
  true_state_ = s.true_state;
}

// One frame: the noise-free geometric state is the ground truth; the robot's own state
// comes from the configured vision path, with noise when asked.
int SimRobot::observe() {
  const RobotPose& pose = world_.robot();
  const ImageFeatures exact = geometric_features(config_.camera, pose, world_.ball_x(), world_.ball_y());
  true_state_ = truth_discretiser_.index(exact);
  int seen = true_state_;
  if (config_.vision == VisionMode::kRender) {
    const cv::Mat& frame = renderer_->render(pose, world_.ball_x(), world_.ball_y());
    if (config_.noise > 0) {
      frame.copyTo(noisy_frame_);
      add_image_noise(noisy_frame_, config_.noise, noise_rng_);
    }
    seen = discretiser_.index(detector_.detect(config_.noise > 0 ? noisy_frame_ : frame));
  } else if (config_.noise > 0) {
    ImageFeatures noisy = exact;
    perturb_features(noisy, config_.camera, config_.noise, noise_rng_);
    seen = discretiser_.index(noisy);
  }
  ++stats_.frames;
  stats_.misdetected += seen != true_state_;
  return seen;
}

ActionResult SimRobot::execute(int action) {
  const WheelCommand command = wheel_command(action);
  const int before = state_;
  ActionResult r;
  Outcome outcome = Outcome::kRunning;
  do {
    outcome = world_.step(command);
    discretiser_.move(command);  // the robot's memory of lost objects follows its own motion
    truth_discretiser_.move(command);
    ++r.primitives;
    state_ = observe();
    if (tracer_) tracer_({world_.primitives(), action, state_, true_state_, world_.robot(), world_.ball_x(), world_.ball_y()});
  } while (outcome == Outcome::kRunning && state_ == before && int(r.primitives) < config_.repeat_cap);
  r.state = state_;
  r.outcome = outcome;
  r.reward = outcome == Outcome::kGoal ? 1.0 : 0.0;
  r.terminated = outcome == Outcome::kGoal || outcome == Outcome::kBallOut || outcome == Outcome::kRobotOut;
  r.truncated = outcome == Outcome::kTruncated;
  r.capped = outcome == Outcome::kRunning && state_ == before;
  return r;
}

}  // namespace vbrl
