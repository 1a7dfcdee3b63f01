// emulated_field.cpp: starts, steps and the ground-truth state of robot_emulator's field.
#include "robot_agent/emulator/emulated_field.h"

#include "common/field.h"
#include "common/start_sampler.h"
#include "robot_agent/sim/geometric_camera.h"

namespace vbrl {
namespace {

PhysicsConfig with_wheel_errors(const FieldConfig& config) {
  PhysicsConfig physics;
  physics.left_wheel_gain = 1.0 + config.left_wheel_error_pct / 100.0;
  physics.right_wheel_gain = 1.0 + config.right_wheel_error_pct / 100.0;
  return physics;
}

}  // namespace

EmulatedField::EmulatedField(const FieldConfig& config)
    : config_(config), world_(with_wheel_errors(config)), truth_(config.discretiser, config.camera), starts_(config.seed) {}

void EmulatedField::begin_episode() {
  world_.reset(sample_start(config_.difficulty, starts_));
  truth_.reset();
  outcome_ = Outcome::kRunning;
  ++episode_;
  look();
}

Outcome EmulatedField::step(WheelCommand command) {
  if (outcome_ != Outcome::kRunning) return outcome_;
  outcome_ = world_.step(command);
  truth_.move(command);
  look();
  if (outcome_ == Outcome::kRunning && episode_seconds() >= config_.time_limit_s - 1e-9) outcome_ = Outcome::kTruncated;
  if (outcome_ != Outcome::kRunning) ++ended_[int(outcome_)];
  return outcome_;
}

double EmulatedField::episode_seconds() const { return world_.primitives() * field::kPrimitiveSeconds; }

void EmulatedField::look() {
  const RobotPose& pose = world_.robot();
  true_state_ = truth_.index(geometric_features(config_.camera, pose, world_.ball_x(), world_.ball_y()));
}

}  // namespace vbrl
