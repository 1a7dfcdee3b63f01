// real_loop.h: one real robot driven by the server's policy, the paper's remote-brain loop
// of section 5.2, as a library beside the simulated fleet (sim_fleet.h); real_agent is its
// option parsing. One agent link on DDS (agent_channel.h, agent_link.h) in front of the real
// body: frames become states through the action repeater, the server's action is sent to the
// motors one primitive per frame until the state changes. Episodes end by the referee
// (refereed_body.h) when there is one: its ending call ends an episode and the next starts at
// its "ready"; without one the whole run is one evaluation episode. The motors are driven
// only through the motor watchdog, which stops them while the server is late. Reports left
// unanswered are resent (resend_timer.h); the episodes are counted in one tally
// (outcome_tally.h).
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/discretiser.h"
#include "robot_agent/link/action_repeater.h"
#include "robot_agent/link/agent_channel.h"
#include "robot_agent/link/agent_link.h"
#include "robot_agent/link/outcome_tally.h"
#include "robot_agent/link/resend_timer.h"
#include "robot_agent/real/loop_timing.h"
#include "robot_agent/real/real_body.h"
#include "robot_agent/real/refereed_body.h"
#include "robot_agent/referee/referee_listener.h"

namespace vbrl {

struct RealLoopOptions {
  RealBodyConfig body;            // camera, motors, watchdog (its stop flag is the loop's own)
  std::string agent_id;           // on the wire; real_agent's default is real-<host>
  int domain = 0;
  double duration_s = 60.0;       // the run, wall-clock seconds
  bool learn = false;             // learning mode (needs the referee)
  bool referee = false;           // episodes end by the referee's calls
  RefereeListenerConfig referee_config;  // robot name (default: the agent id), referee id
  int episodes = 0;               // with the referee: stop after this many episodes (0: no limit)
  double episode_time_s = 60.0;   // with the referee: an episode is cut after this long, seconds
  int repeat_cap = 30;            // primitives, as in the simulator
  double resend_after_s = 1.0;    // an unanswered report is sent again after this, seconds
  double server_wait_s = 30.0;    // the server silent this long after a report: ServerGone, seconds
  std::string states = "auto";    // state layout: auto (the server's), paper, rich or a spec
  std::string server_id;          // the qserver to attach to; empty = the first heard
  std::string role;               // the server's role the robot learns in (server/roles.h); empty = its first, the shooter
  // The robot's wheel kinematics in field units, for layouts with bearing (the dead-reckoned
  // memory of lost objects, common/last_seen_tracker.h); the defaults are the simulator's.
  OdometryConfig odometry;
  double report_every_s = 5.0;    // the timing line on the console, seconds
  std::string frames_csv;         // per-frame log, empty = none
};

struct RealSummary {
  long long frames = 0, actions = 0, resends = 0, bad_actions = 0, foreign = 0, watchdog_stops = 0, stale_frames = 0, reconnects = 0;
  long long refused_frames = 0;  // camera samples refused as no usable image (a ROS 2 camera's, ros2_image.h)
  // With --ros2-odom (ros2_odometry.h): frames whose motion odometry measured, frames the
  // commands had to count for, odometry messages refused.
  long long odometry_frames = 0, odometry_gaps = 0, odometry_refused = 0;
  long long server_conflicts = 0, fresh_ids = 0;  // agent_channel.h, agent_id.h
  // Episodes by how they ended: the referee's four calls (its "time up" is truncated, not
  // cut), or cut by the agent (the episode's or the run's time ran out, the run ended, a
  // "ready" came mid-episode, the server's answer was unusable).
  OutcomeTally outcomes;
  long long calls_between = 0;  // ending calls heard between episodes (no episode to end)
  std::string end = "duration";  // "duration", "episodes", "end of stream" or "stopped by signal"
  std::optional<RefereeListener::Counts> referee_counts;  // with a referee
  std::string referee_id;       // the referee bound, empty: none heard
  // real_agent --json: frames, actions, resends, ..., episodes, goals, ball_out, robot_out,
  // time_up, cut, and with a referee its counts.
  nlohmann::json to_json(const RealLoopOptions& o) const;
};

// The server stayed silent for server_wait_s after a report (real_agent's exit status 4).
struct ServerGone : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class RealLoop {
 public:
  // Opens the body (MotorError, CameraError), attaches to the server (std::runtime_error when
  // none is heard within 20 s). `stop` (the operator's signal) ends the run at the next
  // primitive; it outlives the loop.
  RealLoop(const RealLoopOptions& o, const std::atomic<bool>& stop);
  ~RealLoop();  // the motor watchdog stops asking the channel, which goes first
  RealLoop(const RealLoop&) = delete;
  RealLoop& operator=(const RealLoop&) = delete;

  // Drives episodes until the run ends; the motors are stopped and the link has left when it
  // returns. Throws CameraError when the camera stalls, ServerGone when the server is silent.
  RealSummary run();

 private:
  struct EpisodeEnd {
    bool run_over = false;      // the run ends with this episode
    bool next_at_once = false;  // the next episode starts without waiting for "ready"
  };

  bool over_time() const;
  EpisodeEnd run_episode(AgentLink& link, std::uint32_t episode, const ImageFeatures& first);
  EpisodeEnd finish(AgentLink& link, const ActionResult& last, bool run_ended);
  EpisodeEnd close(AgentLink& link, ActionResult last, bool run_over);
  Sight wait_ready(std::uint32_t ended);
  void send(const vbrl_msg_StateReport& r);
  void send_final(const vbrl_msg_StateReport& r);
  void on_frame(int state, int action);
  std::optional<AgentLink::Taken> await_action(AgentLink& link);
  void fill_summary(const AgentLink& link);
  void take_fresh_id(AgentLink& link);

  using Clock = std::chrono::steady_clock;
  RealLoopOptions o_;
  const std::atomic<bool>& stop_;
  RealBody body_;
  AgentChannel channel_;
  DiscretiserConfig discretiser_;
  std::unique_ptr<RefereeListener> referee_;  // with --referee / --learn
  std::unique_ptr<RefereedBody> refereed_;
  std::unique_ptr<ActionRepeater> repeater_;  // made at the first frame, which gives the image size
  ResendTimer resend_;
  RealSummary sum_;
  LoopTiming timing_;
  std::unique_ptr<FrameLog> frame_log_;
  Clock::time_point began_;
  Clock::time_point sent_at_;    // the report in flight was last sent (a resend restarts it)
  long long logged_frames_ = 1;  // frames seen by on_frame (the first opens the episode)
};

}  // namespace vbrl
