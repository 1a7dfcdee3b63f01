// web_routes.h: the dashboard's HTTP side (cpp-httplib): the page's files, the server-sent
// events stream and the JSON and JPEG the page fetches. Routes (all GET but select):
//   /                  the page (web/index.html, app.js, style.css from the web directory)
//   /api/events        text/event-stream: one snapshot (LiveModel::snapshot_json) per tick
//   /api/curve         the whole learning curve (?role=NAME: that role's); /api/table the whole Q table with labels
//   /api/policy?state=N  one state's Q values and greedy action, asked of the server (REQ_POLICY)
//   /api/frame.jpg     the chosen robot's newest camera frame
//   POST /api/select?agent=ID   choose the simulated robot the page shows
//   /api/refused       what the dashboard refused, by kind (refusals.h)
// Each event stream holds one of the HTTP workers (http_guard.h) for as long as it is open, so
// at most kMaxStreamsPerAddress are open per client address and kMaxStreams in all: further
// ones are refused (503, counted) and their connection closed, and the other routes keep
// HttpLimits::workers - kMaxStreams workers whoever holds streams.
#pragma once

#include <map>
#include <mutex>
#include <string>

#include "dashboard/event_hub.h"
#include "dashboard/http_guard.h"
#include "dashboard/live_model.h"
#include "dashboard/refusals.h"
#include "dashboard/server_client.h"

namespace vbrl::dashboard {

inline constexpr int kMaxStreams = 8;
inline constexpr int kMaxStreamsPerAddress = 4;  // a user's browser tabs; loopback users share 127.0.0.1

// The event streams open, by client address.
class StreamSlots {
 public:
  // True with a slot taken for `address`; false when its or the total cap is reached.
  bool take(const std::string& address);
  void give_back(const std::string& address);

 private:
  std::mutex mutex_;
  std::map<std::string, int> open_;
  int total_ = 0;
};

struct WebContext {
  LiveModel& model;
  ServerClient& server;
  EventHub& hub;
  Refusals& refusals;
  StreamSlots streams;
};

// Adds the routes to `http`; the page's files are served from web_dir.
void add_routes(GuardedServer& http, WebContext& context, const std::string& web_dir);

}  // namespace vbrl::dashboard
