// real_agent: drives a real robot with the server's learned policy. Frames come from a
// camera (V4L2 device, video file or stream URL), go through the same blob detector and
// discretiser as sim_agent --vision render, and the server's greedy action is sent to the
// motors (serial port or network socket, protocol in motor_sink.h) one primitive per frame
// until the state changes: the paper's remote-brain loop of section 5.2. The server is
// asked in evaluation mode (a real robot has no goal sensor to give a reward), so it learns
// nothing from the real run. If the camera or the server goes away the motors are stopped.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <optional>
#include <thread>

#include "common/blob_detector.h"
#include "common/dds.h"
#include "common/discretiser.h"
#include "robot_agent/server_layout.h"
#include "common/field.h"
#include "robot_agent/frame_source.h"
#include "robot_agent/motor_sink.h"
#include "common/topics.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

struct Options {
  std::string camera, motors, agent_id;
  int domain = 0;
  double duration_s = 60.0;   // one episode, seconds of camera time
  double fps = 0;             // pacing for files; 0 = the file's own rate (30 if unknown)
  int repeat_cap = 30;        // primitives, as in the simulator
  double hfov_deg = 36.0;     // the real camera's horizontal visual angle
  double action_timeout_s = 0.5;  // motors stop if no action arrives within this
  std::string states = "auto";    // state layout: auto (the server's), paper, rich or a spec
  // The robot's wheel kinematics in field units, for layouts with bearing (the dead-reckoned
  // memory of lost objects, common/last_seen_tracker.h); the defaults are the simulator's.
  vbrl::OdometryConfig odometry;
};

struct Summary {
  long long frames = 0, actions = 0, resends = 0, bad_actions = 0;
  std::string end = "duration";
};

class RealAgent {
 public:
  explicit RealAgent(const Options& o)
      : o_(o),
        camera_(o.camera),
        motors_(o.motors),
        participant_(o.domain),
        state_writer_(participant_, vbrl::topics::kState, vbrl::topics::control_loop_qos()),
        action_reader_(participant_, vbrl::topics::kAction, vbrl::topics::control_loop_qos(), {},
                       vbrl::topics::process_reply_partition()),
        waitset_(participant_) {
    waitset_.attach_reader(action_reader_.get());
    discretiser_config_.layout = vbrl::resolve_state_layout(o.states, participant_, 20s);
    discretiser_config_.odometry = o.odometry;
    report_.state_layout = discretiser_config_.layout.code();
    vbrl::dds::copy_string(report_.agent_id, o.agent_id);
    vbrl::dds::copy_string(report_.reply_partition, vbrl::topics::process_reply_partition());
    report_.episode = 1;
    report_.mode = vbrl_msg_MODE_EVAL;
    const double source_fps = camera_.fps() > 0 ? camera_.fps() : 30.0;
    frame_period_ = std::chrono::duration<double>(1.0 / (o.fps > 0 ? o.fps : source_fps));
    recorded_frame_s_ = 1.0 / source_fps;
  }

  Summary run() {
    // Only the report side: the server opens this process's reply partition on the first report.
    if (!vbrl::dds::wait_for_match(state_writer_, 1, 20s)) {
      throw std::runtime_error("no qserver found on DDS domain " + std::to_string(o_.domain));
    }
    const auto began = Clock::now();
    if (!grab()) throw vbrl::CameraError("camera " + camera_.name() + " gave no first frame");
    report_.state = state_;
    for (;;) {
      const std::optional<int> action = ask();
      if (!action) break;
      if (!execute(*action, began)) break;
    }
    motors_.stop();
    report_.seq += 1;
    report_.truncated = true;  // a real run ends by time, camera or operator, never by a sensed goal
    report_.state = state_;
    state_writer_.write(report_);
    return sum_;
  }

 private:
  // Publishes the report and waits for its action, resending; motors stop while waiting.
  std::optional<int> ask() {
    state_writer_.write(report_);
    auto sent = Clock::now();
    bool stopped = false;
    while (!g_stop) {
      waitset_.wait(20ms);
      std::optional<int> got;
      action_reader_.take_each([&](const vbrl_msg_ActionCommand& a) {
        if (std::strncmp(a.agent_id, report_.agent_id, sizeof a.agent_id) != 0 || a.seq != report_.seq || a.episode != report_.episode) return;
        if (!vbrl::valid_action_index(a.action)) {
          ++sum_.bad_actions;
          spdlog::warn("server sent action {} out of range; ignored", a.action);
          return;
        }
        got = a.action;
      });
      if (got) return got;
      if (!stopped && Clock::now() - sent > std::chrono::duration<double>(o_.action_timeout_s)) {
        motors_.stop();  // the remote brain is late: do not keep driving blind
        stopped = true;
      }
      if (Clock::now() - sent > 1s) {
        state_writer_.write(report_);
        ++sum_.resends;
        sent = Clock::now();
      }
    }
    sum_.end = "stopped by signal";
    return std::nullopt;
  }

  // One action: the primitive is sent every frame until the state changes or the cap.
  bool execute(int action, Clock::time_point began) {
    ++sum_.actions;
    const int before = state_;
    std::uint32_t primitives = 0;
    while (true) {
      motors_.send(vbrl::wheel_command(action));
      ++primitives;
      if (!grab(vbrl::wheel_command(action))) return false;
      if (state_ != before || int(primitives) >= o_.repeat_cap) break;
      if (g_stop) {
        sum_.end = "stopped by signal";
        return false;
      }
    }
    if (Clock::now() - began > std::chrono::duration<double>(o_.duration_s)) return false;
    report_.seq += 1;
    report_.state = state_;
    report_.primitives = primitives;
    report_.capped = state_ == before;
    return true;
  }

  // Next frame -> state. A file that ends stops the run normally; a live camera that stops
  // delivering is an error (the caller stops the motors first). `moved`: the command the
  // robot held since the last frame, dead-reckoned (bearing layouts) over the time between
  // the two frames: as measured for a live camera, the recording's frame period for a file
  // (whatever pace --fps replays it at).
  bool grab(std::optional<vbrl::WheelCommand> moved = std::nullopt) {
    const auto due = last_frame_ + std::chrono::duration_cast<Clock::duration>(frame_period_);
    if (camera_.is_file()) std::this_thread::sleep_until(due);
    last_frame_ = Clock::now();
    if (!camera_.next(frame_)) {
      if (!camera_.is_file()) {
        motors_.stop();
        throw vbrl::CameraError("camera " + camera_.name() + " stopped delivering frames after " + std::to_string(camera_.frames()));
      }
      sum_.end = "end of video";
      return false;
    }
    const auto previous = frame_arrived_;
    frame_arrived_ = Clock::now();
    ++sum_.frames;
    if (discretiser_.get() == nullptr) {
      camera_config_.image_width_px = frame_.cols;
      camera_config_.image_height_px = frame_.rows;
      camera_config_.hfov_deg = o_.hfov_deg;
      discretiser_ = std::make_unique<vbrl::Discretiser>(discretiser_config_, camera_config_);
    }
    if (moved) {
      const double dt_s = camera_.is_file() ? recorded_frame_s_ : std::chrono::duration<double>(frame_arrived_ - previous).count();
      discretiser_->move(*moved, dt_s);
    }
    state_ = discretiser_->index(detector_.detect(frame_));
    return true;
  }

  Options o_;
  vbrl::FrameSource camera_;
  vbrl::MotorSink motors_;
  vbrl::dds::Participant participant_;
  vbrl::dds::Writer<vbrl_msg_StateReport> state_writer_;
  vbrl::dds::Reader<vbrl_msg_ActionCommand> action_reader_;
  vbrl::dds::WaitSet waitset_;
  vbrl::BlobDetector detector_;
  vbrl::CameraConfig camera_config_;
  vbrl::DiscretiserConfig discretiser_config_;
  std::unique_ptr<vbrl::Discretiser> discretiser_;
  vbrl_msg_StateReport report_{};
  cv::Mat frame_;
  int state_ = 0;
  std::chrono::duration<double> frame_period_{1.0 / 30.0};  // pace of a file's replay
  double recorded_frame_s_ = 1.0 / 30.0;                    // a file's own frame period, s
  Clock::time_point last_frame_ = Clock::now();     // when the last frame was asked for
  Clock::time_point frame_arrived_ = Clock::now();  // when it came
  Summary sum_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  o.agent_id = std::string("real-") + host;
  bool json = false;
  CLI::App app{"real_agent: drive a real robot with vbrl's learned policy (camera -> qserver -> motors)"};
  app.add_option("--camera", o.camera, "V4L2 device (/dev/video0 or 0), video file, or stream URL (http://.../stream.mjpg)")->required();
  app.add_option("--motors", o.motors, "serial device (/dev/ttyUSB0), udp://HOST:PORT or tcp://HOST:PORT; protocol \"M <L> <R>\\n\"")->required();
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--agent-id", o.agent_id, "agent id on the wire");
  app.add_option("--duration", o.duration_s, "seconds to drive")->check(CLI::PositiveNumber);
  app.add_option("--fps", o.fps, "frame rate to replay a video file at (default: the file's)")->check(CLI::NonNegativeNumber);
  app.add_option("--hfov", o.hfov_deg, "the camera's horizontal visual angle, degrees")->check(CLI::Range(5.0, 170.0));
  app.add_option("--repeat-cap", o.repeat_cap, "most primitives one action may repeat")->check(CLI::Range(1, 1800));
  app.add_option("--wheel-speed", o.odometry.wheel_speed, "a wheel's forward speed, field units per second (bearing layouts)")
      ->check(CLI::PositiveNumber);
  app.add_option("--track", o.odometry.track, "distance between the wheels, field units (bearing layouts)")->check(CLI::PositiveNumber);
  app.add_option("--states", o.states, "state layout: auto (ask the server), paper, rich or a key=value spec");
  app.add_flag("--json", json, "print a JSON summary as the last line");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    RealAgent agent(o);
    const Summary s = agent.run();
    const nlohmann::json j = {{"frames", s.frames}, {"actions", s.actions}, {"resends", s.resends},
                              {"bad_actions", s.bad_actions}, {"end", s.end}};
    std::cout << (json ? j.dump() : "real_agent: " + std::to_string(s.frames) + " frames, " + std::to_string(s.actions) +
                                        " actions, ended: " + s.end) << std::endl;
    return 0;
  } catch (const vbrl::CameraError& e) {
    spdlog::error("real_agent: {} (motors stopped)", e.what());
    return 3;
  } catch (const std::exception& e) {
    spdlog::error("real_agent: {}", e.what());
    return 1;
  }
}
