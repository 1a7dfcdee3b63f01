// robot_emulator: the simulator dressed up as a physical robot, for trying real_agent (and
// anything else that drives a camera robot) without one. It runs the simulated field
// (emulated_field.h) in real time, or --speed times it, one primitive per 1/30 s; serves the
// camera as MJPEG over HTTP on loopback (mjpeg_server.h), rendered by camera_renderer.h and
// then given the field's lines (field_markings.h, --field-lines) and made to look like a
// camera (camera_look.h; --look hard for a harder one); and takes motor lines (motor_line.h) over
// UDP on loopback or a pseudo-terminal (motor_receiver.h). The line in force drives the
// wheels until the next; none for 0.2 s of wall time and the wheels stop by themselves, the
// robot-side watchdog of docs/PROTOCOL.md "Motor lines". Episodes end by the simulator's
// rules, are logged, and the next start follows after --pause; with --referee the emulator is
// also the field's referee (vbrl/referee, referee_writer.h): it calls each episode's outcome
// and "ready" when the next start is placed, so real_agent --learn can learn. Faults: dropped frames, a
// stalled stream, latency and jitter, wrong wheel speeds (both alike, or each its own: drift).
// Ground truth per frame to --log; the frame-to-motor-line latency (line_latency.h) in --json.
// With --ros2 it is a ROS 2 robot instead (ros2_robot.h): the camera on an image topic (Image
// in --ros2-encoding, or CompressedImage), odometry on /odom, the wheels from Twist on /cmd_vel,
// on ROS domain --ros2-domain; looks, faults and the 0.2 s robot-side watchdog are the same.
// With --keeper a goalkeeper shares the field (emulated_field.h), a camera robot of its own
// (keeper_station.h): its MJPEG camera and motor-line UDP port are printed on a second line,
// and the referee calls its episodes under --keeper-robot too.
// Exit status: 0 after --episodes episodes (and the last one's --pause) or on SIGINT / SIGTERM,
// 1 when a socket, the pty or the log cannot be opened.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <thread>
#include <unistd.h>

#include "common/cli_checks.h"
#include "common/field.h"
#include "common/random_draws.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/emulator/camera_look.h"
#include "robot_agent/emulator/emulated_camera.h"
#include "robot_agent/emulator/line_latency.h"
#include "robot_agent/emulator/emulated_field.h"
#include "robot_agent/emulator/ground_truth_log.h"
#include "robot_agent/emulator/keeper_station.h"
#include "robot_agent/emulator/mjpeg_server.h"
#include "robot_agent/emulator/motor_receiver.h"
#include "robot_agent/emulator/overhead_view.h"
#include "robot_agent/emulator/ros2_image_encoder.h"
#include "robot_agent/emulator/ros2_robot.h"
#include "robot_agent/referee/referee_writer.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

constexpr double kSilenceStopS = 0.2;  // PROTOCOL.md: the robot stops when no line came for this long
constexpr vbrl::WheelCommand kStop{vbrl::MotorCommand::kStop, vbrl::MotorCommand::kStop};

struct Faults {
  double drop_p = 0.0;         // probability a frame is not sent
  double stall_after_s = -1;   // emulated seconds; frames of later times are not sent (negative: never)
  double latency_ms = 0.0;     // wall delay before each frame leaves
  double jitter_ms = 0.0;      // plus uniform [0, jitter]
};

struct Options {
  vbrl::FieldConfig field;
  vbrl::LookConfig look;
  std::string colour_shift = "6,-4,4";
  bool field_lines = false;    // paint the field's white lines (field_markings.h)
  double wheel_error_pct = 0;  // both wheels; the per-wheel errors add to it
  std::string states = "paper";
  Faults faults;
  int fps = 30;                // frames per second of emulated time; 30 / fps primitives a frame
  double speed = 1.0;          // emulated seconds per wall second
  double pause_s = 0.5;        // emulated seconds of still frames between episodes
  int episodes = 0;            // 0: until a signal
  int http_port = 0, udp_port = 0;
  bool pty = false, wait_client = false, json = false;
  std::string log;
  bool overhead = false;       // serve the overhead referee camera too
  int overhead_port = 0;
  bool referee = false;        // call the episodes on vbrl/referee
  int domain = 0;              // its DDS domain
  std::string referee_robot;   // the robot name it calls (real_agent's agent id; default real-<host>)
  bool ros2 = false;           // a ROS 2 robot's topics instead of MJPEG and motor lines
  std::string ros2_image = "raw";  // raw (Image) or compressed (CompressedImage)
  vbrl::Ros2RobotConfig ros2_robot;
  vbrl::KeeperStationConfig keeper;  // --keeper: the goalkeeper's ports and name
};

struct Summary {
  long long frames = 0, dropped = 0, stalled = 0, watchdog_stops = 0;
  double emulated_s = 0;
  std::string end = "episodes";
};

class Emulator {
 public:
  explicit Emulator(const Options& o)
      : o_(o), field_(o.field), renderer_(o.field.camera), camera_(o.field.camera, {o.look, o.field_lines}, o.field.seed), fault_rng_(o.field.seed ^ 0x5eedfa17ULL) {
    const auto frame_sent = [this](Clock::time_point t) { latency_.frame_sent(t); };
    const auto command_received = [this](Clock::time_point t) { latency_.line_received(t); };
    if (o.ros2) {
      ros2_ = std::make_unique<vbrl::Ros2Robot>(o.ros2_robot, frame_sent, command_received);
    } else {
      server_ = std::make_unique<vbrl::MjpegServer>(o.http_port, frame_sent);
      motors_ = std::make_unique<vbrl::MotorReceiver>(o.udp_port, o.pty, command_received);
    }
    if (!o.log.empty()) log_ = std::make_unique<vbrl::GroundTruthLog>(o.log);
    if (o.overhead) overhead_ = std::make_unique<vbrl::MjpegServer>(o.overhead_port);
    if (o.referee) referee_ = std::make_unique<vbrl::RefereeWriter>(o.domain, o.referee_robot, vbrl::default_referee_id("emulator"));
    if (o.field.keeper) keeper_ = std::make_unique<vbrl::KeeperStation>(o.keeper);
  }

  void announce() const {
    if (ros2_) {
      std::cout << "robot_emulator: ROS 2 domain " << o_.ros2_robot.domain << " camera " << ros2_->camera_topic() << " ("
                << (o_.ros2_robot.kind == vbrl::ImageKind::kRaw ? "sensor_msgs/msg/Image " + o_.ros2_robot.encoding : "sensor_msgs/msg/CompressedImage jpeg")
                << ") cmd_vel " << o_.ros2_robot.cmd_vel_topic << (o_.ros2_robot.twist_stamped ? " (TwistStamped)" : "") << " odom " << o_.ros2_robot.odom_topic << std::endl;
    } else {
      std::cout << "robot_emulator: camera http://127.0.0.1:" << server_->port() << "/stream.mjpg motors udp://127.0.0.1:"
                << motors_->udp_port();
      if (o_.pty) std::cout << " pty " << motors_->pty_path();
      std::cout << std::endl;
    }
    if (keeper_) {
      std::cout << "robot_emulator: keeper camera http://127.0.0.1:" << keeper_->http_port() << "/stream.mjpg motors udp://127.0.0.1:"
                << keeper_->udp_port() << std::endl;
    }
    if (overhead_) {
      const auto rect = [](const cv::Rect2d& r) {
        return std::to_string(int(r.x)) + "," + std::to_string(int(r.y)) + "," + std::to_string(int(r.x + r.width)) + "," +
               std::to_string(int(r.y + r.height));
      };
      std::cout << "robot_emulator: overhead http://127.0.0.1:" << overhead_->port() << "/stream.mjpg field " << rect(overhead_view_.field_px())
                << " goal " << rect(overhead_view_.goal_px()) << std::endl;
    }
  }

  Summary run() {
    if (o_.wait_client) wait_for_client();
    next_episode();
    const int per_frame = 30 / o_.fps;
    const double frame_s = per_frame * vbrl::field::kPrimitiveSeconds;
    int pause_frames = 0;
    auto due = Clock::now();
    bool last_played = false, finished = false;  // the last of --episodes over; its pause over too
    while (!g_stop && !finished) {
      std::this_thread::sleep_until(due);
      due = pace(due, frame_s);
      bool next = false;
      if (pause_frames > 0) {  // still frames of the episode's end, the wheels idle
        in_force_ = command_now();
        if (keeper_) keeper_->command_now(kSilenceStopS);
        next = --pause_frames == 0;
        finished = last_played && next;
      } else if (advance(per_frame) != vbrl::Outcome::kRunning) {
        end_episode();
        // After the last episode its pause is played too, so the camera outlives the referee's
        // last call by that much: an agent hears the call before the stream's end.
        last_played = o_.episodes > 0 && completed() >= o_.episodes;
        pause_frames = int(o_.pause_s / frame_s + 0.5);
        next = pause_frames == 0;
        finished = last_played && next;
      }
      ++sum_.frames;
      sum_.emulated_s = double(sum_.frames) * frame_s;  // the time of the world this frame shows
      const bool sent = offer();  // the episode's last frame is sent and logged too
      if (keeper_) keeper_->show(field_.world(), vbrl::EmulatedField::kKeeperIndex);
      if (overhead_ && overhead_->has_client()) {
        std::vector<unsigned char> top;
        cv::imencode(".jpg", overhead_view_.draw(field_.world()), top, {cv::IMWRITE_JPEG_QUALITY, 90});
        overhead_->publish(std::move(top), Clock::now());
      }
      if (ros2_) ros2_->odometry(field_.world().robot(), in_force_);
      if (log_) log_->row(sum_.emulated_s, field_, in_force_, sent);
      if (next && !finished) next_episode();
    }
    if (g_stop) sum_.end = "signal";
    return sum_;
  }

  nlohmann::json summary_json(const Summary& s) const {
    using vbrl::Outcome;
    const vbrl::LineLatency::Figures lat = latency_.figures();
    return {{"episodes", completed()}, {"goals", field_.ended(Outcome::kGoal)}, {"ball_out", field_.ended(Outcome::kBallOut)},
            {"robot_out", field_.ended(Outcome::kRobotOut)}, {"truncated", field_.ended(Outcome::kTruncated)},
            {"frames", s.frames}, {"frames_sent", ros2_ ? ros2_->frames_sent() : server_->frames_sent()}, {"frames_superseded", ros2_ ? ros2_->frames_superseded() : 0}, {"frames_dropped", s.dropped},
            {"frames_stalled", s.stalled}, {"camera_clients", server_ ? server_->clients() : 0},
            {"motor_lines_applied", motors_ ? motors_->applied() : 0}, {"bad_lines", motors_ ? motors_->bad() : 0}, {"watchdog_stops", s.watchdog_stops},
            {"emulated_s", s.emulated_s}, {"referee_calls", referee_ ? referee_->calls() : 0},
            {"frame_to_line_ms", {{"p50", lat.p50_ms}, {"p99", lat.p99_ms}, {"max", lat.max_ms}}},
            {"frames_answered", lat.answered}, {"frames_unanswered", lat.unanswered}, {"end", s.end},
            {"twists_applied", ros2_ ? ros2_->twists() : 0}, {"zero_twists", ros2_ ? ros2_->zero_twists() : 0},
            {"bad_twists", ros2_ ? ros2_->bad_twists() : 0},
            {"keeper_frames_sent", keeper_ ? keeper_->frames_sent() : 0}, {"keeper_lines_applied", keeper_ ? keeper_->lines_applied() : 0}};
  }

 private:
  int completed() const {
    using vbrl::Outcome;
    return field_.ended(Outcome::kGoal) + field_.ended(Outcome::kBallOut) + field_.ended(Outcome::kRobotOut) +
           field_.ended(Outcome::kTruncated);
  }

  // --wait-client: no frame is made (nor any emulated time spent) until a client connects.
  void wait_for_client() const {
    while (!g_stop && !(ros2_ ? ros2_->has_reader() : server_->has_client())) std::this_thread::sleep_for(10ms);
  }

  // The wall time the next frame is due; a loop that fell more than 0.5 s behind (a loaded
  // machine) starts again from now rather than rushing to catch up.
  Clock::time_point pace(Clock::time_point due, double frame_s) const {
    const auto next = due + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(frame_s / o_.speed));
    return Clock::now() - next > 500ms ? Clock::now() : next;
  }

  // The robot-side watchdog: the last good line (or Twist), unless it is older than 0.2 s.
  vbrl::WheelCommand command_now() {
    const vbrl::MotorReceiver::InForce got = ros2_ ? ros2_->in_force() : motors_->in_force();
    const bool fresh = got.received != Clock::time_point{} && Clock::now() - got.received <= std::chrono::duration<double>(kSilenceStopS);
    const vbrl::WheelCommand c = fresh ? got.command : kStop;
    const bool stopping = !fresh && got.received != Clock::time_point{};
    if (stopping && !watchdog_stopped_ && vbrl::action_index(got.command) != vbrl::action_index(kStop)) ++sum_.watchdog_stops;
    watchdog_stopped_ = stopping;
    return c;
  }

  vbrl::Outcome advance(int primitives) {
    vbrl::Outcome outcome = vbrl::Outcome::kRunning;
    for (int i = 0; i < primitives && outcome == vbrl::Outcome::kRunning; ++i) {
      in_force_ = command_now();
      outcome = keeper_ ? field_.step(in_force_, keeper_->command_now(kSilenceStopS)) : field_.step(in_force_);
    }
    draw();
    return outcome;
  }

  void next_episode() {
    field_.begin_episode();
    draw();
    if (referee_) referee_->call(vbrl::RefereeSignal::kReady, sum_.emulated_s);
    if (keeper_) keeper_->call(vbrl::RefereeSignal::kReady, sum_.emulated_s);
  }

  void draw() {
    const vbrl::SimWorld& w = field_.world();
    const cv::Mat& rendered = field_.has_keeper() ? renderer_.render(w.robot(), w.ball_x(), w.ball_y(), w.poses_seen_by(0))
                                                  : renderer_.render(w.robot(), w.ball_x(), w.ball_y());
    jpeg_ = camera_.jpeg(rendered, w.robot());
  }

  void end_episode() {
    spdlog::info("robot_emulator: episode {} {} after {:.2f} s ({} goals in {} episodes)", field_.episode(),
                 vbrl::outcome_name(field_.outcome()), field_.episode_seconds(), field_.ended(vbrl::Outcome::kGoal), completed());
    if (referee_) referee_->call(*vbrl::signal_for(field_.outcome()), sum_.emulated_s);
    if (keeper_) keeper_->call(*vbrl::signal_for(field_.outcome()), sum_.emulated_s);
  }

  // The frame to the camera stream, through the faults; false when it is not sent.
  bool offer() {
    if (o_.faults.stall_after_s >= 0 && sum_.emulated_s >= o_.faults.stall_after_s) {
      ++sum_.stalled;
      return false;
    }
    if (o_.faults.drop_p > 0 && vbrl::unit_draw(fault_rng_) < o_.faults.drop_p) {
      ++sum_.dropped;
      return false;
    }
    const double delay_ms = o_.faults.latency_ms + o_.faults.jitter_ms * vbrl::unit_draw(fault_rng_);
    const auto due = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(delay_ms));
    if (ros2_) ros2_->publish(jpeg_, due);
    else server_->publish(jpeg_, due);
    return true;
  }

  Options o_;
  vbrl::EmulatedField field_;
  vbrl::CameraRenderer renderer_;
  vbrl::EmulatedCamera camera_;  // lines, look and JPEG
  vbrl::LineLatency latency_;  // before the server and the receiver, which feed it from their threads
  std::unique_ptr<vbrl::MjpegServer> server_;    // the camera as MJPEG and the motor lines, or
  std::unique_ptr<vbrl::MotorReceiver> motors_;  // (--ros2) neither: ros2_ instead
  std::unique_ptr<vbrl::GroundTruthLog> log_;
  std::unique_ptr<vbrl::RefereeWriter> referee_;
  std::unique_ptr<vbrl::MjpegServer> overhead_;  // --overhead: the referee camera above the field
  std::unique_ptr<vbrl::Ros2Robot> ros2_;        // --ros2: camera, odometry and wheels on ROS 2 topics
  std::unique_ptr<vbrl::KeeperStation> keeper_;  // --keeper: the goalkeeper's camera, motors and calls
  vbrl::OverheadView overhead_view_;
  std::mt19937_64 fault_rng_;
  std::vector<unsigned char> jpeg_;
  vbrl::WheelCommand in_force_ = kStop;
  bool watchdog_stopped_ = false;
  Summary sum_;
};

void add_ros2_options(CLI::App& app, Options& o) {
  app.add_flag("--ros2", o.ros2, "be a ROS 2 robot: camera on an image topic, odometry on --ros2-odom, wheels from Twist on --ros2-cmd-vel (no MJPEG, no motor lines)");
  app.add_option("--ros2-domain", o.ros2_robot.domain, "its ROS domain id")->check(CLI::Range(0, vbrl::ros2::kMaxDomain));
  app.add_option("--ros2-image", o.ros2_image, "camera type: raw (sensor_msgs/msg/Image) or compressed (CompressedImage, JPEG)")
      ->check(CLI::IsMember({"raw", "compressed"}));
  app.add_option("--ros2-encoding", o.ros2_robot.encoding, "a raw image's encoding")->check(CLI::IsMember(vbrl::kEmulatorEncodings));
  app.add_option("--ros2-camera", o.ros2_robot.camera_topic, "camera topic (default /camera/image_raw, or /camera/image_raw/compressed)");
  app.add_option("--ros2-cmd-vel", o.ros2_robot.cmd_vel_topic, "velocity command topic");
  app.add_option("--ros2-odom", o.ros2_robot.odom_topic, "odometry topic");
  app.add_flag("--ros2-twist-stamped", o.ros2_robot.twist_stamped, "take geometry_msgs/msg/TwistStamped on the velocity topic instead of Twist");
  app.add_option("--ros2-wheel-base", o.ros2_robot.twist.wheel_base_m, "wheel base a Twist is read with, metres (as real_agent's)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.01, 10.0));
  app.add_option("--ros2-top-speed", o.ros2_robot.twist.top_speed_m_s, "a wheel's speed under F a Twist is read with, metres per second (as real_agent's)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.001, 10.0));
}

void add_options(CLI::App& app, Options& o) {
  using vbrl::cli::FiniteNumber;
  app.add_option("--difficulty", o.field.difficulty, "start difficulty d of the episodes' starts (docs/EVALUATION.md)")->check(FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--seed", o.field.seed, "seed of the starts, the camera noise and the faults");
  app.add_option("--episodes", o.episodes, "episodes to run, then exit 0 (0: until SIGINT / SIGTERM)")->check(CLI::NonNegativeNumber);
  app.add_option("--speed", o.speed, "emulated seconds per wall-clock second")->check(FiniteNumber)->check(CLI::Range(0.05, 20.0));
  app.add_option("--fps", o.fps, "camera frames per second of emulated time (a divisor of 30)")->check(CLI::IsMember({1, 2, 3, 5, 6, 10, 15, 30}));
  app.add_option("--time-limit", o.field.time_limit_s, "an episode ends, time up, after this many emulated seconds (docs/EVALUATION.md's 60 at most)")
      ->check(FiniteNumber)->check(CLI::Range(1.0, 60.0));
  app.add_option("--pause", o.pause_s, "emulated seconds of still frames between episodes")->check(FiniteNumber)->check(CLI::Range(0.0, 10.0));
  app.add_option("--http-port", o.http_port, "camera TCP port on 127.0.0.1 (0: a free one, printed)")->check(CLI::Range(0, 65535));
  app.add_option("--udp-port", o.udp_port, "motor-line UDP port on 127.0.0.1 (0: a free one, printed)")->check(CLI::Range(0, 65535));
  app.add_flag("--pty", o.pty, "also take motor lines on a pseudo-terminal (its path printed; real_agent --motors PATH)");
  app.add_flag("--wait-client", o.wait_client, "hold the first episode until a camera client connects");
  app.add_option("--states", o.states, "state layout of the logged true state: paper, rich or a key=value spec");
  // First: its callback sets the look's values, which the look's own options given then override
  // (CLI11 runs the callbacks in the order the options are added).
  app.add_option_function<std::string>(
         "--look",
         [&o](const std::string& name) {
           if (name != "hard") return;
           const vbrl::EmulatedCameraConfig hard = vbrl::hard_camera();
           o.look = hard.look;
           o.colour_shift = "12,-10,8";  // hard.look's, as the text --colour-shift gives
           o.field_lines = hard.field_lines;
         },
         "the camera's look: default, or hard (a dim, unevenly lit room, a barrel lens, field lines, more noise; each option below overrides)")
      ->check(CLI::IsMember({"default", "hard"}));
  app.add_option("--floor-gradient", o.look.floor_gradient, "floor darkening towards the bottom row, fraction")->check(FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--noise-sigma", o.look.noise_sigma, "Gaussian noise per channel, grey levels")->check(FiniteNumber)->check(CLI::Range(0.0, 100.0));
  app.add_option("--blur", o.look.blur_kernel, "Gaussian blur kernel, pixels (odd; 0 or 1: none)")->check(CLI::Range(0, 31));
  app.add_option("--colour-shift", o.colour_shift, "added to the B,G,R channels, grey levels");
  app.add_option("--jpeg-quality", o.look.jpeg_quality, "JPEG quality of the stream")->check(CLI::Range(1, 100));
  app.add_option("--light-gain", o.look.light_gain, "the room's light: brightness times this")->check(FiniteNumber)->check(CLI::Range(0.1, 3.0));
  app.add_option("--vignette", o.look.vignette, "brightness falls to (1 - this) at the image corners")->check(FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--lens-k1", o.look.lens_k1, "radial lens distortion k1 (negative: barrel)")->check(FiniteNumber)->check(CLI::Range(-0.5, 0.5));
  app.add_flag("--field-lines", o.field_lines, "paint the field's white lines on the floor");
  app.add_option("--drop-frames", o.faults.drop_p, "probability a frame is not sent")->check(FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--stall-after", o.faults.stall_after_s, "emulated seconds after which no frame is sent, the connection kept open (negative: never)")
      ->check(FiniteNumber);
  app.add_option("--latency-ms", o.faults.latency_ms, "delay before each frame is sent, ms")->check(FiniteNumber)->check(CLI::Range(0.0, 10000.0));
  app.add_option("--jitter-ms", o.faults.jitter_ms, "plus a uniform random delay up to this, ms")->check(FiniteNumber)->check(CLI::Range(0.0, 10000.0));
  app.add_option("--wheel-error", o.wheel_error_pct, "both wheels this percentage faster (negative: slower) than the simulator's")
      ->check(FiniteNumber)->check(CLI::Range(-90.0, 200.0));
  app.add_option("--wheel-error-left", o.field.left_wheel_error_pct, "the left wheel this percentage faster still (unequal wheels: the robot drifts)")
      ->check(FiniteNumber)->check(CLI::Range(-90.0, 200.0));
  app.add_option("--wheel-error-right", o.field.right_wheel_error_pct, "the right wheel this percentage faster still")
      ->check(FiniteNumber)->check(CLI::Range(-90.0, 200.0));
  app.add_option("--log", o.log, "ground truth CSV, one row per frame (pose, ball, true state, motor line in force)");
  app.add_flag("--overhead", o.overhead, "also serve a camera above the field (MJPEG), for `referee camera`; its field and goal pixels printed");
  app.add_option("--overhead-port", o.overhead_port, "its TCP port on 127.0.0.1 (0: a free one, printed)")->check(CLI::Range(0, 65535));
  app.add_flag("--referee", o.referee, "be the field's referee: call each episode's outcome and \"ready\" on vbrl/referee");
  app.add_option("--domain", o.domain, "DDS domain id of the referee's calls")->check(CLI::Range(0, 232));
  app.add_option("--referee-robot", o.referee_robot, "the robot name the referee calls (real_agent's --agent-id or --referee-robot)");
  app.add_flag("--keeper", o.field.keeper, "a goalkeeper on the field too, a camera robot of its own (its camera and motor ports printed)");
  app.add_option("--keeper-http-port", o.keeper.http_port, "the keeper's camera TCP port on 127.0.0.1 (0: a free one, printed)")->check(CLI::Range(0, 65535));
  app.add_option("--keeper-udp-port", o.keeper.udp_port, "the keeper's motor-line UDP port on 127.0.0.1 (0: a free one, printed)")->check(CLI::Range(0, 65535));
  app.add_option("--keeper-robot", o.keeper.robot, "the keeper's robot name the referee calls (default: --referee-robot with -keeper)");
  app.add_flag("--json", o.json, "print a JSON summary as the last line");
  add_ros2_options(app, o);
}

// The options CLI11 cannot check alone; throws std::invalid_argument saying which.
void finish_options(Options& o) {
  o.look.colour_shift = vbrl::parse_colour_shift(o.colour_shift);
  o.field.left_wheel_error_pct += o.wheel_error_pct;
  o.field.right_wheel_error_pct += o.wheel_error_pct;
  for (const double pct : {o.field.left_wheel_error_pct, o.field.right_wheel_error_pct}) {
    if (pct <= -90.0) throw std::invalid_argument("wheel error " + std::to_string(pct) + "%: a wheel would stop or run backwards");
  }
  if (o.look.blur_kernel > 1 && o.look.blur_kernel % 2 == 0) throw std::invalid_argument("--blur " + std::to_string(o.look.blur_kernel) + ": the kernel must be odd");
  o.field.discretiser.layout = vbrl::StateLayout::parse(o.states);  // "paper", "rich" or a key=value spec
  o.ros2_robot.kind = vbrl::image_kind(o.ros2_image, "");
  if (o.field.keeper && o.ros2) throw std::invalid_argument("--keeper with --ros2: the keeper is served as MJPEG and motor lines only");
  o.keeper.look = o.look;
  o.keeper.seed = o.field.seed;
  o.keeper.referee = o.referee;
  o.keeper.domain = o.domain;
  if (o.keeper.robot.empty()) o.keeper.robot = o.referee_robot + "-keeper";
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  o.referee_robot = std::string("real-") + host;  // real_agent's default agent id on this host
  CLI::App app{"robot_emulator: the simulated field as a camera robot: MJPEG camera over HTTP, motor lines over UDP or a pty"};
  app.option_defaults()->always_capture_default();
  add_options(app, o);
  CLI11_PARSE(app, argc, argv);
  try {
    finish_options(o);
  } catch (const std::invalid_argument& e) {
    std::cerr << "robot_emulator: " << e.what() << "\n";
    return 2;
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    Emulator emulator(o);
    emulator.announce();
    const Summary s = emulator.run();
    const nlohmann::json j = emulator.summary_json(s);
    std::cout << (o.json ? j.dump() : "robot_emulator: " + std::to_string(j["episodes"].get<int>()) + " episodes, " +
                                          std::to_string(j["goals"].get<int>()) + " goals, ended: " + s.end)
              << std::endl;
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("robot_emulator: {}", e.what());
    return 1;
  }
}
