// sim_fleet.cpp: the fleet's event loop over DDS.
#include "robot_agent/sim_fleet.h"

#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <unordered_map>
#include <vector>

#include "common/dds.h"
#include "robot_agent/server_layout.h"
#include "common/topics.h"

namespace vbrl {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

enum class Waiting { kNothing, kMission, kAction };

struct Slot {
  Slot(std::string agent_id, const SimRobotConfig& config) : id(std::move(agent_id)), robot(config) {}
  std::string id;
  SimRobot robot;
  std::uint32_t episode = 0;
  Waiting waiting = Waiting::kNothing;
  Clock::time_point sent_at;
  vbrl_msg_StateReport report{};   // the last report, kept for a resend
  vbrl_msg_MissionRequest request{};
  bool done = false;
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

std::string default_prefix() {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  return fmt::format("sim-{}-{}", host, ::getpid());
}

class Fleet {
 public:
  Fleet(const FleetOptions& o)
      : o_(o),
        starts_(evaluation_starts(o)),
        partition_(topics::process_reply_partition()),
        participant_(o.domain),
        state_writer_(participant_, topics::kState, topics::control_loop_qos()),
        mission_writer_(participant_, topics::kMissionRequest, topics::control_loop_qos()),
        action_reader_(participant_, topics::kAction, topics::control_loop_qos(), {}, partition_),
        mission_reader_(participant_, topics::kMission, topics::control_loop_qos()),
        waitset_(participant_) {
    waitset_.attach_reader(action_reader_.get());
    waitset_.attach_reader(mission_reader_.get());
    o_.robot.discretiser.layout = resolve_state_layout(o_.states, participant_, connect_timeout());
    const std::string prefix = o.id_prefix.empty() ? default_prefix() : o.id_prefix;
    slots_.reserve(std::size_t(o.count));
    for (int k = 0; k < o.count; ++k) {
      slots_.emplace_back(fmt::format("{}-{}", prefix, k), o_.robot);
    }
    for (std::size_t i = 0; i < slots_.size(); ++i) by_id_[slots_[i].id] = i;
    if (!o.trace_path.empty()) open_trace();
  }

  FleetSummary run(const std::atomic<bool>& stop) {
    connect();
    const auto began = Clock::now();
    for (Slot& s : slots_) start_next(s);
    flush();
    // Each pass answers everything that arrived while the last one ran; the reports and
    // requests it writes are batched and leave together at the flush.
    while (active_ > 0 && !stop) {
      waitset_.wait(50ms);
      mission_reader_.take_each([&](const vbrl_msg_Mission& m) { on_mission(m); });
      action_reader_.take_each([&](const vbrl_msg_ActionCommand& a) { on_action(a); });
      resend_overdue();
      flush();
    }
    sum_.wall_s = std::chrono::duration<double>(Clock::now() - began).count();
    sum_.states = layout().name();
    for (const Slot& s : slots_) {
      sum_.vision.frames += s.robot.stats().frames;
      sum_.vision.misdetected += s.robot.stats().misdetected;
    }
    return sum_;
  }

 private:
  // Wait until qserver's readers and writers have matched ours, so nothing is lost. The
  // action reader is not waited for: the server opens this process's reply partition on
  // its first report.
  std::chrono::milliseconds connect_timeout() const { return std::chrono::milliseconds(long(o_.connect_timeout_s * 1000)); }

  void connect() {
    const auto timeout = connect_timeout();
    const bool ok = dds::wait_for_match(state_writer_, 1, timeout) &&
                    (o_.eval || (dds::wait_for_match(mission_writer_, 1, timeout) && dds::wait_for_match(mission_reader_, 1, timeout)));
    if (!ok) throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", o_.domain, o_.connect_timeout_s));
  }

  // One CSV row per primitive of every robot: what the Table-1 logs and path pictures read.
  void open_trace() {
    trace_.open(o_.trace_path);
    if (!trace_) throw std::runtime_error("cannot write trace file " + o_.trace_path);
    trace_ << "run_episode,agent,primitive,action,state,true_state,misdetected,robot_x,robot_y,robot_heading_deg,ball_x,ball_y\n";
    for (Slot& s : slots_) {
      s.robot.set_tracer([this, &s](const PrimitiveTrace& t) {
        trace_ << episode_index_[s.id] << ',' << s.id << ',' << t.primitive << ',' << action_label(t.action) << ",\""
               << layout().label(t.state) << "\",\"" << layout().label(t.true_state) << "\"," << (t.state != t.true_state) << ','
               << t.robot.x << ',' << t.robot.y << ',' << t.robot.heading_deg << ',' << t.ball_x << ',' << t.ball_y << '\n';
      });
    }
  }

  const StateLayout& layout() const { return o_.robot.discretiser.layout; }

  void start_next(Slot& s) {
    if (started_ >= o_.episodes) {
      if (!s.done) --active_;
      s.done = true;
      s.waiting = Waiting::kNothing;
      return;
    }
    if (s.episode == 0) ++active_;
    const long long index = started_++;
    ++s.episode;
    episode_index_[s.id] = index;
    if (o_.eval) {
      begin(s, starts_[std::size_t(index)], index);
      return;
    }
    s.request = {};
    dds::copy_string(s.request.agent_id, s.id);
    s.request.episode = s.episode;
    send_mission_request(s);
  }

  void flush() {
    state_writer_.flush();
    mission_writer_.flush();
  }

  void send_mission_request(Slot& s) {
    mission_writer_.write_batched(s.request);
    s.waiting = Waiting::kMission;
    s.sent_at = Clock::now();
  }

  void begin(Slot& s, const StartConfig& start, long long index) {
    s.report = {};
    dds::copy_string(s.report.agent_id, s.id);
    dds::copy_string(s.report.reply_partition, partition_);
    s.report.episode = s.episode;
    s.report.seq = 0;
    s.report.state = s.robot.begin_episode(start, noise_seed(o_.seed, index));
    s.report.state_layout = layout().code();
    s.report.mode = o_.eval ? vbrl_msg_MODE_EVAL : vbrl_msg_MODE_LEARN;
    send_report(s);
  }

  void send_report(Slot& s) {
    state_writer_.write_batched(s.report);
    s.waiting = Waiting::kAction;
    s.sent_at = Clock::now();
  }

  Slot* find(const char* agent_id) {
    const auto it = by_id_.find(std::string(agent_id, strnlen(agent_id, 64)));
    return it == by_id_.end() ? nullptr : &slots_[it->second];
  }

  void on_mission(const vbrl_msg_Mission& m) {
    Slot* s = find(m.agent_id);
    if (!s || s->waiting != Waiting::kMission || m.episode != s->episode) return;  // another robot's, or late
    StartConfig start;
    start.robot = {m.robot_x, m.robot_y, m.robot_heading_deg};
    start.ball_x = m.ball_x;
    start.ball_y = m.ball_y;
    begin(*s, start, episode_index_[s->id]);
  }

  void on_action(const vbrl_msg_ActionCommand& a) {
    Slot* s = find(a.agent_id);
    if (!s || s->waiting != Waiting::kAction || a.episode != s->episode || a.seq != s->report.seq) return;
    if (!valid_action_index(a.action)) throw std::runtime_error(fmt::format("server sent action {} out of range", a.action));
    ++sum_.exchanges;
    const ActionResult r = s->robot.execute(a.action);
    ++sum_.actions;
    sum_.primitives += r.primitives;
    sum_.capped += r.capped;
    s->report.seq += 1;
    s->report.state = r.state;
    s->report.reward = r.reward;
    s->report.terminated = r.terminated;
    s->report.truncated = r.truncated;
    s->report.capped = r.capped;
    s->report.primitives = r.primitives;
    state_writer_.write_batched(s->report);
    if (!(r.terminated || r.truncated)) {
      s->waiting = Waiting::kAction;
      s->sent_at = Clock::now();
      return;
    }
    finish_episode(r.outcome);
    start_next(*s);
  }

  void finish_episode(Outcome outcome) {
    ++sum_.episodes;
    sum_.goals += outcome == Outcome::kGoal;
    sum_.truncated += outcome == Outcome::kTruncated;
    sum_.ball_out += outcome == Outcome::kBallOut;
    sum_.robot_out += outcome == Outcome::kRobotOut;
  }

  void resend_overdue() {
    const auto now = Clock::now();
    const auto limit = std::chrono::duration<double>(o_.resend_after_s);
    for (Slot& s : slots_) {
      if (s.waiting == Waiting::kNothing || now - s.sent_at < limit) continue;
      ++sum_.resends;
      if (s.waiting == Waiting::kMission) send_mission_request(s);
      else send_report(s);
    }
  }

  FleetOptions o_;
  std::vector<StartConfig> starts_;
  std::string partition_;  // this process's reply partition: the server answers our reports there
  dds::Participant participant_;
  dds::Writer<vbrl_msg_StateReport> state_writer_;
  dds::Writer<vbrl_msg_MissionRequest> mission_writer_;
  dds::Reader<vbrl_msg_ActionCommand> action_reader_;
  dds::Reader<vbrl_msg_Mission> mission_reader_;
  dds::WaitSet waitset_;
  std::vector<Slot> slots_;
  std::unordered_map<std::string, std::size_t> by_id_;
  std::unordered_map<std::string, long long> episode_index_;
  std::ofstream trace_;
  long long started_ = 0;
  int active_ = 0;
  FleetSummary sum_;
};

}  // namespace

nlohmann::json FleetSummary::to_json(const FleetOptions& o) const {
  const double n = episodes ? double(episodes) : 1.0;
  return {{"episodes", episodes},
          {"goals", goals},
          {"success_rate", episodes ? double(goals) / double(episodes) : 0.0},
          {"mean_primitives", double(primitives) / n},
          {"mean_actions", double(actions) / n},
          {"truncated", truncated},
          {"ball_out", ball_out},
          {"robot_out", robot_out},
          {"capped_actions", capped},
          {"exchanges", exchanges},
          {"exchanges_per_s", wall_s > 0 ? double(exchanges) / wall_s : 0.0},
          {"resends", resends},
          {"frames", vision.frames},
          {"misdetection_ratio", vision.frames ? double(vision.misdetected) / double(vision.frames) : 0.0},
          {"wall_s", wall_s},
          {"mode", o.eval ? "eval" : "learn"},
          {"difficulty", o.eval ? nlohmann::json(o.difficulty) : nlohmann::json("curriculum")},
          {"vision", vision_mode_name(o.robot.vision)},
          {"states", states},
          {"noise", o.robot.noise},
          {"agents", o.count},
          {"seed", o.seed}};
}

FleetSummary run_fleet(const FleetOptions& options, const std::atomic<bool>& stop) {
  Fleet fleet(options);
  return fleet.run(stop);
}

}  // namespace vbrl
