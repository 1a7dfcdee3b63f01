// keeper_field.cpp: the fields' event loop and each field's primitive-by-primitive stepping.
#include "robot_agent/sim/keeper_field.h"

#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

#include "common/discretiser.h"
#include "common/start_sampler.h"
#include "common/wire_string.h"
#include "robot_agent/link/agent_channel.h"
#include "robot_agent/link/agent_id.h"
#include "robot_agent/link/agent_link.h"
#include "robot_agent/link/resend_timer.h"
#include "robot_agent/link/server_layout.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/keeper_script.h"

namespace vbrl {
namespace {

using Clock = std::chrono::steady_clock;

DiscretiserConfig with_odometry(const SimRobotConfig& rc) {
  DiscretiserConfig d = rc.discretiser;
  d.odometry.wheel_speed = rc.physics.wheel_speed;
  return d;
}

// One field: its two links, its world, the shooter's discretiser and the keeper's body.
struct Field {
  Field(const AgentLinkConfig& shooter_link, const AgentLinkConfig& keeper_link, const KeeperFieldOptions& o)
      : shooter(shooter_link),
        keeper(keeper_link),
        world(o.robot.physics),
        sight(with_odometry(o.robot), o.robot.camera),
        body(o.keeper),
        placer(KeeperLevel{0.0}, o.robot.physics) {
    keeper_index = placer.join(world, kKeeperAgentId);
  }
  AgentLink shooter, keeper;
  SimWorld world;
  Discretiser sight;      // the shooter's
  KeeperBody body;
  KeeperScript placer;    // places the keeper's robot at its start; the body drives it
  int keeper_index = 1;
  std::uint32_t episode = 0;
  long long run_index = 0;
  bool done = false;
  std::optional<StartConfig> start;  // learning: the shooter's mission, until the keeper's came too
  bool keeper_mission = false;
  // The shooter's action in hand: the state it began in and its primitives so far.
  int shooter_action = 0, shooter_before = 0, shooter_state = 0, shooter_held = 0;
  // The keeper's: the state it was answered in, whether it was answered before this primitive.
  int keeper_action = 0, keeper_state = 0, keeper_held = 0;
  bool keeper_open = false, keeper_answered = false;
};

std::vector<StartConfig> evaluation_starts(const KeeperFieldOptions& o) {
  std::vector<StartConfig> starts;
  if (!o.eval) return starts;
  std::mt19937_64 rng(o.seed);
  for (long long j = 0; j < o.episodes; ++j) starts.push_back(sample_start(o.difficulty, rng));
  return starts;
}

class KeeperFields {
 public:
  explicit KeeperFields(const KeeperFieldOptions& o) : o_(o), starts_(evaluation_starts(o)), channel_(o.domain) {
    const auto timeout = std::chrono::milliseconds(long(o.connect_timeout_s * 1000));
    const AttachedServer shooter = attach_to_server("auto", o.server_id, channel_.participant(), timeout, "");
    const AttachedServer keeper = attach_to_server("auto", o.server_id.empty() ? shooter.server_id : o.server_id, channel_.participant(),
                                                   timeout, o.keeper_role);
    if (!keeper.layout.goalie) {
      throw std::runtime_error("the server's role '" + o.keeper_role + "' has layout '" + keeper.layout.name() +
                               "', not a keeper's (goalie=K)");
    }
    channel_.attach(shooter.participant, shooter.server_id, shooter.status_layout_code, !o.server_id.empty());
    o_.robot.discretiser.layout = shooter.layout;
    o_.keeper.layout = keeper.layout.keeper_layout();
    sum_.shooter_states = shooter.layout.name();
    sum_.keeper_states = keeper.layout.name();
    const std::string prefix = o.id_prefix.empty() ? fmt::format("sim-{}-{}", short_host_name(), ::getpid()) : o.id_prefix;
    const AgentMode mode = o.eval ? AgentMode::kEval : AgentMode::kLearn;
    fields_.reserve(std::size_t(o.fields));
    for (int k = 0; k < o.fields; ++k) {
      const AgentLinkConfig s{fresh_agent_id(prefix, fmt::format("-s{}", k)), channel_.reply_partition(), shooter.layout, mode,
                              o.resend_after_s, AgentBody::kSim, ""};  // "": the server's first role, the shooter
      const AgentLinkConfig kl{fresh_agent_id(prefix, fmt::format("-k{}", k)), channel_.reply_partition(), keeper.layout, mode,
                               o.resend_after_s, AgentBody::kSim, o.keeper_role};
      fields_.emplace_back(s, kl, o_);
    }
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      by_id_[fields_[i].shooter.agent_id()] = i;
      by_id_[fields_[i].keeper.agent_id()] = i;
    }
  }

  KeeperFieldSummary run(const std::atomic<bool>& stop) {
    channel_.connect(std::chrono::milliseconds(long(o_.connect_timeout_s * 1000)), !o_.eval);
    const auto began = Clock::now();
    for (Field& f : fields_) start_next(f);
    channel_.flush();
    while (active_ > 0 && !stop) {
      channel_.wait(std::chrono::milliseconds(50));
      channel_.take([&](const vbrl_msg_ActionCommand& a) { on_action(a); }, [&](const vbrl_msg_Mission& m) { on_mission(m); });
      const auto now = Clock::now();
      for (Field& f : fields_) {
        resend_.resend_if_overdue(f.shooter, channel_, now);
        resend_.resend_if_overdue(f.keeper, channel_, now);
      }
      channel_.flush();
    }
    sum_.wall_s = std::chrono::duration<double>(Clock::now() - began).count();
    for (const Field& f : fields_) {
      channel_.leave(f.shooter.last_report(), f.shooter.last_request(), !o_.eval);
      channel_.leave(f.keeper.last_report(), f.keeper.last_request(), !o_.eval);
      sum_.bad_actions += long(f.shooter.bad_actions() + f.keeper.bad_actions());
    }
    channel_.flush();
    sum_.resends = resend_.resends();
    return sum_;
  }

 private:
  Field* find(std::string_view id) {
    const auto it = by_id_.find(std::string(id));
    return it == by_id_.end() ? nullptr : &fields_[it->second];
  }

  void start_next(Field& f) {
    if (started_ >= o_.episodes) {
      if (!f.done && f.episode > 0) --active_;
      f.done = true;
      return;
    }
    if (f.episode == 0) ++active_;
    f.run_index = started_++;
    ++f.episode;
    if (o_.eval) {
      begin(f, starts_[std::size_t(f.run_index)]);
      return;
    }
    f.start.reset();
    f.keeper_mission = false;
    channel_.send(f.shooter.request_mission(f.episode));
    channel_.send(f.keeper.request_mission(f.episode));
  }

  void on_mission(const vbrl_msg_Mission& m) {
    Field* f = find(wire_view(m.agent_id));
    if (!f) return;
    if (const std::optional<StartConfig> start = f->shooter.take_mission(m)) f->start = start;
    if (f->keeper.take_mission(m)) f->keeper_mission = true;
    if (!f->start || !f->keeper_mission) return;
    const StartConfig start = *f->start;
    f->start.reset();
    f->keeper_mission = false;
    begin(*f, start);
  }

  int shooter_look(Field& f) {
    return f.sight.index(geometric_features(o_.robot.camera, f.world.robot(), f.world.ball_x(), f.world.ball_y(), f.world.poses_seen_by(0)));
  }

  // The shooter opens the episode in its first frame; the keeper opens at the first primitive.
  void begin(Field& f, const StartConfig& start) {
    f.world.reset(start);
    f.placer.reset(f.world, f.keeper_index);
    f.sight.reset();
    f.body.reset();
    f.keeper_open = f.keeper_answered = false;
    f.shooter_state = shooter_look(f);
    channel_.send(f.shooter.open(f.episode, f.shooter_state));
  }

  void on_action(const vbrl_msg_ActionCommand& a) {
    Field* f = find(wire_view(a.agent_id));
    if (!f) return;
    const bool for_shooter = wire_view(a.agent_id) == f->shooter.agent_id();
    AgentLink& link = for_shooter ? f->shooter : f->keeper;
    const AgentLink::Taken taken = link.take_action(a);
    if (taken.kind == AgentLink::Answered::kNotOurs) return;
    if (taken.kind == AgentLink::Answered::kOutOfRange) {  // unusable: the episode ends for both
      cut(*f, for_shooter);
      return;
    }
    if (for_shooter) {
      ++sum_.shooter_exchanges;
      f->shooter_action = taken.action;
      f->shooter_before = f->shooter_state;
      f->shooter_held = 0;
    } else {
      ++sum_.keeper_exchanges;
      f->keeper_action = taken.action;
      f->keeper_held = 0;
      f->keeper_answered = true;
    }
    advance(*f);
  }

  // An answer out of the action range: both robots' episodes end early (truncated).
  void cut(Field& f, bool for_shooter) {
    channel_.send(f.shooter.end_episode());
    if (!for_shooter || f.keeper_open) channel_.send(f.keeper.end_episode());
    sum_.outcomes.add_cut();
    start_next(f);
  }

  // The keeper's decision point before a primitive: true when it reported and the field waits.
  bool keeper_reports(Field& f) {
    if (f.keeper_answered) return false;
    const int now = f.body.look(f.world, f.keeper_index);
    if (!f.keeper_open) {
      f.keeper_open = true;
      f.keeper_state = now;
      channel_.send(f.keeper.open(f.episode, now));
      return true;
    }
    if (now == f.keeper_state && f.keeper_held < o_.robot.repeat_cap) return false;
    ActionResult r;
    r.state = now;
    r.capped = now == f.keeper_state;
    r.primitives = std::uint32_t(f.keeper_held);
    f.keeper_state = now;
    channel_.send(f.keeper.report(r));
    return true;
  }

  // Primitives until a robot waits for its answer or the episode ends.
  void advance(Field& f) {
    if (f.shooter.waiting() == AgentLink::Waiting::kAction || f.keeper.waiting() == AgentLink::Waiting::kAction) return;
    for (;;) {
      if (keeper_reports(f)) return;
      f.keeper_answered = false;
      f.body.command(f.world, f.keeper_index, f.keeper_action);
      ++f.keeper_held;
      const WheelCommand command = wheel_command(f.shooter_action);
      const Outcome outcome = f.world.step(command);
      ++sum_.primitives;
      ++f.shooter_held;
      f.sight.move(command);
      f.shooter_state = shooter_look(f);
      const bool done = outcome != Outcome::kRunning || f.shooter_state != f.shooter_before || f.shooter_held >= o_.robot.repeat_cap;
      if (!done) continue;
      channel_.send(f.shooter.report(shooter_result(f, outcome)));
      if (outcome != Outcome::kRunning) finish(f, outcome);
      return;
    }
  }

  ActionResult shooter_result(const Field& f, Outcome outcome) const {
    ActionResult r;
    r.state = f.shooter_state;
    r.outcome = outcome;
    r.reward = outcome == Outcome::kGoal ? 1.0 : 0.0;
    r.terminated = outcome == Outcome::kGoal || outcome == Outcome::kBallOut || outcome == Outcome::kRobotOut;
    r.truncated = outcome == Outcome::kTruncated;
    r.capped = outcome == Outcome::kRunning && f.shooter_state == f.shooter_before;
    r.primitives = std::uint32_t(f.shooter_held);
    return r;
  }

  // The shooter's episode ended: the keeper's last report, then the next episode.
  void finish(Field& f, Outcome outcome) {
    ActionResult r;
    r.state = f.body.look(f.world, f.keeper_index);
    r.reward = keeper_reward(outcome);
    r.terminated = true;  // for the keeper the game is over, the clock's end included
    r.primitives = std::uint32_t(f.keeper_held);
    channel_.send(f.keeper.report(r));
    sum_.outcomes.add(outcome);
    sum_.keeper_saves += outcome != Outcome::kGoal;
    start_next(f);
  }

  KeeperFieldOptions o_;
  std::vector<StartConfig> starts_;
  AgentChannel channel_;
  std::vector<Field> fields_;
  std::unordered_map<std::string, std::size_t> by_id_;
  ResendTimer resend_;
  long long started_ = 0;
  int active_ = 0;
  KeeperFieldSummary sum_;
};

}  // namespace

nlohmann::json KeeperFieldSummary::to_json(const KeeperFieldOptions& o) const {
  nlohmann::json j = outcomes.to_json();
  j.update({{"success_rate", outcomes.success_rate()},
            {"keeper_saves", keeper_saves},
            {"keeper_save_rate", outcomes.episodes ? double(keeper_saves) / double(outcomes.episodes) : 0.0},
            {"primitives", primitives},
            {"shooter_exchanges", shooter_exchanges},
            {"keeper_exchanges", keeper_exchanges},
            {"resends", resends},
            {"bad_actions", bad_actions},
            {"wall_s", wall_s},
            {"mode", o.eval ? "eval" : "learn"},
            {"field", "keeper"},
            {"fields", o.fields},
            {"states", shooter_states},
            {"keeper_states", keeper_states},
            {"seed", o.seed}});
  return j;
}

KeeperFieldSummary run_keeper_fields(const KeeperFieldOptions& options, const std::atomic<bool>& stop) {
  KeeperFields fields(options);
  return fields.run(stop);
}

}  // namespace vbrl
