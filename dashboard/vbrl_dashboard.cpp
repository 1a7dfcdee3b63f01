// vbrl_dashboard: a live web page of a vbrl domain. A plain DDS participant, as rqt is: it reads
// what qserver and the agents publish, asks the server over the control topics (status every
// second, the whole table every two), names the simulated robot it shows (vbrl/view_request),
// and serves the page (dashboard/web/) with server-sent events, on 127.0.0.1 by default. It
// follows one server (server_attachment.h: the first heard, or --server's) and takes inputs only
// from it and from the sim_agent processes that own the robots; its HTTP side holds out against
// slow, large or numerous requests (http_guard.h); GET /api/refused counts what was refused.
//   vbrl_dashboard [--domain ID] [--port N] [--bind ADDR] [--web DIR] [--server ID]
// Runs secured with VBRL_SECURITY=DIR:dashboard (deploy/security.sh), as every vbrl binary.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <thread>

#include "common/stop_signals.h"
#include "common/dds.h"
#include "dashboard/dds_feeds.h"
#include "dashboard/web_routes.h"

namespace {

using namespace std::chrono_literals;
using vbrl::dashboard::LiveModel;
namespace fs = std::filesystem;

struct Options {
  int domain = 0;
  int port = 8080;
  std::string bind = "127.0.0.1";
  std::string web_dir;                                   // empty: the installed page, else the source tree's
  std::string server_id;                                 // empty: follow the first qserver heard
  std::chrono::milliseconds sse_period{250};             // snapshots pushed to the page: 4 a second
  std::chrono::milliseconds status_period{1000};         // REQ_STATUS: rejected by reason, the curve's points
  std::chrono::milliseconds table_period{2000};          // REQ_TABLE: the heat map
  std::chrono::milliseconds view_request_period{1000};   // the watched robot named again (requests lapse in 3 s)
  std::chrono::milliseconds refusal_log_period{10000};   // refusals logged, when they changed, at most this often
};

// The installed page (<prefix>/share/vbrl/dashboard, beside <prefix>/bin) or the source tree's.
std::string default_web_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "vbrl" / "dashboard";
    if (fs::exists(installed / "index.html")) return installed.string();
  }
  return VBRL_DASHBOARD_SOURCE_WEB_DIR;
}

std::string client_id() {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  std::string h(host);
  if (h.size() > 40) h.resize(40);
  return "dashboard-" + h + "-" + std::to_string(::getpid());
}

// The refusals so far, logged when they changed since the last time.
void log_refusals(const vbrl::dashboard::Refusals& refusals, std::string& logged) {
  std::string now = vbrl::dashboard::refusals_json(refusals).dump();
  if (now == logged) return;
  spdlog::warn("dashboard: refused since start: {}", now);
  logged = std::move(now);
}

// Snapshots to the event streams every sse_period; the watched robot kept chosen and named; the
// action readers kept to the reply partitions the reports name; refusals logged.
void tick(const Options& o, LiveModel& model, vbrl::dashboard::DdsFeeds& feeds, vbrl::dashboard::EventHub& hub,
          const vbrl::dashboard::Refusals& refusals) {
  auto next_view_request = std::chrono::steady_clock::now();
  auto next_refusal_log = next_view_request + o.refusal_log_period;
  std::string requested;
  std::string refusals_logged = vbrl::dashboard::refusals_json(refusals).dump();
  while (!hub.closed()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_refusal_log) {
      log_refusals(refusals, refusals_logged);
      next_refusal_log = now + o.refusal_log_period;
    }
    model.ensure_selection(now);
    feeds.refresh_actions(now);
    const std::string chosen = model.selected();
    if (chosen != requested || now >= next_view_request) {
      feeds.request_view(chosen);
      requested = chosen;
      next_view_request = now + o.view_request_period;
    }
    hub.publish(model.snapshot_json(now));
    std::this_thread::sleep_for(o.sse_period);
  }
}

// Status and table asked of the server, each on its period.
void poll_server(const Options& o, LiveModel& model, vbrl::dashboard::ServerClient& server, const vbrl::dashboard::EventHub& hub) {
  auto next_table = std::chrono::steady_clock::now();
  while (!hub.closed()) {
    const auto began = std::chrono::steady_clock::now();
    if (const auto s = server.ask(vbrl_msg_REQ_STATUS, 0, o.status_period); s && s->ok) model.on_status_json(s->json, began);
    if (began >= next_table) {
      if (const auto t = server.ask(vbrl_msg_REQ_TABLE, 0, o.table_period); t && t->ok) model.on_table(t->q, t->json);
      next_table = began + o.table_period;
    }
    std::this_thread::sleep_until(began + o.status_period);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"vbrl_dashboard: a live web page of a vbrl domain (learning curve, agents, a robot's view, the Q table)"};
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--port", o.port, "TCP port of the page")->check(CLI::Range(1, 65535))->capture_default_str();
  app.add_option("--bind", o.bind, "address to listen on (0.0.0.0: every interface; the page has no login)")->capture_default_str();
  app.add_option("--web", o.web_dir, "directory of the page's files (default: the installed page, or the source tree's)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--server", o.server_id, "follow only the qserver of this id (as its status names it); default: the first heard");
  CLI11_PARSE(app, argc, argv);
  if (o.web_dir.empty()) o.web_dir = default_web_dir();
  if (!fs::exists(fs::path(o.web_dir) / "index.html")) {
    spdlog::error("vbrl_dashboard: no index.html in {} (give the page's directory with --web)", o.web_dir);
    return 2;
  }

  // The stop signals are blocked before DDS and the HTTP server start their threads, and
  // taken by one thread that stops the rest.
  const sigset_t stop_signals = vbrl::block_stop_signals();
  try {
    vbrl::dds::Participant participant(o.domain);
    LiveModel model;
    vbrl::dashboard::Refusals refusals;
    vbrl::dashboard::ServerAttachment attachment(o.server_id);
    const std::string id = client_id();
    vbrl::dashboard::ServerClient server(participant, id, attachment, refusals);
    vbrl::dashboard::DdsFeeds feeds(participant, model, id, attachment, refusals);
    vbrl::dashboard::EventHub hub;
    vbrl::dashboard::WebContext context{model, server, hub, refusals, {}};
    vbrl::dashboard::GuardedServer http(vbrl::dashboard::HttpLimits{}, refusals);
    vbrl::dashboard::add_routes(http, context, o.web_dir);
    if (!http.bind(o.bind, o.port)) {
      spdlog::error("vbrl_dashboard: cannot listen on {}:{} (in use, or not an address of this host)", o.bind, o.port);
      return 1;
    }
    std::thread ticker([&] { tick(o, model, feeds, hub, refusals); });
    std::thread poller([&] { poll_server(o, model, server, hub); });
    std::thread stopper([&] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      spdlog::info("vbrl_dashboard: signal {}, stopping", sig);
      hub.close();
      http.stop();
    });
    spdlog::info("vbrl_dashboard: DDS domain {}, page http://{}:{}/ (files from {})", o.domain, o.bind, o.port, o.web_dir);
    http.listen_after_bind();
    ticker.join();
    poller.join();
    stopper.join();
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("vbrl_dashboard: {}", e.what());
    return 1;
  }
}
