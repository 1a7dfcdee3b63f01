// emulated_field.h: robot_emulator's field: one SimWorld (sim_world.h) run episode after
// episode from the starts of docs/EVALUATION.md at one difficulty (start_sampler.h), with the simulator's own
// end rules, and the true discretised state of every frame: the geometric camera through a
// noise-free discretiser, as sim_body.h computes its ground truth. The emulator's clock,
// network and camera look are elsewhere (robot_emulator.cpp, mjpeg_server.h, camera_look.h).
//
// With a keeper (robot_emulator --keeper, issue 29) a second robot stands on the field: a
// goalkeeper placed at the goal's centre at each start (keeper_script.h's pose, facing the
// field), driven by its own wheel command as keeper_eye.h reads one (it slides along the goal
// line at (l + r) / 2 of the top speed) and held between the posts, as a keeper on a rail.
// The shooter's episode ends by the simulator's rules as before, the keeper's with it.
//
// Units: field units, seconds, degrees (sim_world.h).
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "common/camera.h"
#include "common/discretiser.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl {

struct FieldConfig {
  double difficulty = 0.0;  // start difficulty d in [0, 1] (docs/EVALUATION.md)
  std::uint64_t seed = 1;   // seed of the start draws
  // Wheel speed errors, percent: the left wheel runs (1 + left_wheel_error_pct / 100) times
  // the simulator's speed, the right one likewise, while the agent's odometry still assumes
  // the nominal speed. Equal errors misjudge distance; unequal ones make the robot drift.
  double left_wheel_error_pct = 0.0;
  double right_wheel_error_pct = 0.0;
  // An episode ends (time up) after this much emulated time, seconds; the simulator's own
  // limit (docs/EVALUATION.md: 60 s) is the longest.
  double time_limit_s = 60.0;
  CameraConfig camera;
  DiscretiserConfig discretiser;  // its layout cuts the true state
  bool keeper = false;            // a goalkeeper on the field too
  double keeper_top_speed = 30.0; // field units/s: the keeper's slide at FF (PhysicsConfig::wheel_speed)
};

class EmulatedField {
 public:
  explicit EmulatedField(const FieldConfig& config);

  void begin_episode();  // the next start: episode() counts up from 1
  // One primitive (1/30 s) of `command` (and of `keeper_command` for the keeper, when there is
  // one); the outcome of the episode so far.
  Outcome step(WheelCommand command, WheelCommand keeper_command = {MotorCommand::kStop, MotorCommand::kStop});
  Outcome outcome() const { return outcome_; }  // of the episode so far

  const SimWorld& world() const { return world_; }
  bool has_keeper() const { return config_.keeper; }
  static constexpr int kKeeperIndex = 1;  // the keeper's index in world() when there is one
  int episode() const { return episode_; }
  int true_state() const { return true_state_; }
  double episode_seconds() const;  // emulated time since the episode's start
  int ended(Outcome o) const { return ended_[int(o)]; }  // episodes that ended so, all so far

 private:
  void look();
  void drive_keeper(WheelCommand command);

  FieldConfig config_;
  SimWorld world_;
  Discretiser truth_;
  std::mt19937_64 starts_;
  int episode_ = 0;
  int true_state_ = 0;
  Outcome outcome_ = Outcome::kRunning;
  std::array<int, 5> ended_{};  // by Outcome
};

}  // namespace vbrl
