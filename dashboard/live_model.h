// live_model.h: everything the dashboard knows of the domain, as the DDS feeds (dds_feeds.h)
// and the control poller fill it in, and the JSON the web page is sent. Thread-safe: DDS
// listener threads write, the HTTP threads and the snapshot ticker read. Every collection is
// bounded, so a domain of any size (or a peer inventing agent ids) cannot grow it without end:
// at most kMaxAgents agents are tracked, kMaxListed of them listed per snapshot, the curve
// keeps at most kMaxCurvePoints points (as does each role's, at most kMaxRoles roles: issue 29's
// roles on one server, one learning curve each) and the path at most kMaxPathPoints. An agent id belongs
// to the participant whose report named it first (as the server binds it, server/agent_owners.h)
// until its instance ends or it is forgotten: reports of that id from another participant are
// refused, and the shown robot's pose and frames are taken only from its owner, the sim_agent
// process that simulates it.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/dds_identity.h"
#include "vbrl.h"

namespace vbrl::dashboard {

class LiveModel {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kMaxAgents = 4096;
  static constexpr std::size_t kMaxListed = 1024;
  static constexpr std::size_t kMaxCurvePoints = 4000;  // beyond, every other point is dropped
  static constexpr std::size_t kMaxPathPoints = 1200;   // likewise, within one episode
  static constexpr std::size_t kCurveTail = 40;         // points of the curve in each snapshot
  static constexpr std::size_t kMaxRoles = 16;          // IDL MAX_ROLES
  static constexpr auto kGoneAfter = std::chrono::seconds(3);     // no report for this long: greyed
  static constexpr auto kForgetAfter = std::chrono::seconds(60);  // and after this, dropped
  static constexpr auto kRateWindow = std::chrono::seconds(2);

  // What became of a sample about one robot.
  enum class Taken {
    kTaken,     // shown
    kNotShown,  // about a robot the page does not show, or one not heard of
    kForeign,   // written by a participant other than the robot's owner: refused
  };

  // From vbrl/status (the attached server's only), vbrl/state (valid samples with the
  // participant that wrote them, and the instance ending: writer gone or disposed),
  // vbrl/action, vbrl/sim_pose and vbrl/sim_frame (with their writer's participant).
  void on_status(const vbrl_msg_ServerStatus& s, Clock::time_point now);
  Taken on_report(const vbrl_msg_StateReport& r, const dds::ParticipantKey& writer, Clock::time_point now);
  void on_agent_left(const std::string& agent_id, const std::optional<dds::ParticipantKey>& writer);
  void on_action(const vbrl_msg_ActionCommand& a);
  Taken on_pose(const vbrl_msg_SimPose& p, const std::optional<dds::ParticipantKey>& writer);
  Taken on_frame(const vbrl_msg_SimFrame& f, const std::optional<dds::ParticipantKey>& writer);
  // From the control poller: REQ_STATUS's JSON (rejected by reason, curriculum), REQ_TABLE's
  // values and JSON (state_layout, table_hash).
  void on_status_json(const nlohmann::json& j, Clock::time_point now);
  void on_table(std::vector<double> q, const nlohmann::json& j);

  // The robot the page shows: one of the simulated agents heard. select() refuses (false) an
  // id that is not one; ensure_selection() picks the first live simulated agent when none is
  // chosen or the chosen one went away.
  bool select(const std::string& agent_id);
  void ensure_selection(Clock::time_point now);
  std::string selected() const;

  // What the page is sent: the snapshot every SSE tick, the whole curve and table on request.
  std::string snapshot_json(Clock::time_point now);
  // role: a role of the server other than its first (whose curve is the main one); "" the first.
  std::string curve_json(const std::string& role = "") const;
  std::string table_json() const;
  // The newest frame of the selected robot, JPEG bytes (empty: none yet), and its frame_seq.
  std::pair<std::string, std::uint32_t> frame_jpeg() const;

 private:
  struct Agent {
    std::uint8_t body = vbrl_msg_BODY_SIM;
    std::uint8_t mode = vbrl_msg_MODE_LEARN;
    std::uint32_t episode = 0, seq = 0, layout = 0;
    int state = -1;
    int action = -1;  // the last action the server sent it; -1: none seen
    std::uint64_t reports = 0;
    std::uint64_t reports_at_window = 0;
    Clock::time_point window_start{}, last_report{};
    double rate_per_s = 0.0;  // reports a second over the last kRateWindow
    bool left = false;        // its writer is gone or it disposed its instance
    dds::ParticipantKey owner{};  // the participant whose reports it takes
  };
  struct CurvePoint {
    std::uint64_t episodes, goals;
    int stage;
    double stage_success;
  };
  // A role's line of the status (ServerStatus.roles), its curve's points, and the epoch that
  // changes when they restart or thin out.
  struct Role {
    vbrl_msg_RoleStatus status{};
    std::vector<CurvePoint> curve;
    std::uint32_t epoch = 0;
  };
  struct Frame {
    std::string agent_id, jpeg;
    std::uint32_t episode = 0, frame_seq = 0, layout = 0;
    int state = -1, width = 0, height = 0;
    vbrl_msg_BlobOutline ball{}, goal{};
  };

  bool gone(const Agent& a, Clock::time_point now) const { return a.left || now - a.last_report > kGoneAfter; }
  Taken shown_robot_sample(const std::string& agent_id, const std::optional<dds::ParticipantKey>& writer) const;
  void add_curve_point(const CurvePoint& p);
  void on_roles(const vbrl_msg_ServerStatus& s, bool new_curve);
  nlohmann::json roles_json() const;
  // A curve's part of a snapshot: its epoch, length and newest kCurveTail points.
  static nlohmann::json curve_tail_json(const std::vector<CurvePoint>& curve, std::uint32_t epoch);
  void expire_agents(Clock::time_point now);
  nlohmann::json agents_json(Clock::time_point now);
  nlohmann::json view_json() const;
  nlohmann::json server_json(Clock::time_point now) const;

  mutable std::mutex mutex_;
  std::map<std::string, Agent> agents_;  // by agent id, sorted: the page lists them in this order
  std::uint64_t agents_untracked_ = 0;   // reports of ids beyond kMaxAgents
  std::optional<vbrl_msg_ServerStatus> status_;
  Clock::time_point status_at_{};
  nlohmann::json status_json_ = nlohmann::json::object();
  Clock::time_point status_json_at_{};
  std::vector<CurvePoint> curve_;
  std::uint32_t curve_epoch_ = 0;  // changes when points were dropped or the curve restarted
  std::vector<std::pair<std::string, Role>> roles_;  // every role of the status, the first first
  std::vector<double> table_;
  std::uint32_t table_layout_ = 0;
  std::uint64_t table_hash_ = 0;
  std::uint32_t table_version_ = 0;
  std::string selected_;
  std::uint32_t path_episode_ = 0, path_primitives_ = 0;
  std::vector<vbrl_msg_FieldPose> path_;
  std::vector<vbrl_msg_RobotPlace> others_;  // the watched robot's field's other robots, as its last pose sample had them
  Frame frame_;
};

}  // namespace vbrl::dashboard
