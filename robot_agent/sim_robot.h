// sim_robot.h: one simulated robot as the learning code sees it: a world, a camera and a
// discretiser behind "begin an episode" and "execute an action". An action is the paper's
// answer to the state-action deviation problem (section 4.1b): one action primitive
// (1/30 s) repeated until the discretised state changes, the episode ends, or the
// repetition cap is hit. Used by sim_agent's fleet, the vision-noise reports and the tests.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <random>

#include "common/blob_detector.h"
#include "common/camera.h"
#include "robot_agent/camera_renderer.h"
#include "common/discretiser.h"
#include "robot_agent/sim_world.h"
#include "common/start_sampler.h"

namespace vbrl {

enum class VisionMode {
  kGeometric,  // analytic projection of the same camera (fast training)
  kRender,     // OpenCV image + colour segmentation (the real pipeline)
};
const char* vision_mode_name(VisionMode m);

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
};

struct ActionResult {
  int state = 0;              // s' as the (possibly noisy) camera discretised it
  double reward = 0;          // 1 on a goal, else 0
  bool terminated = false;    // goal, ball out or robot out
  bool truncated = false;     // 60 s of simulated time
  bool capped = false;        // repetition cap hit without a state change
  std::uint32_t primitives = 0;
  Outcome outcome = Outcome::kRunning;
};

// One primitive as it happened, for traces (Table-1 logs, path pictures).
struct PrimitiveTrace {
  int primitive;          // primitives since the episode began, from 1
  int action;             // 0..8
  int state;              // state seen after the primitive (noisy)
  int true_state;         // noise-free geometric state
  RobotPose robot;
  double ball_x, ball_y;
};

struct VisionStats {
  std::uint64_t frames = 0;       // frames discretised
  std::uint64_t misdetected = 0;  // frames whose state differs from the noise-free geometric one
};

class SimRobot {
 public:
  explicit SimRobot(const SimRobotConfig& config);

  // Places robot and ball, clears the discretiser's memory; returns the first state.
  int begin_episode(const StartConfig& start, std::uint64_t noise_seed);
  ActionResult execute(int action);

  // Everything an episode's future depends on: the world, both vision memories, the noise
  // stream (only with noise: without, it is never drawn, and it is most of the size) and the
  // current state. A replay restores one, into a robot of the same config, to resume an
  // episode part-way (trainer/policy_search.cpp); stats and the tracer are not part of it.
  struct Snapshot {
    SimWorld world;
    Discretiser discretiser, truth_discretiser;
    std::optional<std::mt19937_64> noise_rng;
    int state, true_state;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);

  const SimWorld& world() const { return world_; }
  const VisionStats& stats() const { return stats_; }
  void set_tracer(std::function<void(const PrimitiveTrace&)> tracer) { tracer_ = std::move(tracer); }

 private:
  int observe();  // one camera frame -> state; also counts misdetections

  SimRobotConfig config_;
  SimWorld world_;
  Discretiser discretiser_;       // the robot's own vision (noisy when noise > 0)
  Discretiser truth_discretiser_; // noise-free geometric ground truth
  std::unique_ptr<CameraRenderer> renderer_;  // render mode only
  BlobDetector detector_;
  cv::Mat noisy_frame_;           // render mode with noise: the frame the detector sees
  std::mt19937_64 noise_rng_;
  int state_ = 0;
  int true_state_ = 0;
  VisionStats stats_;
  std::function<void(const PrimitiveTrace&)> tracer_;
};

}  // namespace vbrl
