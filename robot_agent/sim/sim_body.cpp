// sim_body.cpp: integrate the world, then look: project, or draw and segment, with noise.
#include "robot_agent/sim/sim_body.h"

#include <bit>
#include <cstdint>

#include "common/field_lines.h"
#include "common/vision/vision_noise.h"
#include "robot_agent/sim/geometric_camera.h"

namespace vbrl {

const char* vision_mode_name(VisionMode m) { return m == VisionMode::kRender ? "render" : "geometric"; }
VisionMode vision_mode(std::string_view name) { return name == "render" ? VisionMode::kRender : VisionMode::kGeometric; }

// The configured thresholds, counting the lines for a layout that reads them.
static BlobDetectorConfig detector_config(const SimRobotConfig& config) {
  BlobDetectorConfig detector = config.detector;
  detector.count_lines = config.discretiser.layout.lines;
  return detector;
}

SimBody::SimBody(const SimRobotConfig& config)
    : config_(config), world_(config.physics), detector_(detector_config(config)) {
  const bool lines = config_.discretiser.layout.lines;
  if (config_.vision == VisionMode::kRender) renderer_ = std::make_unique<CameraRenderer>(config_.camera, lines);
  if (config_.vision == VisionMode::kRender || config_.noise > 0) truth_.emplace(config_.discretiser, config_.camera);
  if (config_.keeper) {
    keeper_.emplace(*config_.keeper, config_.physics);
    keeper_index_ = keeper_->join(world_, kKeeperAgentId);
  }
}

void SimBody::set_keeper(std::optional<KeeperLevel> level) {
  if (keeper_) world_.remove_robot(keeper_index_);
  keeper_.reset();
  config_.keeper = level;
  if (!level) return;
  keeper_.emplace(*level, config_.physics);
  keeper_index_ = keeper_->join(world_, kKeeperAgentId);
}

Sight SimBody::reset(const StartConfig& start, std::uint64_t noise_seed) {
  world_.reset(start);
  if (keeper_) keeper_->reset(world_, keeper_index_);
  if (truth_) truth_->reset();
  noise_rng_.seed(noise_seed);
  if (renderer_ && config_.look) camera_look_ = config_.look(noise_seed);
  return look();
}

// The sight is built once, in place (look()'s), not default-built and then overwritten:
// it is most of the primitive's copying.
Sight SimBody::primitive(const WheelCommand& command) {
  if (keeper_driver_) keeper_driver_(world_, keeper_index_);
  else if (keeper_) keeper_->command(world_, keeper_index_);
  const Outcome outcome = world_.step(command);
  if (truth_) truth_->move(command);
  Sight sight = look();
  sight.outcome = outcome;
  return sight;
}

// One frame: the exact projection is the ground truth; what the robot sees comes from the
// configured vision path, with noise when asked.
Sight SimBody::look() {
  const RobotPose& pose = world_.robot();
  Sight sight;
  sight.features = scene_features();
  if (!truth_) return sight;
  true_state_ = truth_->index(sight.features);
  if (config_.vision == VisionMode::kRender) {
    const cv::Mat& drawn = renderer_->render(pose, world_.ball_x(), world_.ball_y(), world_.poses_seen_by(0));
    const cv::Mat& frame = camera_look_ ? camera_look_->apply(drawn, pose) : drawn;
    if (config_.noise > 0) {
      frame.copyTo(noisy_frame_);
      add_image_noise(noisy_frame_, config_.noise, noise_rng_);
    }
    sight.features = detector_.detect(config_.noise > 0 ? noisy_frame_ : frame);
  } else {
    perturb_features(sight.features, config_.camera, config_.noise, noise_rng_);
  }
  return sight;
}

bool SimBody::SceneKey::operator==(const SceneKey& o) const {
  auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  return same(robot_x, o.robot_x) && same(robot_y, o.robot_y) && same(heading_cos, o.heading_cos) &&
         same(heading_sin, o.heading_sin) && same(ball_x, o.ball_x) && same(ball_y, o.ball_y);
}

// The features are a function of the (fixed) camera config, the pose and the ball alone
// (and the other robots, when there are any: then nothing is kept).
const ImageFeatures& SimBody::scene_features() {
  const RobotPose& pose = world_.robot();
  if (!world_.others().empty()) {
    scene_features_ = geometric_features(config_.camera, pose, world_.ball_x(), world_.ball_y(), world_.poses_seen_by(0));
    add_lines(CameraView(config_.camera, pose));
    scene_key_.reset();
    return scene_features_;
  }
  const HeadingTrig& heading = world_.robot_trig();
  const SceneKey key{pose.x, pose.y, heading.cos, heading.sin, world_.ball_x(), world_.ball_y()};
  if (scene_key_ != key) {
    const CameraView view(config_.camera, pose, heading);
    scene_features_ = geometric_features(view, world_.ball_x(), world_.ball_y());
    add_lines(view);
    scene_key_ = key;
  }
  return scene_features_;
}

// For a layout with lines, the lines' share of the band (field_lines.h) seen from `view`.
void SimBody::add_lines(const CameraView& view) {
  if (config_.discretiser.layout.lines) scene_features_.line_band_px2 = line_band_area_px2(view, world_.ball_x(), world_.ball_y());
}

SimBody::Snapshot SimBody::snapshot() const {
  std::optional<std::mt19937_64> rng;
  if (config_.noise > 0) rng = noise_rng_;
  return {world_, truth_, rng, true_state_};
}

void SimBody::restore(const Snapshot& s) {
  world_ = s.world;
  truth_ = s.truth;
  if (s.noise_rng) noise_rng_ = *s.noise_rng;
  true_state_ = s.true_state;
}

}  // namespace vbrl
