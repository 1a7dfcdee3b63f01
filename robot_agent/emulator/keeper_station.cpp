// keeper_station.cpp: the emulated goalkeeper's camera stream, motor lines and referee calls
// (see the header).
#include "robot_agent/emulator/keeper_station.h"

#include "robot_agent/sim/keeper_body.h"

namespace vbrl {

CameraConfig keeper_camera() { return KeeperBodyConfig{}.camera; }

KeeperStation::KeeperStation(const KeeperStationConfig& config)
    : config_(config), renderer_(config.camera), look_(config.look, config.seed ^ 0x6b656570ULL) {
  camera_ = std::make_unique<MjpegServer>(config.http_port);
  motors_ = std::make_unique<MotorReceiver>(config.udp_port, false);
  if (config.referee) referee_ = std::make_unique<RefereeWriter>(config.domain, config.robot, default_referee_id("emulator-keeper"));
}

WheelCommand KeeperStation::command_now(double silence_stop_s) const {
  const MotorReceiver::InForce got = motors_->in_force();
  const bool fresh = got.received != Clock::time_point{} && Clock::now() - got.received <= std::chrono::duration<double>(silence_stop_s);
  return fresh ? got.command : WheelCommand{MotorCommand::kStop, MotorCommand::kStop};
}

void KeeperStation::show(const SimWorld& world, int keeper_index) {
  const std::vector<RobotPose> others = world.poses_seen_by(keeper_index);
  look_.apply(renderer_.render(world.pose_of(keeper_index), world.ball_x(), world.ball_y(), others));
  camera_->publish(look_.encode(), Clock::now());
}

void KeeperStation::call(RefereeSignal signal, double field_time_s) {
  if (referee_) referee_->call(signal, field_time_s);
}

}  // namespace vbrl
