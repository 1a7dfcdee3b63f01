// refusals.h: what the dashboard refused, counted since it started, by kind: inputs on the DDS
// domain that came from a participant other than the attached qserver (server_attachment.h) or
// the sim_agent process that owns the robot (live_model.h), and HTTP requests and connections
// cut or refused by the page's limits (http_guard.h, web_routes.h). Written from DDS listener
// threads and HTTP workers, read by GET /api/refused (docs/DESIGN.md "The dashboard holds out").
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>

namespace vbrl::dashboard {

struct Refusals {
  // DDS samples whose writer belongs to a participant the dashboard does not take that topic from.
  std::atomic<std::uint64_t> status_foreign{0};   // vbrl/status not of the attached server
  std::atomic<std::uint64_t> reply_foreign{0};    // vbrl/control_reply not of the attached server
  std::atomic<std::uint64_t> action_foreign{0};   // vbrl/action not of the attached server
  std::atomic<std::uint64_t> report_foreign{0};   // vbrl/state for an agent id another participant reports
  std::atomic<std::uint64_t> pose_foreign{0};     // vbrl/sim_pose not of the shown robot's process
  std::atomic<std::uint64_t> frame_foreign{0};    // vbrl/sim_frame not of the shown robot's process
  // HTTP.
  std::atomic<std::uint64_t> slow_requests{0};    // a request not read whole within the deadline: cut
  std::atomic<std::uint64_t> evicted{0};          // connections waiting for a request, cut to make room
  std::atomic<std::uint64_t> connections{0};      // connections refused at once (503): no room at all
  std::atomic<std::uint64_t> payloads{0};         // request bodies too large or of no stated length (413)
  std::atomic<std::uint64_t> ranges{0};           // requests for more than one byte range (416)
  std::atomic<std::uint64_t> streams{0};          // event streams over the per-address or total cap (503)
};

inline nlohmann::json refusals_json(const Refusals& r) {
  return {{"dds",
           {{"status_foreign", r.status_foreign.load()},
            {"reply_foreign", r.reply_foreign.load()},
            {"action_foreign", r.action_foreign.load()},
            {"report_foreign", r.report_foreign.load()},
            {"pose_foreign", r.pose_foreign.load()},
            {"frame_foreign", r.frame_foreign.load()}}},
          {"http",
           {{"slow_requests", r.slow_requests.load()},
            {"evicted", r.evicted.load()},
            {"connections", r.connections.load()},
            {"payloads", r.payloads.load()},
            {"ranges", r.ranges.load()},
            {"streams", r.streams.load()}}}};
}

}  // namespace vbrl::dashboard
