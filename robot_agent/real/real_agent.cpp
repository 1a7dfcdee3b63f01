// real_agent: drives a real robot with the server's policy. Frames come from a camera (V4L2
// device, video file or stream URL), go through the same blob detector and discretiser as
// sim_agent --vision render, and the server's action is sent to the motors (serial port or
// network socket, protocol in motor_sink.h) one primitive per frame until the state changes:
// the paper's remote-brain loop of section 5.2. A robot has no goal sensor, so its episodes
// end by a referee (topic vbrl/referee, referee_listener.h: robot_emulator, referee keys or
// referee camera): with --referee or --learn the referee's call ends an episode (reward 1 for
// a goal) and the next starts at its "ready"; --learn asks the server in learning mode, so the
// real robot learns on the table beside the simulated ones. Without a referee the whole run is
// one evaluation episode. The motors are driven only through the motor watchdog
// (motor_watchdog.h), whose own thread stops them within 0.1 s when frames stop, when the
// server is late, on SIGINT/SIGTERM and on any error. Exit status: 0 when the run ends (its
// duration or episodes, the camera's end of stream, the operator's signal), 1 on a bad option
// or motor sink, 3 when the camera cannot be opened or stalls, 4 when the server stays away
// longer than --server-wait.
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
#include "robot_agent/link/action_repeater.h"
#include "robot_agent/link/agent_channel.h"
#include "robot_agent/link/agent_id.h"
#include "robot_agent/link/agent_link.h"
#include "robot_agent/real/loop_timing.h"
#include "robot_agent/real/real_body.h"
#include "robot_agent/referee/referee_listener.h"
#include "robot_agent/link/server_layout.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

struct Options {
  vbrl::RealBodyConfig body;
  std::string agent_id;
  int domain = 0;
  double duration_s = 60.0;       // the run, wall-clock seconds
  bool learn = false;             // learning mode (needs the referee)
  bool referee = false;           // episodes end by the referee's calls
  vbrl::RefereeListenerConfig referee_config;  // robot name (default: the agent id), referee id
  int episodes = 0;               // with the referee: stop after this many episodes (0: no limit)
  double episode_time_s = 60.0;   // with the referee: an episode is cut after this long, seconds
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
  long long server_conflicts = 0, fresh_ids = 0;  // agent_channel.h, agent_id.h
  // Episodes by how they ended: the referee's four calls, or cut (the episode's or the run's time
  // ran out, a "ready" came mid-episode, the server's answer was unusable).
  long long episodes = 0, goals = 0, ball_out = 0, robot_out = 0, time_up = 0, cut = 0;
  long long calls_between = 0;  // ending calls heard between episodes (no episode to end)
  std::string end = "duration";
};

struct ServerGone : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The real body with the referee's word on how the episode stands: an ending call ends the
// action in progress with that outcome; "ready" in mid-episode (the robot was placed again)
// cuts the episode, and the next one starts at once.
class RefereedBody final : public vbrl::Body {
 public:
  RefereedBody(vbrl::RealBody& body, vbrl::RefereeListener* referee) : body_(body), referee_(referee) {}
  vbrl::Sight primitive(const vbrl::WheelCommand& command) override {
    vbrl::Sight sight = body_.primitive(command);
    if (sight.outcome != vbrl::Outcome::kRunning || !referee_) return sight;
    if (const std::optional<vbrl::RefereeSignal> call = referee_->next()) {
      last_ = call;
      sight.outcome = vbrl::outcome_of(*call).value_or(vbrl::Outcome::kTruncated);
    }
    return sight;
  }
  void new_episode() { last_.reset(); }
  const std::optional<vbrl::RefereeSignal>& call() const { return last_; }  // the call that ended the episode

 private:
  vbrl::RealBody& body_;
  vbrl::RefereeListener* referee_;
  std::optional<vbrl::RefereeSignal> last_;
};

// One agent link on DDS in front of the real body: the agent loop sim_agent's robots run,
// episode after episode as the referee calls them (or one evaluation episode without one).
class RealAgent {
 public:
  explicit RealAgent(const Options& o) : o_(o), body_(with_stop(o.body)), channel_(o.domain), timing_(o.report_every_s) {
    const vbrl::AttachedServer server = vbrl::attach_to_server(o.states, o.server_id, channel_.participant(), 20s);
    channel_.attach(server.participant, server.server_id, server.layout.code(), !o.server_id.empty());
    discretiser_.layout = server.layout;
    discretiser_.odometry = o.odometry;
    if (o.referee) referee_ = std::make_unique<vbrl::RefereeListener>(channel_.participant(), o.referee_config);
    refereed_ = std::make_unique<RefereedBody>(body_, referee_.get());
    if (!o.frames_csv.empty()) frame_log_ = std::make_unique<vbrl::FrameLog>(o.frames_csv, server.layout);
  }

  Summary run() {
    channel_.connect(20s, false);
    vbrl::AgentLink link({o_.agent_id, channel_.reply_partition(), discretiser_.layout,
                          o_.learn ? vbrl::AgentMode::kLearn : vbrl::AgentMode::kEval, o_.resend_after_s, vbrl::AgentBody::kReal});
    began_ = Clock::now();
    vbrl::Sight start = body_.first();
    repeater_ = std::make_unique<vbrl::ActionRepeater>(discretiser_, body_.camera(), o_.repeat_cap);
    if (referee_) referee_->clear();  // calls from before this run are not about its episodes
    for (std::uint32_t episode = 1;; ++episode) {
      const EpisodeEnd end = run_episode(link, episode, start.features);
      if (end.run_over || (o_.episodes > 0 && sum_.episodes >= o_.episodes)) break;
      start = end.next_at_once ? body_.fresh() : wait_ready(episode);
      if (start.outcome != vbrl::Outcome::kRunning) break;
    }
    body_.stop();
    channel_.flush();
    channel_.leave(link.last_report(), link.last_request(), false);
    channel_.flush();
    sum_.end = g_stop ? "stopped by signal" : body_.ended() ? "end of stream" : over_time() ? "duration" : "episodes";
    sum_.frames = body_.frames();
    sum_.bad_actions = long(link.bad_actions());
    sum_.foreign = long(channel_.foreign());
    sum_.server_conflicts = long(channel_.conflicts());
    sum_.watchdog_stops = body_.watchdog().watchdog_stops();
    sum_.stale_frames = body_.stale_frames();
    sum_.reconnects = body_.reconnects();
    return sum_;
  }

  const vbrl::RefereeListener* referee() const { return referee_.get(); }

 private:
  struct EpisodeEnd {
    bool run_over = false;      // the run ends with this episode
    bool next_at_once = false;  // the next episode starts without waiting for "ready"
  };

  static vbrl::RealBodyConfig with_stop(vbrl::RealBodyConfig c) {
    c.stop = &g_stop;
    return c;
  }

  bool over_time() const { return Clock::now() - began_ > std::chrono::duration<double>(o_.duration_s); }

  // One episode from the frame `first`: actions until the referee ends it, the episode's time
  // runs out (with a referee), the server's answer is unusable, or the run ends.
  EpisodeEnd run_episode(vbrl::AgentLink& link, std::uint32_t episode, const vbrl::ImageFeatures& first) {
    const auto opened = Clock::now();
    refereed_->new_episode();
    send(link.open(episode, repeater_->begin(first)));
    vbrl::ActionResult last;
    last.state = repeater_->state();
    for (;;) {
      const std::optional<vbrl::AgentLink::Taken> answer = await_action(link);
      if (!answer) return close(link, last, true);  // the operator's signal
      if (answer->kind == vbrl::AgentLink::Answered::kOutOfRange) {  // unusable: stop, end the episode, go on
        body_.stop();
        send_final(link.end_episode());
        ++sum_.cut;
        return {false, true};
      }
      ++sum_.actions;
      last = repeater_->execute(*refereed_, answer->action, [&](int state) { on_frame(state, answer->action); });
      const bool run_ended = g_stop || body_.ended();
      if (last.terminated || last.truncated) return finish(link, last, run_ended);
      const bool episode_over = referee_ && Clock::now() - opened > std::chrono::duration<double>(o_.episode_time_s);
      if (over_time() || episode_over) return close(link, last, over_time());
      send(link.report(last));
    }
  }

  // The episode ended by the referee, or by the run's end: its last report, no answer to wait for.
  EpisodeEnd finish(vbrl::AgentLink& link, const vbrl::ActionResult& last, bool run_ended) {
    body_.stop();
    send_final(link.report(last));
    const std::optional<vbrl::RefereeSignal>& call = refereed_->call();
    ++sum_.episodes;
    if (!call) return {true, false};  // the camera's end or the operator's signal
    spdlog::info("real_agent: episode {} ended by the referee: {}", link.last_report().episode, vbrl::referee_signal_name(*call));
    switch (*call) {
      case vbrl::RefereeSignal::kGoal: ++sum_.goals; break;
      case vbrl::RefereeSignal::kBallOut: ++sum_.ball_out; break;
      case vbrl::RefereeSignal::kRobotOut: ++sum_.robot_out; break;
      case vbrl::RefereeSignal::kTimeUp: ++sum_.time_up; break;
      case vbrl::RefereeSignal::kReady: ++sum_.cut; return {run_ended, true};
    }
    return {run_ended || !referee_, false};
  }

  // Cuts the episode in flight (its time, or the run's, ran out): truncated in the last state seen.
  EpisodeEnd close(vbrl::AgentLink& link, vbrl::ActionResult last, bool run_over) {
    body_.stop();
    last.truncated = true;
    last.terminated = false;
    last.reward = 0;
    last.primitives = 0;
    send_final(link.report(last));
    ++sum_.episodes;
    ++sum_.cut;
    return {run_over || !referee_, false};
  }

  // Between two episodes, motors stopped: frames go on being taken (a stalled camera is still
  // noticed) until the referee says "ready"; the first frame after it starts the next episode.
  // kTruncated when the run ends first.
  vbrl::Sight wait_ready(std::uint32_t ended) {
    spdlog::info("real_agent: episode {} over, motors stopped; waiting for the referee's ready", ended);
    for (;;) {
      if (over_time()) return {{}, 0.0, vbrl::Outcome::kTruncated};
      const vbrl::Sight frame = body_.fresh();
      if (frame.outcome != vbrl::Outcome::kRunning) return frame;
      while (const std::optional<vbrl::RefereeSignal> call = referee_->next()) {
        if (*call == vbrl::RefereeSignal::kReady) return body_.fresh();
        ++sum_.calls_between;
      }
    }
  }

  // A report that waits for its answer: the watchdog times the server from now.
  void send(const vbrl_msg_StateReport& r) {
    channel_.send(r);
    channel_.flush();
    body_.watchdog().report_sent();
    sent_at_ = Clock::now();
  }
  // The report that ends an episode: the server answers none.
  void send_final(const vbrl_msg_StateReport& r) {
    channel_.send(r);
    channel_.flush();
  }

  void on_frame(int state, int action) {
    if (body_.frames() == logged_frames_) return;  // the run ended on this primitive: no new frame
    logged_frames_ = body_.frames();
    timing_.frame(body_.frame_age_ms(), body_.vision_ms());
    if (frame_log_) {
      frame_log_->row(std::chrono::duration<double>(Clock::now() - began_).count(), body_.frames(), body_.seen(), state, action,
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
        if (link.opening_unanswered() && channel_.server_live()) take_fresh_id(link);
        link.resent(now);
        send(link.last_report());
        ++sum_.resends;
      }
    }
    return std::nullopt;
  }

  // The server refuses the id (agent_id.h): the run goes on under a fresh one.
  void take_fresh_id(vbrl::AgentLink& link) {
    const std::string refused = link.agent_id();
    link.rename(vbrl::fresh_agent_id(o_.agent_id));
    ++sum_.fresh_ids;
    spdlog::warn("real_agent: {} unanswered through {} resends while qserver is live (its id is owned by another participant); now {}",
                 refused, vbrl::kResendsBeforeFreshId, link.agent_id());
  }

  Options o_;
  vbrl::RealBody body_;
  vbrl::AgentChannel channel_;
  vbrl::DiscretiserConfig discretiser_;
  std::unique_ptr<vbrl::RefereeListener> referee_;  // with --referee / --learn
  std::unique_ptr<RefereedBody> refereed_;
  std::unique_ptr<vbrl::ActionRepeater> repeater_;  // made at the first frame, which gives the image size
  Summary sum_;
  vbrl::LoopTiming timing_;
  std::unique_ptr<vbrl::FrameLog> frame_log_;
  Clock::time_point began_;
  Clock::time_point sent_at_;  // the report in flight was sent (resends do not restart it)
  long long logged_frames_ = 1;  // frames seen by on_frame (the first opens the episode)
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  bool json = false;
  CLI::App app{"real_agent: drive a real robot with vbrl's learned policy (camera -> qserver -> motors)"};
  app.option_defaults()->always_capture_default();
  app.add_option("--camera", o.body.camera, "V4L2 device (/dev/video0 or 0), video file, or stream URL (http://.../stream.mjpg)")->required();
  app.add_option("--motors", o.body.motors, "serial device (/dev/ttyUSB0), udp://HOST:PORT or tcp://HOST:PORT; protocol \"M <L> <R>\\n\"")->required();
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
  app.add_flag("--learn", o.learn, "learn on the server's table (learning mode); episodes end by the referee (implies --referee)");
  app.add_flag("--referee", o.referee, "episodes end by the referee's calls on vbrl/referee and start at its \"ready\"");
  app.add_option("--referee-robot", o.referee_config.robot, "the robot name the referee calls (default: the agent id)");
  app.add_option("--referee-id", o.referee_config.referee_id, "listen only to this referee (default: the first heard)");
  app.add_option("--episodes", o.episodes, "with the referee: stop after this many episodes (0: no limit)")->check(CLI::NonNegativeNumber);
  app.add_option("--episode-time", o.episode_time_s, "with the referee: an episode is cut after this long, seconds (wall clock)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_flag("--json", json, "print a JSON summary as the last line");
  vbrl::config::add_config_file(app, "real_agent");
  CLI11_PARSE(app, argc, argv);
  if (vbrl::config::announce(app, "real_agent", vbrl::config::effective_options(app), vbrl::config::AnnounceTo::kStderr)) return 0;
  o.referee = o.referee || o.learn;
  const std::string robot_name = o.agent_id.empty() ? "real-" + vbrl::short_host_name() : o.agent_id;
  if (o.referee_config.robot.empty()) o.referee_config.robot = robot_name;
  if (o.agent_id.empty()) o.agent_id = vbrl::fresh_agent_id(robot_name);  // real-<host>-<random>: no peer can claim it first
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    RealAgent agent(o);
    const Summary s = agent.run();
    nlohmann::json j = {{"frames", s.frames}, {"actions", s.actions}, {"resends", s.resends},
                        {"bad_actions", s.bad_actions}, {"foreign_messages", s.foreign}, {"server_conflicts", s.server_conflicts},
                        {"fresh_ids", s.fresh_ids}, {"watchdog_stops", s.watchdog_stops},
                        {"stale_frames", s.stale_frames}, {"reconnects", s.reconnects}, {"end", s.end},
                        {"mode", o.learn ? "learn" : "eval"}, {"episodes", s.episodes}, {"goals", s.goals},
                        {"ball_out", s.ball_out}, {"robot_out", s.robot_out}, {"time_up", s.time_up}, {"cut", s.cut}};
    if (const vbrl::RefereeListener* r = agent.referee()) {
      const auto& c = r->counts();
      j["referee"] = {{"id", r->referee()}, {"calls", c.taken}, {"bad", c.bad}, {"foreign", c.foreign},
                      {"repeated", c.repeated}, {"other_robot", c.other_robot}, {"overflowed", c.overflowed},
                      {"between_episodes", s.calls_between}};
    }
    std::cout << (json ? j.dump() : "real_agent: " + std::to_string(s.frames) + " frames, " + std::to_string(s.actions) +
                                        " actions, " + std::to_string(s.episodes) + " episodes, " + std::to_string(s.goals) + " goals, ended: " + s.end) << std::endl;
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
