// real_loop.cpp: the real robot's episodes, actions, resends and summary.
#include "robot_agent/real/real_loop.h"

#include <spdlog/spdlog.h>

#include "robot_agent/link/agent_id.h"
#include "robot_agent/link/server_layout.h"

namespace vbrl {

namespace {

using namespace std::chrono_literals;

RealBodyConfig with_stop(RealBodyConfig c, const std::atomic<bool>& stop) {
  c.stop = &stop;
  return c;
}

}  // namespace

RealLoop::RealLoop(const RealLoopOptions& o, const std::atomic<bool>& stop)
    : o_(o), stop_(stop), body_(with_stop(o.body, stop)), channel_(o.domain), timing_(o.report_every_s) {
  const AttachedServer server = attach_to_server(o.states, o.server_id, channel_.participant(), 20s, o.role);
  channel_.attach(server.participant, server.server_id, server.status_layout_code, !o.server_id.empty());
  discretiser_.layout = server.layout;
  discretiser_.odometry = o.odometry;
  discretiser_.keeper_eye.top_speed = o.odometry.wheel_speed;  // a goalie layout: the slide at FF is a wheel's speed
  if (o.referee) referee_ = std::make_unique<RefereeListener>(channel_.participant(), o.referee_config);
  refereed_ = std::make_unique<RefereedBody>(body_, referee_.get());
  if (!o.frames_csv.empty()) frame_log_ = std::make_unique<FrameLog>(o.frames_csv, server.layout);
  // A killed server stops the motors about one status lease later, mid-action or not; the
  // action loop then finds it silent (ServerGone after server_wait_s) or follows its restart.
  body_.watchdog().watch_server([this] { return channel_.server_lost(); });
}

RealLoop::~RealLoop() { body_.watchdog().watch_server({}); }

RealSummary RealLoop::run() {
  channel_.connect(20s, false);
  AgentLink link({o_.agent_id, channel_.reply_partition(), discretiser_.layout, o_.learn ? AgentMode::kLearn : AgentMode::kEval,
                  o_.resend_after_s, AgentBody::kReal, o_.role});
  began_ = Clock::now();
  Sight start = body_.first();
  repeater_ = std::make_unique<ActionRepeater>(discretiser_, body_.camera(), o_.repeat_cap);
  if (referee_) referee_->clear();  // calls from before this run are not about its episodes
  for (std::uint32_t episode = 1;; ++episode) {
    const EpisodeEnd end = run_episode(link, episode, start.features);
    if (end.run_over || (o_.episodes > 0 && sum_.outcomes.episodes >= o_.episodes)) break;
    start = end.next_at_once ? body_.fresh() : wait_ready(episode);
    if (start.outcome != Outcome::kRunning) break;
  }
  body_.stop();
  channel_.flush();
  channel_.leave(link.last_report(), link.last_request(), false);
  channel_.flush();
  fill_summary(link);
  return sum_;
}

void RealLoop::fill_summary(const AgentLink& link) {
  sum_.end = stop_ ? "stopped by signal" : body_.ended() ? "end of stream" : over_time() ? "duration" : "episodes";
  sum_.frames = body_.frames();
  sum_.resends = resend_.resends();
  sum_.bad_actions = long(link.bad_actions());
  sum_.foreign = long(channel_.foreign());
  sum_.server_conflicts = long(channel_.conflicts());
  sum_.watchdog_stops = body_.watchdog().watchdog_stops();
  sum_.stale_frames = body_.stale_frames();
  sum_.reconnects = body_.reconnects();
  sum_.refused_frames = body_.refused_frames();
  sum_.odometry_frames = body_.odometry_frames();
  sum_.odometry_gaps = body_.odometry_gaps();
  sum_.odometry_refused = body_.odometry_refused();
  if (referee_) {
    sum_.referee_counts = referee_->counts();
    sum_.referee_id = referee_->referee();
  }
}

bool RealLoop::over_time() const { return Clock::now() - began_ > std::chrono::duration<double>(o_.duration_s); }

// One episode from the frame `first`: actions until the referee ends it, the episode's time
// runs out (with a referee), the server's answer is unusable, or the run ends.
RealLoop::EpisodeEnd RealLoop::run_episode(AgentLink& link, std::uint32_t episode, const ImageFeatures& first) {
  const auto opened = Clock::now();
  refereed_->new_episode();
  send(link.open(episode, repeater_->begin(first)));
  ActionResult last;
  last.state = repeater_->state();
  for (;;) {
    const std::optional<AgentLink::Taken> answer = await_action(link);
    if (!answer) return close(link, last, true);  // the operator's signal
    if (answer->kind == AgentLink::Answered::kOutOfRange) {  // unusable: stop, end the episode, go on
      body_.stop();
      send_final(link.end_episode());
      sum_.outcomes.add_cut();
      return {false, true};
    }
    ++sum_.actions;
    last = repeater_->execute(*refereed_, answer->action, [&](int state) { on_frame(state, answer->action); });
    const bool run_ended = stop_ || body_.ended();
    if (last.terminated || last.truncated) return finish(link, last, run_ended);
    const bool episode_over = referee_ && Clock::now() - opened > std::chrono::duration<double>(o_.episode_time_s);
    if (over_time() || episode_over) return close(link, last, over_time());
    send(link.report(last));
  }
}

// The episode ended by the referee, or by the run's end: its last report, no answer to wait for.
RealLoop::EpisodeEnd RealLoop::finish(AgentLink& link, const ActionResult& last, bool run_ended) {
  body_.stop();
  send_final(link.report(last));
  const std::optional<RefereeSignal>& call = refereed_->call();
  if (!call) {  // the camera's end or the operator's signal
    sum_.outcomes.add_cut();
    return {true, false};
  }
  spdlog::info("real_agent: episode {} ended by the referee: {}", link.last_report().episode, referee_signal_name(*call));
  if (*call == RefereeSignal::kReady) {  // the robot was placed again mid-episode
    sum_.outcomes.add_cut();
    return {run_ended, true};
  }
  sum_.outcomes.add(*outcome_of(*call));
  return {run_ended || !referee_, false};
}

// Cuts the episode in flight (its time, or the run's, ran out): truncated in the last state seen.
RealLoop::EpisodeEnd RealLoop::close(AgentLink& link, ActionResult last, bool run_over) {
  body_.stop();
  last.truncated = true;
  last.terminated = false;
  last.reward = 0;
  last.primitives = 0;
  send_final(link.report(last));
  sum_.outcomes.add_cut();
  return {run_over || !referee_, false};
}

// Between two episodes, motors stopped: frames go on being taken (a stalled camera is still
// noticed) until the referee says "ready"; the first frame after it starts the next episode.
// kTruncated when the run ends first.
Sight RealLoop::wait_ready(std::uint32_t ended) {
  spdlog::info("real_agent: episode {} over, motors stopped; waiting for the referee's ready", ended);
  for (;;) {
    if (over_time()) return {{}, 0.0, Outcome::kTruncated, std::nullopt};
    const Sight frame = body_.fresh();
    if (frame.outcome != Outcome::kRunning) return frame;
    while (const std::optional<RefereeSignal> call = referee_->next()) {
      if (*call == RefereeSignal::kReady) return body_.fresh();
      ++sum_.calls_between;
    }
  }
}

// A report that waits for its answer: the watchdog times the server from now.
void RealLoop::send(const vbrl_msg_StateReport& r) {
  channel_.send(r);
  channel_.flush();
  body_.watchdog().report_sent();
  sent_at_ = Clock::now();
}

// The report that ends an episode: the server answers none.
void RealLoop::send_final(const vbrl_msg_StateReport& r) {
  channel_.send(r);
  channel_.flush();
}

void RealLoop::on_frame(int state, int action) {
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
// after server_wait_s without an answer.
std::optional<AgentLink::Taken> RealLoop::await_action(AgentLink& link) {
  const auto asked = Clock::now();
  while (!stop_) {
    channel_.wait(20ms);
    std::optional<AgentLink::Taken> got;
    channel_.take(
        [&](const vbrl_msg_ActionCommand& a) {
          if (got) return;
          const AgentLink::Taken t = link.take_action(a);
          if (t.kind != AgentLink::Answered::kNotOurs) got = t;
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
    if (link.overdue(now) && link.opening_unanswered() && channel_.server_live()) take_fresh_id(link);
    if (resend_.resend_if_overdue(link, channel_, now)) {
      channel_.flush();
      body_.watchdog().report_sent();
      sent_at_ = Clock::now();
    }
  }
  return std::nullopt;
}

// The server refuses the id (agent_id.h): the run goes on under a fresh one.
void RealLoop::take_fresh_id(AgentLink& link) {
  const std::string refused = link.agent_id();
  link.rename(fresh_agent_id(o_.agent_id));
  ++sum_.fresh_ids;
  spdlog::warn("real_agent: {} unanswered through {} resends while qserver is live (its id is owned by another participant); now {}",
               refused, kResendsBeforeFreshId, link.agent_id());
}

nlohmann::json RealSummary::to_json(const RealLoopOptions& o) const {
  nlohmann::json j = outcomes.to_json();
  j.update({{"frames", frames}, {"actions", actions}, {"resends", resends}, {"bad_actions", bad_actions},
            {"foreign_messages", foreign}, {"server_conflicts", server_conflicts}, {"fresh_ids", fresh_ids},
            {"watchdog_stops", watchdog_stops}, {"stale_frames", stale_frames},
            {"reconnects", reconnects}, {"refused_frames", refused_frames}, {"end", end}, {"mode", o.learn ? "learn" : "eval"}, {"time_up", outcomes.time_up()},
            {"cut", outcomes.cut}, {"odometry_frames", odometry_frames}, {"odometry_gaps", odometry_gaps},
            {"odometry_refused", odometry_refused}});
  if (referee_counts) {
    const RefereeListener::Counts& c = *referee_counts;
    j["referee"] = {{"id", referee_id}, {"calls", c.taken}, {"bad", c.bad}, {"foreign", c.foreign}, {"repeated", c.repeated},
                    {"other_robot", c.other_robot}, {"overflowed", c.overflowed}, {"between_episodes", calls_between}};
  }
  return j;
}

}  // namespace vbrl
