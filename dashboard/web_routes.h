// web_routes.h: the dashboard's HTTP side (cpp-httplib): the page's files, the server-sent
// events stream and the JSON and JPEG the page fetches. Routes (all GET but select):
//   /                  the page (web/index.html, app.js, style.css from the web directory)
//   /api/events        text/event-stream: one snapshot (LiveModel::snapshot_json) per tick
//   /api/curve         the whole learning curve; /api/table the whole Q table with labels
//   /api/policy?state=N  one state's Q values and greedy action, asked of the server (REQ_POLICY)
//   /api/frame.jpg     the chosen robot's newest camera frame
//   POST /api/select?agent=ID   choose the simulated robot the page shows
// At most kMaxStreams event streams at once (each holds one of the server's threads), so
// further browser tabs are refused (503) instead of starving the other routes.
#pragma once

#include <httplib.h>

#include <atomic>
#include <string>

#include "dashboard/event_hub.h"
#include "dashboard/live_model.h"
#include "dashboard/server_client.h"

namespace vbrl::dashboard {

inline constexpr int kMaxStreams = 8;
inline constexpr int kHttpThreads = kMaxStreams + 8;

struct WebContext {
  LiveModel& model;
  ServerClient& server;
  EventHub& hub;
  std::atomic<int> streams{0};
};

// Adds the routes to `http`; the page's files are served from web_dir.
void add_routes(httplib::Server& http, WebContext& context, const std::string& web_dir);

}  // namespace vbrl::dashboard
