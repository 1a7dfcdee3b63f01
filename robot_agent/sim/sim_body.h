// sim_body.h: the simulated robot's body (body.h): the world's physics, the camera (the
// analytic projection, or an OpenCV image and the blob detector: the real pipeline) and the
// vision noise of --noise. It also knows what no real robot does, the noise-free geometric
// state of each frame (ground truth, for misdetection counts and traces only; it never
// reaches the learner). Used by SimRobot (sim_robot.h).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <utility>

#include "common/vision/blob_detector.h"
#include "common/camera.h"
#include "common/discretiser.h"
#include "common/start_sampler.h"
#include "robot_agent/link/body.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/sim/frame_look.h"
#include "robot_agent/sim/keeper_script.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl {

enum class VisionMode {
  kGeometric,  // analytic projection of the same camera (fast training)
  kRender,     // OpenCV image + colour segmentation (the real pipeline)
};
const char* vision_mode_name(VisionMode m);
// "render" is kRender, anything else kGeometric (callers check the name against both first).
VisionMode vision_mode(std::string_view name);

struct SimRobotConfig {
  VisionMode vision = VisionMode::kGeometric;
  double noise = 0.0;  // --noise P: per-frame probability of a vision disturbance
  // Repetition cap, primitives (30 = 1 s). An action that reaches it without a state change
  // ends there and is reported as the transition s -> s with reward 0 (capped = true); the
  // server updates Q(s, a) towards gamma max Q(s, .), so an action that never changes the
  // state, such as stop-stop, loses value instead of stalling the robot.
  int repeat_cap = 30;
  CameraConfig camera;
  DiscretiserConfig discretiser;
  PhysicsConfig physics;
  // A scripted keeper on the goal line (keeper_script.h), placed at every reset and driven
  // every primitive from the true ball; none: the paper's empty field.
  std::optional<KeeperLevel> keeper;
  // Render mode: a camera's look on each drawn frame before detection (frame_look.h), remade
  // at every reset from the episode's noise seed; empty: the drawn frame as it is. Not part
  // of a Snapshot, so for evaluations only (the policy search replays without it).
  FrameLookMaker look;
  // Render mode: the detector's colour thresholds (a camera's, as real_agent --min-level and
  // --min-margin give them); count_lines follows the layout.
  BlobDetectorConfig detector;
};

class SimBody final : public Body {
 public:
  explicit SimBody(const SimRobotConfig& config);

  // Places robot and ball and seeds the noise; returns the first frame.
  Sight reset(const StartConfig& start, std::uint64_t noise_seed);
  Sight primitive(const WheelCommand& command) override;

  // True when the robot's vision can differ from the ground truth (render mode or noise);
  // otherwise the state the repeater discretises is the true state.
  bool sees_differently() const { return truth_.has_value(); }
  int true_state() const { return true_state_; }  // the last frame's, when sees_differently()
  const SimWorld& world() const { return world_; }
  SimWorld& world() { return world_; }  // to add and drive other robots (sim_world.h)
  // A learning keeper (trainer/keeper_learning.h) drives config.keeper's robot instead of its
  // script: called before every primitive with the world and the keeper's robot index.
  using KeeperDriver = std::function<void(SimWorld& world, int keeper_index)>;
  void drive_keeper(KeeperDriver driver) { keeper_driver_ = std::move(driver); }
  // Puts a scripted keeper of this level on the field from the next reset() on, or takes it
  // off (nullopt): the in-process trainer's keeper curriculum changes it between episodes.
  void set_keeper(std::optional<KeeperLevel> level);

  // Everything the body's future depends on: the world, the ground truth's memory and the
  // noise stream (only with noise: without, it is never drawn, and it is most of the size).
  struct Snapshot {
    SimWorld world;
    std::optional<Discretiser> truth;
    std::optional<std::mt19937_64> noise_rng;
    int true_state;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);

 private:
  Sight look();
  // geometric_features() of the world as it is now. A robot standing still beside a ball at
  // rest sees the same scene frame after frame (a quarter of the d = 1 evaluation's
  // primitives), so the last frame's features are kept with the exact position, heading pair
  // and ball position (bitwise) they were projected from, and reused when those come again.
  // The camera is placed with the heading pair the physics carries (SimWorld::robot_trig()).
  const ImageFeatures& scene_features();
  void add_lines(const CameraView& view);  // scene_features_.line_band_px2, for layouts with lines
  struct SceneKey {
    double robot_x, robot_y, heading_cos, heading_sin, ball_x, ball_y;
    bool operator==(const SceneKey&) const;  // bitwise
  };
  std::optional<SceneKey> scene_key_;
  ImageFeatures scene_features_;

  SimRobotConfig config_;
  SimWorld world_;
  std::optional<KeeperScript> keeper_;  // config_.keeper's script
  int keeper_index_ = 0;                // its robot index in world_
  KeeperDriver keeper_driver_;          // empty: the script drives it
  std::optional<Discretiser> truth_;          // noise-free geometric ground truth
  std::unique_ptr<CameraRenderer> renderer_;  // render mode only
  std::unique_ptr<FrameLook> camera_look_;    // render mode with config.look: this episode's
  BlobDetector detector_;
  cv::Mat noisy_frame_;                       // render mode with noise: the frame the detector sees
  std::mt19937_64 noise_rng_;
  int true_state_ = 0;
};

}  // namespace vbrl
