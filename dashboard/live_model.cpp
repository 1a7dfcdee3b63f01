// live_model.cpp: the dashboard's picture of the domain, and its JSON.
#include "dashboard/live_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "common/action_space.h"
#include "common/role_name.h"
#include "common/state_layout.h"
#include "common/wire_string.h"
#include "server/greedy.h"

namespace vbrl::dashboard {
namespace {

using nlohmann::json;

// A state's label in the layout of `code`, or "" when the code or the index names none.
std::string state_label(std::uint32_t code, int state) {
  const std::optional<StateLayout> layout = StateLayout::from_code(code);
  if (!layout || !layout->valid(state)) return {};
  return layout->label(state);
}

// v rounded to `decimals` decimals (the nearest double, so the JSON shows it short).
// A table hash as 16 hex digits: a JSON number above 2^53 would lose digits in the browser.
std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

json outline_json(const vbrl_msg_BlobOutline& b) {
  return {{"visible", bool(b.visible)}, {"area", b.area_px2},     {"cx", b.centroid_x_px},     {"cy", b.centroid_y_px},
          {"min_x", b.min_x_px},       {"max_x", b.max_x_px},    {"left_h", b.left_height_px}, {"right_h", b.right_height_px}};
}

// Keeps every other element (the first and the last always).
template <typename T>
void halve(std::vector<T>& v) {
  if (v.size() < 3) return;
  std::vector<T> kept;
  kept.reserve(v.size() / 2 + 2);
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) kept.push_back(v[i]);
  kept.push_back(v.back());
  v = std::move(kept);
}

}  // namespace

void LiveModel::on_status(const vbrl_msg_ServerStatus& s, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  // Another server, or one that started again on a new store (its uptime went back): a new curve.
  const bool new_curve = status_ && (std::strcmp(status_->server_id, s.server_id) != 0 || s.uptime_s < status_->uptime_s) &&
                        s.learn_episodes < status_->learn_episodes;
  if (new_curve) {
    curve_.clear();
    ++curve_epoch_;
  }
  status_ = s;
  status_->roles = {};  // the sample's sequence is Cyclone's loan: its roles are copied by on_roles
  status_at_ = now;
  add_curve_point({s.learn_episodes, s.learn_goals, s.stage, s.stage_success});
  on_roles(s, new_curve);
}

// Each role's point, by name; a role no longer in the status goes with its curve.
void LiveModel::on_roles(const vbrl_msg_ServerStatus& s, bool new_curve) {
  std::vector<std::pair<std::string, Role>> kept;
  for (std::uint32_t i = 0; i < s.roles._length && s.roles._buffer && kept.size() < kMaxRoles; ++i) {
    const vbrl_msg_RoleStatus& r = s.roles._buffer[i];
    const std::string name = from_wire(r.name);
    if (!valid_role_name(name)) continue;
    auto old = std::find_if(roles_.begin(), roles_.end(), [&](const auto& e) { return e.first == name; });
    Role role = old == roles_.end() ? Role{} : std::move(old->second);
    if (new_curve) {
      role.curve.clear();
      ++role.epoch;
    }
    role.status = r;
    if (role.curve.empty() || r.learn_episodes > role.curve.back().episodes) {
      role.curve.push_back({r.learn_episodes, r.learn_goals, r.stage, r.stage_success});
      if (role.curve.size() > kMaxCurvePoints) {
        halve(role.curve);
        ++role.epoch;
      }
    }
    kept.emplace_back(name, std::move(role));
  }
  roles_ = std::move(kept);
}

// The page appends the tail to what it has, and fetches the whole of /api/curve only when the
// epoch changed or points were missed.
json LiveModel::curve_tail_json(const std::vector<CurvePoint>& curve, std::uint32_t epoch) {
  json tail = json::array();
  for (std::size_t i = curve.size() > kCurveTail ? curve.size() - kCurveTail : 0; i < curve.size(); ++i) {
    tail.push_back({curve[i].episodes, curve[i].goals, curve[i].stage, round_to(curve[i].stage_success, 4)});
  }
  return {{"epoch", epoch}, {"count", curve.size()}, {"tail", std::move(tail)}};
}

json LiveModel::roles_json() const {
  json roles = json::array();
  for (const auto& [name, role] : roles_) {
    const vbrl_msg_RoleStatus& r = role.status;
    const std::optional<StateLayout> layout = StateLayout::from_code(r.state_layout);
    roles.push_back({{"name", name},
                     {"learn_episodes", r.learn_episodes},
                     {"learn_goals", r.learn_goals},
                     {"stage", r.stage},
                     {"stage_count", r.stage_count},
                     {"stage_success", r.stage_success},
                     {"epsilon", r.epsilon},
                     {"agents", r.agents},
                     {"states", layout ? layout->name() : "?"},
                     {"curve", curve_tail_json(role.curve, role.epoch)}});
  }
  return roles;
}

void LiveModel::on_status_json(const json& j, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  status_json_ = j;
  status_json_.erase("config");  // the learner's whole configuration: not for every tick
  status_json_at_ = now;
  if (j.contains("learn_episodes") && j.contains("learn_goals")) {
    add_curve_point({j.value("learn_episodes", std::uint64_t{0}), j.value("learn_goals", std::uint64_t{0}), j.value("stage", 0),
                     j.value("stage_success", 0.0)});
  }
}

// A point per count of learning episodes, in order: a status that crossed a newer one is dropped.
void LiveModel::add_curve_point(const CurvePoint& p) {
  if (!curve_.empty() && p.episodes <= curve_.back().episodes) return;
  curve_.push_back(p);
  if (curve_.size() > kMaxCurvePoints) {
    halve(curve_);
    ++curve_epoch_;
  }
}

LiveModel::Taken LiveModel::on_report(const vbrl_msg_StateReport& r, const dds::ParticipantKey& writer, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  const std::string id = from_wire(r.agent_id);
  auto it = agents_.find(id);
  if (it == agents_.end()) {
    expire_agents(now);
    if (agents_.size() >= kMaxAgents) {
      ++agents_untracked_;
      return Taken::kNotShown;
    }
    it = agents_.emplace(id, Agent{}).first;
    it->second.window_start = now;
    it->second.owner = writer;
  }
  Agent& a = it->second;
  if (a.owner != writer) {
    if (!a.left) return Taken::kForeign;  // the id is another process's while its instance lives
    a.owner = writer;                     // the agent came back in a new process
  }
  a.body = r.body;
  a.mode = r.mode;
  a.episode = r.episode;
  a.seq = r.seq;
  a.state = r.state;
  a.layout = r.state_layout;
  a.last_report = now;
  a.left = false;
  ++a.reports;
  if (r.terminated || r.truncated) a.action = -1;  // nothing answers a last report
  return Taken::kTaken;
}

// writer: the participant that disposed the instance, nullopt when its writers are gone.
void LiveModel::on_agent_left(const std::string& agent_id, const std::optional<dds::ParticipantKey>& writer) {
  std::lock_guard lock(mutex_);
  const auto it = agents_.find(agent_id);
  if (it == agents_.end() || (writer && *writer != it->second.owner)) return;
  it->second.left = true;
}

LiveModel::Taken LiveModel::shown_robot_sample(const std::string& agent_id, const std::optional<dds::ParticipantKey>& writer) const {
  if (agent_id != selected_) return Taken::kNotShown;  // another dashboard's robot
  const auto it = agents_.find(agent_id);
  if (it == agents_.end()) return Taken::kNotShown;
  return writer && *writer == it->second.owner ? Taken::kTaken : Taken::kForeign;
}

void LiveModel::on_action(const vbrl_msg_ActionCommand& a) {
  std::lock_guard lock(mutex_);
  if (const auto it = agents_.find(from_wire(a.agent_id)); it != agents_.end()) it->second.action = a.action;
}

LiveModel::Taken LiveModel::on_pose(const vbrl_msg_SimPose& p, const std::optional<dds::ParticipantKey>& writer) {
  std::lock_guard lock(mutex_);
  if (const Taken t = shown_robot_sample(from_wire(p.agent_id), writer); t != Taken::kTaken) return t;
  if (p.episode != path_episode_) {
    path_.clear();
    path_episode_ = p.episode;
  }
  path_primitives_ = p.primitives;
  // Each sample starts where the last ended: its first pose is already in the path.
  for (std::uint32_t i = path_.empty() ? 0 : 1; i < p.path._length; ++i) path_.push_back(p.path._buffer[i]);
  if (path_.size() > kMaxPathPoints) halve(path_);
  others_.clear();  // the field's other robots as this sample has them
  for (std::uint32_t i = 0; i < p.others._length && i < std::uint32_t(vbrl_msg_MAX_FIELD_ROBOTS); ++i) {
    const vbrl_msg_RobotPlace& r = p.others._buffer[i];
    if (std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.heading_deg)) others_.push_back(r);
  }
  return Taken::kTaken;
}

LiveModel::Taken LiveModel::on_frame(const vbrl_msg_SimFrame& f, const std::optional<dds::ParticipantKey>& writer) {
  std::lock_guard lock(mutex_);
  const std::string id = from_wire(f.agent_id);
  if (const Taken t = shown_robot_sample(id, writer); t != Taken::kTaken) return t;
  frame_.agent_id = id;
  frame_.jpeg.assign(reinterpret_cast<const char*>(f.jpeg._buffer), f.jpeg._length);
  frame_.episode = f.episode;
  frame_.frame_seq = f.frame_seq;
  frame_.layout = f.state_layout;
  frame_.state = f.state;
  frame_.width = f.width_px;
  frame_.height = f.height_px;
  frame_.ball = f.ball;
  frame_.goal = f.goal;
  return Taken::kTaken;
}

void LiveModel::on_table(std::vector<double> q, const json& j) {
  const std::uint32_t code = j.value("state_layout", 0u);
  const std::optional<StateLayout> layout = StateLayout::from_code(code);
  if (!layout || q.size() != std::size_t(layout->count()) * kNumActions) return;  // not a table we can draw
  std::lock_guard lock(mutex_);
  const std::uint64_t hash = j.value("table_hash", std::uint64_t{0});
  if (hash == table_hash_ && code == table_layout_ && !table_.empty()) return;
  table_ = std::move(q);
  table_layout_ = code;
  table_hash_ = hash;
  ++table_version_;
}

bool LiveModel::select(const std::string& agent_id) {
  std::lock_guard lock(mutex_);
  const auto it = agents_.find(agent_id);
  if (it == agents_.end() || it->second.body != vbrl_msg_BODY_SIM) return false;
  if (selected_ != agent_id) {
    selected_ = agent_id;
    path_.clear();
    others_.clear();
    frame_ = {};
  }
  return true;
}

void LiveModel::ensure_selection(Clock::time_point now) {
  std::lock_guard lock(mutex_);
  const auto it = agents_.find(selected_);
  if (it != agents_.end() && !gone(it->second, now)) return;
  for (const auto& [id, a] : agents_) {
    if (a.body != vbrl_msg_BODY_SIM || gone(a, now)) continue;
    selected_ = id;
    path_.clear();
    others_.clear();
    frame_ = {};
    return;
  }
}

std::string LiveModel::selected() const {
  std::lock_guard lock(mutex_);
  return selected_;
}

void LiveModel::expire_agents(Clock::time_point now) {
  for (auto it = agents_.begin(); it != agents_.end();) {
    it = now - it->second.last_report > kForgetAfter ? agents_.erase(it) : std::next(it);
  }
}

// Counts over all agents; the first kMaxListed (by id) as compact rows:
// [id, body, mode, episode, state label, last action, reports/s, seconds since the last report, gone].
json LiveModel::agents_json(Clock::time_point now) {
  expire_agents(now);
  json rows = json::array();
  std::size_t live = 0, sim = 0, real = 0;
  for (auto& [id, a] : agents_) {
    if (now - a.window_start >= kRateWindow) {
      a.rate_per_s = double(a.reports - a.reports_at_window) / std::chrono::duration<double>(now - a.window_start).count();
      a.reports_at_window = a.reports;
      a.window_start = now;
    }
    const bool is_gone = gone(a, now);
    live += !is_gone;
    sim += !is_gone && a.body == vbrl_msg_BODY_SIM;
    real += !is_gone && a.body == vbrl_msg_BODY_REAL;
    if (rows.size() >= kMaxListed) continue;
    rows.push_back({id, a.body == vbrl_msg_BODY_SIM ? "sim" : a.body == vbrl_msg_BODY_REAL ? "real" : "?",
                    a.mode == vbrl_msg_MODE_EVAL ? "eval" : "learn", a.episode, state_label(a.layout, a.state),
                    valid_action_index(a.action) ? action_label(a.action) : "", round_to(is_gone ? 0.0 : a.rate_per_s, 1),
                    round_to(std::chrono::duration<double>(now - a.last_report).count(), 1), is_gone});
  }
  return {{"total", agents_.size()}, {"live", live},          {"sim", sim},
          {"real", real},            {"untracked", agents_untracked_}, {"rows", std::move(rows)}};
}

json LiveModel::view_json() const {
  json path = json::array();
  for (const vbrl_msg_FieldPose& p : path_) {
    path.push_back({round_to(p.robot_x, 1), round_to(p.robot_y, 1), round_to(p.robot_heading_deg, 0), round_to(p.ball_x, 1),
                    round_to(p.ball_y, 1)});
  }
  json others = json::array();
  for (const vbrl_msg_RobotPlace& r : others_) others.push_back({round_to(r.x, 1), round_to(r.y, 1), round_to(r.heading_deg, 0)});
  json frame = nullptr;
  if (!frame_.jpeg.empty()) {
    frame = {{"seq", frame_.frame_seq}, {"episode", frame_.episode},          {"state", frame_.state},
             {"label", state_label(frame_.layout, frame_.state)},            {"width", frame_.width},
             {"height", frame_.height}, {"ball", outline_json(frame_.ball)}, {"goal", outline_json(frame_.goal)}};
  }
  return {{"agent", selected_}, {"episode", path_episode_}, {"primitives", path_primitives_}, {"path", std::move(path)},
          {"others", std::move(others)}, {"frame", std::move(frame)}};
}

json LiveModel::server_json(Clock::time_point now) const {
  if (!status_) return nullptr;
  const vbrl_msg_ServerStatus& s = *status_;
  json j = {{"server_id", from_wire(s.server_id)},
            {"uptime_s", s.uptime_s},
            {"learn_episodes", s.learn_episodes},
            {"learn_goals", s.learn_goals},
            {"eval_episodes", s.eval_episodes},
            {"eval_goals", s.eval_goals},
            {"updates", s.updates},
            {"stage", s.stage},
            {"stage_count", s.stage_count},
            {"stage_difficulty", s.stage_difficulty},
            {"stage_success", s.stage_success},
            {"epsilon", s.epsilon},
            {"agents", s.agents},
            {"rejected", s.rejected},
            {"states", StateLayout::from_code(s.state_layout) ? StateLayout::from_code(s.state_layout)->name() : "?"},
            {"state_count", s.state_count},
            {"heard_s_ago", round_to(std::chrono::duration<double>(now - status_at_).count(), 1)}};
  return j;
}

std::string LiveModel::snapshot_json(Clock::time_point now) {
  std::lock_guard lock(mutex_);
  json status = status_json_;
  status["heard_s_ago"] = round_to(std::chrono::duration<double>(now - status_json_at_).count(), 1);
  const json j = {{"server", server_json(now)},
                  {"status", status_json_.empty() ? json(nullptr) : status},
                  {"curve", curve_tail_json(curve_, curve_epoch_)},
                  {"roles", roles_json()},
                  {"agents", agents_json(now)},
                  {"view", view_json()},
                  {"table", {{"version", table_version_}, {"hash", hex(table_hash_)}}}};
  return j.dump();
}

std::string LiveModel::curve_json(const std::string& role) const {
  std::lock_guard lock(mutex_);
  const std::vector<CurvePoint>* curve = &curve_;
  std::uint32_t epoch = curve_epoch_;
  if (!role.empty()) {
    auto it = std::find_if(roles_.begin(), roles_.end(), [&](const auto& e) { return e.first == role; });
    if (it == roles_.end()) return json{{"error", "no such role"}, {"epoch", 0}, {"points", json::array()}}.dump();
    curve = &it->second.curve;
    epoch = it->second.epoch;
  }
  json points = json::array();
  for (const CurvePoint& p : *curve) points.push_back({p.episodes, p.goals, p.stage, round_to(p.stage_success, 4)});
  return json{{"epoch", epoch}, {"points", std::move(points)}}.dump();
}

// Rows of valid states only: [state index, label, greedy action, Q values x 9].
std::string LiveModel::table_json() const {
  std::lock_guard lock(mutex_);
  json actions = json::array();
  for (int a = 0; a < kNumActions; ++a) actions.push_back(action_label(a));
  json rows = json::array();
  const std::optional<StateLayout> layout = StateLayout::from_code(table_layout_);
  if (layout) {
    for (int s = 0; s < layout->count(); ++s) {
      if (!layout->valid(s)) continue;
      const double* q = &table_[std::size_t(s) * kNumActions];
      json values = json::array();
      for (int a = 0; a < kNumActions; ++a) values.push_back(std::isfinite(q[a]) ? json(round_to(q[a], 5)) : json(nullptr));
      rows.push_back({s, layout->label(s), greedy_action(q, s), std::move(values)});
    }
  }
  return json{{"version", table_version_}, {"hash", hex(table_hash_)}, {"layout", layout ? layout->name() : ""},
              {"actions", std::move(actions)}, {"rows", std::move(rows)}}.dump();
}

std::pair<std::string, std::uint32_t> LiveModel::frame_jpeg() const {
  std::lock_guard lock(mutex_);
  return {frame_.jpeg, frame_.frame_seq};
}

}  // namespace vbrl::dashboard
