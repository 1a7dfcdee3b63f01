// keeper_station.h: robot_emulator's second robot (--keeper, issue 29): the goalkeeper of the
// emulated field (emulated_field.h) as a camera robot of its own. Its camera is the keeper's
// wide lens (robot_agent/sim/keeper_body.h: hfov 90 deg) on its front, drawn with the shooter
// painted yellow and given the emulator's looks, served as MJPEG on a port of its own; its
// wheels take motor lines on a UDP port of its own (docs/PROTOCOL.md "Motor lines"), and stop
// by themselves 0.2 s after the last line, as the shooter's do. With the referee on, the
// keeper's robot name gets the same calls as the shooter's (the keeper's agent reads its
// reward from them, common/outcome.h keeper_reward). Camera faults apply to the shooter's
// stream only.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/camera.h"
#include "robot_agent/emulator/camera_look.h"
#include "robot_agent/emulator/mjpeg_server.h"
#include "robot_agent/emulator/motor_receiver.h"
#include "robot_agent/referee/referee_writer.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl {

// The keeper's camera by default: keeper_body.h's lens.
CameraConfig keeper_camera();

struct KeeperStationConfig {
  int http_port = 0, udp_port = 0;  // 0: free ones, printed
  CameraConfig camera = keeper_camera();  // the keeper's camera
  LookConfig look;
  std::uint64_t seed = 1;           // of its camera's noise
  bool referee = false;             // call its episodes on vbrl/referee too
  int domain = 0;                   // the referee's DDS domain
  std::string robot;                // the keeper's robot name (its real_agent's --agent-id or --referee-robot)
};

class KeeperStation {
 public:
  using Clock = std::chrono::steady_clock;
  // Throws MotorInputError or std::runtime_error naming the socket that could not be opened.
  explicit KeeperStation(const KeeperStationConfig& config);

  // The keeper's wheel command in force: its last line, or stop after 0.2 s of silence.
  WheelCommand command_now(double silence_stop_s) const;
  // Draws the keeper's frame of `world` (its robot `keeper_index`) and sends it.
  void show(const SimWorld& world, int keeper_index);
  void call(RefereeSignal signal, double field_time_s);

  int http_port() const { return camera_->port(); }
  int udp_port() const { return motors_->udp_port(); }
  long long frames_sent() const { return camera_->frames_sent(); }
  long long lines_applied() const { return motors_->applied(); }

 private:
  KeeperStationConfig config_;
  CameraRenderer renderer_;
  CameraLook look_;
  std::unique_ptr<MjpegServer> camera_;
  std::unique_ptr<MotorReceiver> motors_;
  std::unique_ptr<RefereeWriter> referee_;
};

}  // namespace vbrl
