// real_agent: drives a real robot with the server's learned policy. Frames come from a
// camera (V4L2 device, video file or stream URL), go through the same blob detector and
// discretiser as sim_agent --vision render, and the server's greedy action is sent to the
// motors (serial port or network socket, protocol in motor_sink.h) one primitive per frame
// until the state changes: the paper's remote-brain loop of section 5.2. The server is
// asked in evaluation mode (a real robot has no goal sensor to give a reward), so it learns
// nothing from the real run. The motors are driven only through the motor watchdog
// (motor_watchdog.h), whose own thread stops them within 0.1 s when frames stop, when the
// server is late, on SIGINT/SIGTERM and on any error. Exit status: 0 when the run ends (its
// duration, the camera's end of stream, the operator's signal), 1 on a bad option or motor
// sink, 3 when the camera cannot be opened or stalls, 4 when the server stays away longer
// than --server-wait.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <optional>

#include "common/cli_checks.h"
#include "common/config_file.h"
#include "common/discretiser.h"
#include "robot_agent/action_repeater.h"
#include "robot_agent/agent_channel.h"
#include "robot_agent/agent_link.h"
#include "robot_agent/loop_timing.h"
#include "robot_agent/real_body.h"
#include "robot_agent/server_layout.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

struct Options {
  vbrl::RealBodyConfig body;
  std::string agent_id;
  int domain = 0;
  double duration_s = 60.0;       // one episode, seconds of camera time
  int repeat_cap = 30;            // primitives, as in the simulator
  double resend_after_s = 1.0;    // an unanswered report is sent again after this
  double server_wait_s = 30.0;    // the server silent this long after a report: give up (status 4)
  std::string states = "auto";    // state layout: auto (the server's), paper, rich or a spec
  std::string server_id;          // the qserver to attach to; empty = the first heard
  // The robot's wheel kinematics in field units, for layouts with bearing (the dead-reckoned
  // memory of lost objects, common/last_seen_tracker.h); the defaults are the simulator's.
  vbrl::OdometryConfig odometry;
  double report_every_s = 5.0;    // the timing line on the console
  std::string frames_csv;         // per-frame log, empty = none
};

struct Summary {
  long long frames = 0, actions = 0, resends = 0, bad_actions = 0, foreign = 0, watchdog_stops = 0, stale_frames = 0, reconnects = 0;
  std::string end = "duration";
};

struct ServerGone : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One agent link on DDS in front of the real body: the agent loop sim_agent's robots run,
// in evaluation mode (a real robot has no goal sensor to give a reward).
class RealAgent {
 public:
  explicit RealAgent(const Options& o) : o_(o), body_(with_stop(o.body)), channel_(o.domain), timing_(o.report_every_s) {
    const vbrl::AttachedServer server = vbrl::attach_to_server(o.states, o.server_id, channel_.participant(), 20s);
    channel_.attach(server.participant, server.server_id, server.layout.code(), !o.server_id.empty());
    discretiser_.layout = server.layout;
    discretiser_.odometry = o.odometry;
    if (!o.frames_csv.empty()) frame_log_ = std::make_unique<vbrl::FrameLog>(o.frames_csv, server.layout);
  }

  Summary run() {
    channel_.connect(20s, false);
    vbrl::AgentLink link({o_.agent_id, channel_.reply_partition(), discretiser_.layout, vbrl::AgentMode::kEval, o_.resend_after_s,
                          vbrl::AgentBody::kReal});
    const auto began = Clock::now();
    const vbrl::Sight first = body_.first();
    repeater_ = std::make_unique<vbrl::ActionRepeater>(discretiser_, body_.camera(), o_.repeat_cap);
    std::uint32_t episode = 1;
    send(link.open(episode, repeater_->begin(first.features)));
    vbrl::ActionResult last;
    for (;;) {
      const std::optional<vbrl::AgentLink::Taken> answer = await_action(link);
      if (!answer) break;
      if (answer->kind == vbrl::AgentLink::Answered::kOutOfRange) {  // unusable: stop, end the episode, go on
        body_.stop();
        send(link.end_episode());
        send(link.open(++episode, repeater_->state()));
        continue;
      }
      ++sum_.actions;
      last = repeater_->execute(body_, answer->action, [&](int state) { on_frame(began, state, answer->action); });
      if (last.truncated) break;
      if (Clock::now() - began > std::chrono::duration<double>(o_.duration_s)) break;
      send(link.report(last));
    }
    body_.stop();
    // A real run ends by time, camera or operator, never by a sensed goal.
    last.state = repeater_->state();
    last.truncated = true;
    channel_.send(link.report(last));  // the episode's end: no answer to wait for
    channel_.flush();
    channel_.leave(link.last_report(), link.last_request(), false);
    channel_.flush();
    sum_.end = g_stop ? "stopped by signal" : body_.ended() ? "end of stream" : "duration";
    sum_.frames = body_.frames();
    sum_.bad_actions = long(link.bad_actions());
    sum_.foreign = long(channel_.foreign());
    sum_.watchdog_stops = body_.watchdog().watchdog_stops();
    sum_.stale_frames = body_.stale_frames();
    sum_.reconnects = body_.reconnects();
    return sum_;
  }

 private:
  static vbrl::RealBodyConfig with_stop(vbrl::RealBodyConfig c) {
    c.stop = &g_stop;
    return c;
  }

  // A report that waits for its answer: the watchdog times the server from now.
  void send(const vbrl_msg_StateReport& r) {
    channel_.send(r);
    channel_.flush();
    body_.watchdog().report_sent();
    sent_at_ = Clock::now();
  }

  void on_frame(Clock::time_point began, int state, int action) {
    if (body_.frames() == logged_frames_) return;  // the run ended on this primitive: no new frame
    logged_frames_ = body_.frames();
    timing_.frame(body_.frame_age_ms(), body_.vision_ms());
    if (frame_log_) {
      frame_log_->row(std::chrono::duration<double>(Clock::now() - began).count(), body_.frames(), body_.seen(), state, action,
                      body_.frame_age_ms(), body_.vision_ms());
    }
    if (const std::string line = timing_.line_if_due(); !line.empty()) spdlog::info("{}", line);
  }

  // Waits for the answer to the report in flight, resending it; the watchdog stops the motors
  // while the remote brain is late. nullopt: the operator stopped the run. Throws ServerGone
  // after --server-wait without an answer.
  std::optional<vbrl::AgentLink::Taken> await_action(vbrl::AgentLink& link) {
    const auto asked = Clock::now();
    while (!g_stop) {
      channel_.wait(20ms);
      std::optional<vbrl::AgentLink::Taken> got;
      channel_.take(
          [&](const vbrl_msg_ActionCommand& a) {
            if (got) return;
            const vbrl::AgentLink::Taken t = link.take_action(a);
            if (t.kind != vbrl::AgentLink::Answered::kNotOurs) got = t;
          },
          [](const vbrl_msg_Mission&) {});
      if (got) {
        body_.watchdog().answered();
        timing_.round_trip(std::chrono::duration<double, std::milli>(Clock::now() - sent_at_).count());
        return got;
      }
      const auto now = Clock::now();
      if (now - asked > std::chrono::duration<double>(o_.server_wait_s)) {
        throw ServerGone("no answer from qserver for " + std::to_string(o_.server_wait_s) + " s");
      }
      if (link.overdue(now)) {
        link.resent(now);
        send(link.last_report());
        ++sum_.resends;
      }
    }
    return std::nullopt;
  }

  Options o_;
  vbrl::RealBody body_;
  vbrl::AgentChannel channel_;
  vbrl::DiscretiserConfig discretiser_;
  std::unique_ptr<vbrl::ActionRepeater> repeater_;  // made at the first frame, which gives the image size
  Summary sum_;
  vbrl::LoopTiming timing_;
  std::unique_ptr<vbrl::FrameLog> frame_log_;
  Clock::time_point sent_at_;  // the report in flight was sent (resends do not restart it)
  long long logged_frames_ = 1;  // frames seen by on_frame (the first opens the episode)
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  o.agent_id = std::string("real-") + host;
  bool json = false;
  CLI::App app{"real_agent: drive a real robot with vbrl's learned policy (camera -> qserver -> motors)"};
  app.option_defaults()->always_capture_default();
  app.add_option("--camera", o.body.camera, "V4L2 device (/dev/video0 or 0), video file, or stream URL (http://.../stream.mjpg)")->required();
  app.add_option("--motors", o.body.motors, "serial device (/dev/ttyUSB0), udp://HOST:PORT or tcp://HOST:PORT; protocol \"M <L> <R>\\n\"")->required();
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--agent-id", o.agent_id, "agent id on the wire");
  app.add_option("--duration", o.duration_s, "seconds to drive (wall clock)")->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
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
  app.add_option("--server", o.server_id, "the qserver to attach to, by the server_id of its status (default: the first heard)");
  app.add_option("--states", o.states, "state layout: auto (ask the server), paper, rich or a key=value spec");
  app.add_flag("--json", json, "print a JSON summary as the last line");
  vbrl::config::add_config_file(app, "real_agent");
  CLI11_PARSE(app, argc, argv);
  if (vbrl::config::announce(app, "real_agent", vbrl::config::effective_options(app), vbrl::config::AnnounceTo::kStderr)) return 0;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    RealAgent agent(o);
    const Summary s = agent.run();
    const nlohmann::json j = {{"frames", s.frames}, {"actions", s.actions}, {"resends", s.resends},
                              {"bad_actions", s.bad_actions}, {"foreign_messages", s.foreign}, {"watchdog_stops", s.watchdog_stops},
                              {"stale_frames", s.stale_frames}, {"reconnects", s.reconnects}, {"end", s.end}};
    std::cout << (json ? j.dump() : "real_agent: " + std::to_string(s.frames) + " frames, " + std::to_string(s.actions) +
                                        " actions, ended: " + s.end) << std::endl;
    return 0;
  } catch (const vbrl::CameraError& e) {
    spdlog::error("real_agent: {} (motors stopped)", e.what());
    return 3;
  } catch (const ServerGone& e) {
    spdlog::error("real_agent: {} (motors stopped)", e.what());
    return 4;
  } catch (const std::exception& e) {
    spdlog::error("real_agent: {}", e.what());
    return 1;
  }
}
