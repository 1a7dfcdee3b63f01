// emulated_field.cpp: starts, steps and the ground-truth state of robot_emulator's field.
#include "robot_agent/emulator/emulated_field.h"

#include <algorithm>

#include "common/field.h"
#include "common/keeper_eye.h"
#include "common/start_sampler.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/keeper_script.h"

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
    : config_(config), world_(with_wheel_errors(config)), truth_(config.discretiser, config.camera), starts_(config.seed) {
  if (config.keeper) {
    FieldRobot keeper;
    keeper.pose = keeper_start_pose();
    keeper.slides = true;
    world_.add_robot(keeper);
  }
}

void EmulatedField::begin_episode() {
  world_.reset(sample_start(config_.difficulty, starts_));
  if (config_.keeper) {
    FieldRobot& keeper = world_.other(kKeeperIndex);
    keeper.pose = keeper_start_pose();
    keeper.slide_speed = 0.0;
  }
  truth_.reset();
  outcome_ = Outcome::kRunning;
  ++episode_;
  look();
}

// The keeper's slide for one primitive, cut so that it stays between the posts.
void EmulatedField::drive_keeper(WheelCommand command) {
  FieldRobot& keeper = world_.other(kKeeperIndex);
  const double wanted = keeper_slide_fraction(command) * config_.keeper_top_speed;  // field units/s, + = +x
  const double target = std::clamp(keeper.pose.x + wanted * field::kPrimitiveSeconds, field::kGoalLeftPostX, field::kGoalRightPostX);
  keeper.slide_speed = (target - keeper.pose.x) / field::kPrimitiveSeconds;
}

Outcome EmulatedField::step(WheelCommand command, WheelCommand keeper_command) {
  if (outcome_ != Outcome::kRunning) return outcome_;
  if (config_.keeper) drive_keeper(keeper_command);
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
  true_state_ = config_.keeper ? truth_.index(geometric_features(config_.camera, pose, world_.ball_x(), world_.ball_y(), world_.poses_seen_by(0)))
                               : truth_.index(geometric_features(config_.camera, pose, world_.ball_x(), world_.ball_y()));
}

}  // namespace vbrl
