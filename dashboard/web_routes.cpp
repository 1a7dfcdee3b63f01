// web_routes.cpp: the dashboard's routes over the live model and the server client.
#include "dashboard/web_routes.h"

#include <spdlog/spdlog.h>

#include <charconv>

#include "common/action_space.h"

namespace vbrl::dashboard {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

void send_json(httplib::Response& res, const std::string& body, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body, "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& what) { send_json(res, json{{"error", what}}.dump(), status); }

// One snapshot per event; a comment line every second when nothing changed, so a browser that
// went away is noticed (the write fails) within a second.
void stream_events(WebContext& c, const httplib::Request& req, httplib::Response& res) {
  if (!c.streams.take(req.remote_addr)) {
    ++c.refusals.streams;
    GuardedServer::close_after_response();
    send_error(res, 503, "too many event streams open (at most " + std::to_string(kMaxStreamsPerAddress) + " per address, " +
                             std::to_string(kMaxStreams) + " in all)");
    return;
  }
  res.set_header("Cache-Control", "no-store");
  res.set_chunked_content_provider(
      "text/event-stream",
      [&c, seen = std::uint64_t{0}](std::size_t, httplib::DataSink& sink) mutable {
        std::string snapshot;
        if (!c.hub.wait_next(seen, snapshot, 1s)) {
          if (c.hub.closed()) {
            sink.done();
            return false;
          }
          static constexpr char kKeepAlive[] = ": idle\n\n";
          return sink.write(kKeepAlive, sizeof kKeepAlive - 1);
        }
        const std::string event = "data: " + snapshot + "\n\n";
        return sink.write(event.data(), event.size());
      },
      [&c, address = req.remote_addr](bool) { c.streams.give_back(address); });
}

void answer_policy(WebContext& c, const httplib::Request& req, httplib::Response& res) {
  const std::string text = req.get_param_value("state");
  int state = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), state);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || state < 0) {
    send_error(res, 400, "state must be a state index (a non-negative integer), not '" + text + "'");
    return;
  }
  const std::optional<ControlAnswer> a = c.server.ask(vbrl_msg_REQ_POLICY, state, 2000ms);
  if (!a) {
    send_error(res, 504, "qserver did not answer REQ_POLICY within 2 s");
    return;
  }
  if (!a->ok || a->q.size() != std::size_t(kNumActions)) {
    send_error(res, 502, "qserver refused REQ_POLICY for state " + text + ": " + a->error);
    return;
  }
  json actions = json::array();
  for (int i = 0; i < kNumActions; ++i) actions.push_back(action_label(i));
  send_json(res, json{{"state", state},
                      {"label", a->json.value("label", "")},
                      {"greedy", a->json.value("greedy", "")},
                      {"actions", std::move(actions)},
                      {"q", a->q}}
                     .dump());
}

void serve_frame(WebContext& c, httplib::Response& res) {
  const auto [jpeg, seq] = c.model.frame_jpeg();
  if (jpeg.empty()) {
    send_error(res, 404, "no camera frame of the chosen robot yet");
    return;
  }
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Frame-Seq", std::to_string(seq));
  res.set_content(jpeg, "image/jpeg");
}

}  // namespace

bool StreamSlots::take(const std::string& address) {
  std::lock_guard lock(mutex_);
  int& mine = open_[address];
  if (mine >= kMaxStreamsPerAddress || total_ >= kMaxStreams) {
    if (mine == 0) open_.erase(address);
    return false;
  }
  ++mine;
  ++total_;
  return true;
}

void StreamSlots::give_back(const std::string& address) {
  std::lock_guard lock(mutex_);
  if (const auto it = open_.find(address); it != open_.end() && --it->second == 0) open_.erase(it);
  --total_;
}

void add_routes(GuardedServer& http, WebContext& c, const std::string& web_dir) {
  if (!http.set_mount_point("/", web_dir)) throw std::runtime_error("cannot serve the page from " + web_dir + ": not a directory");
  http.Get("/api/events", [&c](const httplib::Request& req, httplib::Response& res) { stream_events(c, req, res); });
  http.Get("/api/refused", [&c](const httplib::Request&, httplib::Response& res) { send_json(res, refusals_json(c.refusals).dump()); });
  http.Get("/api/snapshot", [&c](const httplib::Request&, httplib::Response& res) {
    send_json(res, c.model.snapshot_json(LiveModel::Clock::now()));
  });
  http.Get("/api/curve", [&c](const httplib::Request& req, httplib::Response& res) {
    send_json(res, c.model.curve_json(req.has_param("role") ? req.get_param_value("role") : ""));
  });
  http.Get("/api/table", [&c](const httplib::Request&, httplib::Response& res) { send_json(res, c.model.table_json()); });
  http.Get("/api/policy", [&c](const httplib::Request& req, httplib::Response& res) { answer_policy(c, req, res); });
  http.Get("/api/frame.jpg", [&c](const httplib::Request&, httplib::Response& res) { serve_frame(c, res); });
  http.Post("/api/select", [&c](const httplib::Request& req, httplib::Response& res) {
    const std::string agent = req.get_param_value("agent");
    if (!c.model.select(agent)) {
      send_error(res, 404, "'" + agent + "' is no simulated agent the dashboard has heard");
      return;
    }
    send_json(res, json{{"selected", agent}}.dump());
  });
  http.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    spdlog::warn("dashboard: {} {} failed: {}", req.method, req.path, what);
    send_error(res, 500, req.path + " failed: " + what);
  });
}

}  // namespace vbrl::dashboard
