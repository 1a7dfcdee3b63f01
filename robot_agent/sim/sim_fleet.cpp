// sim_fleet.cpp: the fleet's event loop over DDS.
#include "robot_agent/sim/sim_fleet.h"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>
#include <unordered_map>
#include <vector>

#include "common/wire_string.h"
#include "robot_agent/link/server_layout.h"
#include "robot_agent/link/agent_channel.h"
#include "robot_agent/link/agent_id.h"
#include "robot_agent/link/agent_link.h"
#include "robot_agent/link/resend_timer.h"
#include "robot_agent/sim/sim_view.h"
#include "robot_agent/sim/trace_csv_writer.h"

namespace vbrl {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// One robot of the fleet: its protocol link and its simulated robot.
struct Slot {
  Slot(const AgentLinkConfig& link_config, const SimRobotConfig& config) : link(link_config), robot(config) {}
  AgentLink link;
  SimRobot robot;
  std::uint32_t episode = 0;  // the robot's episodes so far
  long long run_index = 0;    // the run's episode this robot plays now (evaluation start, noise seed)
  bool done = false;
  bool watched = false;       // a dashboard watches it (sim_view.h)
};

// Evaluation starts: episode j of the run uses start j of one seeded sequence, whichever
// robot runs it, so the result does not depend on K or on timing.
std::vector<StartConfig> evaluation_starts(const FleetOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<StartConfig> starts;
  if (!o.eval) return starts;
  starts.reserve(std::size_t(o.episodes));
  for (long long j = 0; j < o.episodes; ++j) starts.push_back(sample_start(o.difficulty, rng));
  return starts;
}

std::uint64_t noise_seed(std::uint64_t seed, long long episode_index) {
  return seed * 0x9e3779b97f4a7c15ull + std::uint64_t(episode_index) * 0xbf58476d1ce4e5b9ull + 1;
}

// Entries of one batch sample: the fleet's round cut into batch_split parts, within the bound.
std::size_t batch_chunk(const FleetOptions& o) {
  const int split = std::max(1, o.batch_split);
  return std::size_t(std::clamp((o.count + split - 1) / split, 1, int(vbrl_msg_MAX_BATCH)));
}

std::string default_prefix() { return fmt::format("sim-{}-{}", short_host_name(), ::getpid()); }

class Fleet {
 public:
  Fleet(const FleetOptions& o)
      : o_(o), starts_(evaluation_starts(o)), channel_(o.domain, o.batch ? ReportPath::kBatch : ReportPath::kSingle) {
    if (o.batch) channel_.set_batch_chunk(batch_chunk(o));
    const AttachedServer server = attach_to_server(o_.states, o_.server_id, channel_.participant(), connect_timeout(), o_.role);
    channel_.attach(server.participant, server.server_id, server.status_layout_code, !o_.server_id.empty());
    o_.robot.discretiser.layout = server.layout;
    prefix_ = o.id_prefix.empty() ? default_prefix() : o.id_prefix;
    AgentLinkConfig link{"", channel_.reply_partition(), layout(), o.eval ? AgentMode::kEval : AgentMode::kLearn, o.resend_after_s,
                         AgentBody::kSim, o.role};
    slots_.reserve(std::size_t(o.count));
    for (int k = 0; k < o.count; ++k) {
      link.agent_id = fresh_agent_id(prefix_, fmt::format("-{}", k));  // <prefix>-<random>-<k>: no peer can claim it first
      slots_.emplace_back(link, o_.robot);
    }
    for (std::size_t i = 0; i < slots_.size(); ++i) by_id_[slots_[i].link.agent_id()] = i;
    if (!o.trace_path.empty()) trace_.emplace(o_.trace_path, layout());
    view_.emplace(channel_.participant(), o_.robot.camera, layout().code());
    install_tracers();
  }

  FleetSummary run(const std::atomic<bool>& stop) {
    channel_.connect(connect_timeout(), !o_.eval);
    const auto began = Clock::now();
    for (Slot& s : slots_) start_next(s);
    channel_.flush();
    // Each pass answers everything that arrived while the last one ran; the reports and
    // requests it writes are batched and leave together at the flush.
    while (active_ > 0 && !stop) {
      channel_.wait(50ms);
      channel_.take([&](const vbrl_msg_ActionCommand& a) { on_action(a); }, [&](const vbrl_msg_Mission& m) { on_mission(m); });
      resend_overdue();
      show_watched();
      channel_.flush();
      if (o_.on_progress) o_.on_progress(sum_);
    }
    sum_.wall_s = std::chrono::duration<double>(Clock::now() - began).count();
    for (const Slot& s : slots_) channel_.leave(s.link.last_report(), s.link.last_request(), !o_.eval);
    channel_.flush();
    sum_.foreign = long(channel_.foreign());
    sum_.server_conflicts = long(channel_.conflicts());
    sum_.bad_missions = long(channel_.bad_missions());
    if (view_) sum_.view_flood_pauses = long(view_->flood_pauses());
    sum_.states = layout().name();
    for (const Slot& s : slots_) {
      sum_.vision.frames += s.robot.stats().frames;
      sum_.vision.misdetected += s.robot.stats().misdetected;
      sum_.bad_actions += s.link.bad_actions();
    }
    return sum_;
  }

 private:
  std::chrono::milliseconds connect_timeout() const { return std::chrono::milliseconds(long(o_.connect_timeout_s * 1000)); }

  // Every primitive goes to the trace file (--trace) and, for a watched robot, to its path.
  void install_tracers() {
    if (!trace_) {  // without a trace file, only watched robots need their primitives
      for (Slot& s : slots_) {
        s.robot.set_tracer([this, &s](const PrimitiveTrace& t) {
          if (s.watched) view_->record(s.link.agent_id(), s.episode, t.robot, t.ball_x, t.ball_y);
        });
      }
      return;
    }
    for (Slot& s : slots_) {
      s.robot.set_tracer([this, &s](const PrimitiveTrace& t) {
        if (s.watched) view_->record(s.link.agent_id(), s.episode, t.robot, t.ball_x, t.ball_y);
        trace_->write(long(s.run_index), s.link.agent_id(), t);
      });
    }
  }

  // Dashboards' view requests in, the watched robots' poses and frames out (sim_view.h).
  void show_watched() {
    const auto now = Clock::now();
    if (view_->poll(now, [this](const std::string& id) { return by_id_.count(id) > 0; })) {
      for (std::size_t i : watched_) slots_[i].watched = false;
      watched_.clear();
      for (const std::string& id : view_->watched()) {
        watched_.push_back(by_id_.at(id));
        slots_[watched_.back()].watched = true;
      }
    }
    for (std::size_t i : watched_) {
      const Slot& s = slots_[i];
      const SimWorld& w = s.robot.world();
      view_->publish_due(s.link.agent_id(), {s.episode, w.primitives(), w.robot(), w.ball_x(), w.ball_y(), s.link.last_report().state, w.poses_seen_by(0)},
                         now);
    }
  }

  const StateLayout& layout() const { return o_.robot.discretiser.layout; }

  void start_next(Slot& s) {
    if (started_ >= o_.episodes) {
      if (!s.done && s.episode > 0) --active_;  // a robot that never started was never counted active
      s.done = true;
      return;
    }
    if (s.episode == 0) ++active_;
    s.run_index = started_++;
    ++s.episode;
    if (o_.eval) {
      begin(s, starts_[std::size_t(s.run_index)]);
      return;
    }
    channel_.send(s.link.request_mission(s.episode));
  }

  void begin(Slot& s, const StartConfig& start) {
    const int first = s.robot.begin_episode(start, noise_seed(o_.seed, s.run_index));
    if (s.watched) view_->record(s.link.agent_id(), s.episode, s.robot.world().robot(), s.robot.world().ball_x(), s.robot.world().ball_y());
    channel_.send(s.link.open(s.episode, first));
  }

  Slot* find(std::string_view agent_id) {
    const auto it = by_id_.find(std::string(agent_id));
    return it == by_id_.end() ? nullptr : &slots_[it->second];
  }

  void on_mission(const vbrl_msg_Mission& m) {
    Slot* s = find(wire_view(m.agent_id));
    if (!s) return;  // another process's robot
    if (const std::optional<StartConfig> start = s->link.take_mission(m)) begin(*s, *start);
  }

  void on_action(const vbrl_msg_ActionCommand& a) {
    Slot* s = find(wire_view(a.agent_id));
    if (!s) return;
    const AgentLink::Taken taken = s->link.take_action(a);
    if (taken.kind == AgentLink::Answered::kNotOurs) return;
    if (taken.kind == AgentLink::Answered::kOutOfRange) {  // the server's answer is unusable: end the episode
      channel_.send(s->link.end_episode());
      sum_.outcomes.add_cut();
      start_next(*s);
      return;
    }
    ++sum_.exchanges;
    const ActionResult r = s->robot.execute(taken.action);
    ++sum_.actions;
    sum_.primitives += r.primitives;
    sum_.capped += r.capped;
    channel_.send(s->link.report(r));
    if (r.terminated || r.truncated) {
      sum_.outcomes.add(r.outcome);
      start_next(*s);
    }
  }

  void resend_overdue() {
    const auto now = Clock::now();
    for (Slot& s : slots_) {
      if (s.link.overdue(now) && s.link.opening_unanswered() && channel_.server_live()) take_fresh_id(s);
      resend_.resend_if_overdue(s.link, channel_, now);
    }
    sum_.resends = resend_.resends();
  }

  // The server refuses this slot's id (agent_id.h): the slot goes on under a fresh one.
  void take_fresh_id(Slot& s) {
    const std::size_t index = std::size_t(&s - slots_.data());
    const std::string refused = s.link.agent_id();
    s.link.rename(fresh_agent_id(prefix_, fmt::format("-{}", index)));
    by_id_.erase(refused);
    by_id_[s.link.agent_id()] = index;
    ++sum_.fresh_ids;
    spdlog::warn("agent {}: unanswered through {} resends while qserver is live (its id is owned by another participant); now {}",
                 refused, kResendsBeforeFreshId, s.link.agent_id());
  }

  FleetOptions o_;
  std::string prefix_;
  std::vector<StartConfig> starts_;
  AgentChannel channel_;
  std::vector<Slot> slots_;
  std::unordered_map<std::string, std::size_t> by_id_;
  std::optional<TraceCsvWriter> trace_;  // --trace: one CSV row per primitive of every robot
  std::optional<SimView> view_;       // made once the layout is known
  std::vector<std::size_t> watched_;  // slots a dashboard watches
  ResendTimer resend_;
  long long started_ = 0;
  int active_ = 0;
  FleetSummary sum_;
};

}  // namespace

nlohmann::json FleetSummary::to_json(const FleetOptions& o) const {
  const double n = outcomes.episodes ? double(outcomes.episodes) : 1.0;
  nlohmann::json j = outcomes.to_json();
  j.update({{"success_rate", outcomes.success_rate()},
             {"mean_primitives", double(primitives) / n},
             {"mean_actions", double(actions) / n},
             {"truncated", outcomes.truncated},
             {"capped_actions", capped},
             {"exchanges", exchanges},
             {"exchanges_per_s", wall_s > 0 ? double(exchanges) / wall_s : 0.0},
             {"resends", resends},
             {"bad_actions", bad_actions},
             {"foreign_messages", foreign},
             {"server_conflicts", server_conflicts},
             {"bad_missions", bad_missions},
             {"view_flood_pauses", view_flood_pauses},
             {"fresh_ids", fresh_ids},
             {"frames", vision.frames},
             {"misdetection_ratio", vision.frames ? double(vision.misdetected) / double(vision.frames) : 0.0},
             {"wall_s", wall_s},
             {"mode", o.eval ? "eval" : "learn"},
             {"difficulty", o.eval ? nlohmann::json(o.difficulty) : nlohmann::json("curriculum")},
             {"vision", vision_mode_name(o.robot.vision)},
             {"states", states},
             {"noise", o.robot.noise},
             {"agents", o.count},
             {"seed", o.seed}});
  return j;
}

FleetSummary run_fleet(const FleetOptions& options, const std::atomic<bool>& stop) {
  Fleet fleet(options);
  return fleet.run(stop);
}

}  // namespace vbrl
