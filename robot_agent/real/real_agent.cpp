// real_agent: drives a real robot with the server's policy; this file parses the options and runs
// the loop of robot_agent/real/real_loop.h, whose summary --json prints. Frames come from a camera
// (V4L2 device, video file or stream URL, or a ROS 2 robot's image topic), go through the same blob detector and discretiser as
// sim_agent --vision render, and the server's action is sent to the motors (serial port or network
// socket, protocol in line_motor_sink.h; or a ROS 2 robot's cmd_vel, twist_sink.h) one primitive per frame until the state changes: the paper's
// remote-brain loop of section 5.2. A robot has no goal sensor, so its episodes end by a referee
// (topic vbrl/referee, referee_listener.h: robot_emulator, referee keys or referee camera): with
// --referee or --learn the referee's call ends an episode (reward 1 for a goal) and the next starts
// at its "ready"; --learn asks the server in learning mode, so the real robot learns on the table
// beside the simulated ones. Without a referee the whole run is one evaluation episode. The motors
// are driven only through the motor watchdog (motor_watchdog.h), whose own thread stops them within
// 0.1 s when frames stop, when the server is late, on SIGINT/SIGTERM and on any error. Exit status:
// 0 when the run ends (its duration or episodes, the camera's end of stream, the operator's
// signal), 1 on a bad option or motor sink, 3 when the camera cannot be opened or stalls, 4 when
// the server stays away longer than --server-wait.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "common/cli_checks.h"
#include "common/role_name.h"
#include "common/vision/lens_undistort.h"
#include "common/config_file.h"
#include "robot_agent/link/agent_id.h"
#include "robot_agent/real/real_loop.h"
#include "robot_agent/real/ros2_topics.h"

namespace {
std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

// A ROS 2 robot's topics in place of --camera and --motors (either or both); one of each pair is needed.
void add_ros2_options(CLI::App& app, vbrl::RealBodyConfig& body, CLI::Option* camera, CLI::Option* motors) {
  auto* ros2_camera = app.add_option("--ros2-camera", body.ros2.camera_topic,
                                     "the camera from a ROS 2 image topic, by its ROS 2 name (/camera/image_raw; sensor_msgs Image or CompressedImage)");
  app.add_option("--ros2-image-type", body.ros2.image_type, "its type: raw (sensor_msgs/msg/Image), compressed (CompressedImage) or auto (compressed when the name ends in /compressed)")
      ->check(CLI::IsMember({"auto", "raw", "compressed"}));
  auto* ros2_cmd_vel = app.add_option("--ros2-cmd-vel", body.ros2.cmd_vel_topic,
                                      "the wheels through a ROS 2 velocity topic, by its ROS 2 name (/cmd_vel; geometry_msgs/msg/Twist)");
  app.add_flag("--ros2-twist-stamped", body.ros2.twist_stamped,
               "send geometry_msgs/msg/TwistStamped on --ros2-cmd-vel instead of Twist (controllers that take stamped commands)")
      ->needs(ros2_cmd_vel);
  auto* ros2_odom = app.add_option("--ros2-odom", body.ros2.odom_topic,
                                   "a ROS 2 nav_msgs/msg/Odometry topic (/odom): the bearing layouts' dead reckoning follows it instead of the commands");
  app.add_option("--ros2-odom-scale", body.ros2.odometry.units_per_m, "field units per metre of the odometry (100: 1 field unit = 1 cm, as robot_emulator --ros2)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber)->needs(ros2_odom);
  app.add_option("--ros2-domain", body.ros2.domain, "the robot's ROS domain id (its ROS_DOMAIN_ID) for --ros2-camera, --ros2-cmd-vel and --ros2-odom")
      ->check(CLI::Range(0, vbrl::ros2::kMaxDomain));
  app.add_option("--ros2-wheel-base", body.ros2.twist.wheel_base_m, "distance between the robot's wheels, metres (Twist: angular.z = (right - left) x top speed / wheel base)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.01, 10.0));
  app.add_option("--ros2-top-speed", body.ros2.twist.top_speed_m_s, "a wheel's speed under F, metres per second (Twist: linear.x = (left + right) / 2 x top speed)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.001, 10.0));
  app.add_option_function<double>(
         "--ros2-cmd-rate", [&body](double hz) { body.watchdog.heartbeat_s = 1.0 / hz; },
         "Twists a second at least: the one in force is published again at this rate (and at once when it changes); sets the heartbeat for motor lines too")
      ->default_val(10.0)->check(vbrl::cli::FiniteNumber)->check(CLI::Range(1.0, 100.0));
  camera->excludes(ros2_camera);
  motors->excludes(ros2_cmd_vel);
  ros2_camera->excludes(camera);
  ros2_cmd_vel->excludes(motors);
}

// The camera and the motors each named once; throws CLI::ValidationError saying which is missing.
void require_camera_and_motors(const vbrl::RealBodyConfig& body) {
  if (body.camera.empty() && body.ros2.camera_topic.empty()) throw CLI::ValidationError("--camera or --ros2-camera", "a camera is required");
  if (body.motors.empty() && body.ros2.cmd_vel_topic.empty()) throw CLI::ValidationError("--motors or --ros2-cmd-vel", "a motor sink is required");
}
}  // namespace

int main(int argc, char** argv) {
  vbrl::RealLoopOptions o;
  bool json = false;
  CLI::App app{"real_agent: drive a real robot with vbrl's learned policy (camera -> qserver -> motors)"};
  app.option_defaults()->always_capture_default();
  auto* camera = app.add_option("--camera", o.body.camera, "V4L2 device (/dev/video0 or 0), video file, or stream URL (http://.../stream.mjpg); or --ros2-camera");
  auto* motors = app.add_option("--motors", o.body.motors, "serial device (/dev/ttyUSB0), udp://HOST:PORT or tcp://HOST:PORT; protocol \"M <L> <R>\\n\"; or --ros2-cmd-vel");
  add_ros2_options(app, o.body, camera, motors);
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--agent-id", o.agent_id, "agent id on the wire (default real-<host>-<random>; the referee calls real-<host>)");
  app.add_option("--duration", o.duration_s, "seconds to drive (wall clock)")->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_option("--time-scale", o.body.time_scale, "the robot's seconds per wall-clock second: 1 for a real robot, S for robot_emulator --speed S (dead reckoning counts the time between frames so)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.05, 20.0));
  app.add_option("--fps", o.body.fps, "frame rate to replay a video file at (default: the file's)")->check(vbrl::cli::FiniteNumber)->check(CLI::NonNegativeNumber);
  app.add_option("--hfov", o.body.hfov_deg, "the camera's horizontal visual angle, degrees")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(5.0, 170.0));
  app.add_option("--repeat-cap", o.repeat_cap, "most primitives one action may repeat")->check(CLI::Range(1, 1800));
  app.add_option("--wheel-speed", o.odometry.wheel_speed, "a wheel's forward speed, field units per second (bearing layouts)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_option("--track", o.odometry.track, "distance between the wheels, field units (bearing layouts)")->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_option("--frame-timeout", o.body.watchdog.frame_timeout_s, "the motors stop when no camera frame came for this long, seconds")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.01, 10.0));
  app.add_option("--action-timeout", o.body.watchdog.answer_timeout_s, "the motors stop when the server has not answered a report for this long, seconds")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.01, 60.0));
  app.add_option("--max-frame-age", o.body.max_frame_age_s, "a frame older than this when the agent gets to it is dropped, seconds")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.001, 10.0));
  app.add_option("--stall-timeout", o.body.stall_s, "no frame for this long: the camera has stalled (exit status 3), seconds")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.05, 3600.0));
  app.add_option("--reconnect-for", o.body.reconnect_s, "a live camera stream that drops is opened again (back-off 0.1 .. 2 s) for up to this long, seconds")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 3600.0));
  app.add_option("--server-wait", o.server_wait_s, "how long to wait, motors stopped, for a server that went silent (then exit status 4), seconds")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_option("--report-every", o.report_every_s, "seconds between the console's timing lines (frames/s, frame age, vision, round trip)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_option("--frames-csv", o.frames_csv, "write one row per frame (what was seen of ball and goal, state, action, timings) to this CSV");
  app.add_option("--resend-after", o.resend_after_s, "seconds before an unanswered report is sent again")->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_option("--role", o.role, "the server's role to learn in (qserver --role), e.g. keeper (default: its first, the shooter)")
      ->check([](const std::string& r) { return r.empty() || vbrl::valid_role_name(r) ? "" : "1 to 31 of a-z, 0-9, _, starting with a letter"; });
  app.add_option("--server", o.server_id, "the qserver to attach to, by the server_id of its status (default: the first heard)");
  app.add_option("--states", o.states, "state layout: auto (ask the server), paper, rich or a key=value spec");
  app.add_option("--width", o.body.camera_mode.width_px, "frame width to ask the camera for, pixels (0: its own; other sources are scaled)")
      ->check(CLI::Range(0, 8192));
  app.add_option("--height", o.body.camera_mode.height_px, "frame height to ask the camera for, pixels (0: its own)")->check(CLI::Range(0, 8192));
  app.add_option("--camera-fps", o.body.camera_mode.fps, "frame rate to ask a V4L2 device for (0: its own)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 240.0));
  app.add_option("--min-level", o.body.detector.min_level, "colour rule: the dominant channel at least this bright, 0..255 (vbrl_calibrate)")
      ->check(CLI::Range(0, 255));
  app.add_option("--min-margin", o.body.detector.min_margin, "colour rule: the dominant channel above both others by this, 0..255 (vbrl_calibrate)")
      ->check(CLI::Range(0, 255));
  app.add_option("--lens-k1", o.body.lens_k1,
                 "take the lens's radial distortion out of each frame before detection: the pixel at normalised radius r "
                 "shows the pinhole's r (1 - k1 r^2), as robot_emulator's lens (--look hard: -0.12); 0 = none")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(-vbrl::kMaxLensK1, vbrl::kMaxLensK1));
  app.add_flag("--fit-heights", o.body.detector.fit_heights,
               "the goal's end heights (its orientation, its posts' depths) from a line fitted to every column's height, not its end fifths "
               "alone: for a camera whose blur and JPEG make a far goal's columns flicker (blob_detector.h)");
  app.add_option("--line-level", o.body.detector.line_min_level,
                 "the field's white lines (layouts with lines): every channel at least this bright, 0..255")
      ->check(CLI::Range(0, 255));
  app.add_flag("--learn", o.learn, "learn on the server's table (learning mode); episodes end by the referee (implies --referee)");
  app.add_flag("--referee", o.referee, "episodes end by the referee's calls on vbrl/referee and start at its \"ready\"");
  app.add_option("--referee-robot", o.referee_config.robot, "the robot name the referee calls (default: the agent id)");
  app.add_option("--referee-id", o.referee_config.referee_id, "listen only to this referee (default: the first heard)");
  app.add_option("--episodes", o.episodes, "with the referee: stop after this many episodes (0: no limit)")->check(CLI::NonNegativeNumber);
  app.add_option("--episode-time", o.episode_time_s, "with the referee: an episode is cut after this long, seconds (wall clock)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_flag("--json", json, "print a JSON summary as the last line");
  vbrl::config::add_config_file(app, "real_agent");
  try {
    app.parse(argc, argv);
    require_camera_and_motors(o.body);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (vbrl::config::announce(app, "real_agent", vbrl::config::effective_options(app), vbrl::config::AnnounceTo::kStderr)) return 0;
  o.referee = o.referee || o.learn;
  const std::string robot_name = o.agent_id.empty() ? "real-" + vbrl::short_host_name() : o.agent_id;
  if (o.referee_config.robot.empty()) o.referee_config.robot = robot_name;
  if (o.agent_id.empty()) o.agent_id = vbrl::fresh_agent_id(robot_name);  // real-<host>-<random>: no peer can claim it first
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    // The loop, and with it every DDS entity, is gone before the summary is printed: a listener
    // that logs as its reader is deleted (a flood still arriving) cannot follow the last line.
    const vbrl::RealSummary s = vbrl::RealLoop(o, g_stop).run();
    std::cout << (json ? s.to_json(o).dump()
                       : "real_agent: " + std::to_string(s.frames) + " frames, " + std::to_string(s.actions) + " actions, " +
                             std::to_string(s.outcomes.episodes) + " episodes, " + std::to_string(s.outcomes.goals) +
                             " goals, ended: " + s.end)
              << std::endl;
    return 0;
  } catch (const vbrl::CameraError& e) {
    spdlog::error("real_agent: {} (motors stopped)", e.what());
    return 3;
  } catch (const vbrl::ServerGone& e) {
    spdlog::error("real_agent: {} (motors stopped)", e.what());
    return 4;
  } catch (const std::exception& e) {
    spdlog::error("real_agent: {}", e.what());
    return 1;
  }
}
