// kill_loop.h: qserver killed with SIGKILL at random moments while simulated robots learn,
// restarted on its store each time with the robots riding through, and what every kill lost.
// tests/test_crash.cpp runs it 200 times and checks the bound; bench/kill_bench.cpp runs it
// 1000 times and prints the figures.
//
// Loss of one kill: just before the kill the loop asks the server for its updates counter
// (REQ_STATUS from a participant of its own, answered in about a millisecond once matched);
// after the kill it reads the store the next server will open. Lost updates = counter asked -
// counter stored; lost seconds = kill time - the stored checkpoint's time (counters
// 'checkpoint_unix_s'), counted from the server's start when it died before its first one.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/dds.h"
#include "common/random_draws.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "server/store.h"
#include "tests/process.h"

namespace vbrl::test {

struct KillLoopConfig {
  int domain = 60;
  std::filesystem::path dir;         // the store and every process's output go here
  int kills = 200;
  double min_up_s = 0.2, max_up_s = 0.4;  // each server life, drawn uniformly
  double checkpoint_period_s = 0.1;  // qserver --checkpoint-period
  int robots = 4;                    // sim_agent --count
  std::uint64_t seed = 1;
};

struct KillSample {
  bool came_up = false;  // the server had opened its store (false: killed while starting, nothing served)
  std::optional<std::int64_t> updates_lost;  // absent: the server had not answered before the kill
  double seconds_lost = 0;                   // 0 for a kill while starting
};

struct KillLoopResult {
  std::vector<KillSample> samples;  // one per kill
  std::int64_t stored_updates = 0;  // after the last kill
};

// Asks a server for its status over DDS, from one participant kept across server restarts.
class StatusClient {
 public:
  explicit StatusClient(int domain)
      : participant_(domain),
        writer_(participant_, topics::kControlRequest, topics::control_qos()),
        reader_(participant_, topics::kControlReply, topics::control_qos()),
        waitset_(participant_) {
    waitset_.attach_reader(reader_.get());
  }

  // The server's updates counter, or nullopt when no reply came within `timeout`.
  std::optional<std::int64_t> updates(std::chrono::milliseconds timeout) {
    vbrl_msg_ControlRequest req{};
    to_wire(req.client_id, kClientId);
    req.request_id = ++request_id_;
    req.kind = vbrl_msg_REQ_STATUS;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::optional<std::int64_t> updates;
    while (!updates && std::chrono::steady_clock::now() < deadline) {
      if (writer_.matched() > 0 && reader_.matched() > 0) writer_.write(req);
      waitset_.wait(std::chrono::milliseconds(10));
      reader_.take_each([&](const vbrl_msg_ControlReply& r) {
        if (r.request_id != req.request_id || std::string(r.client_id) != kClientId || !r.ok || !r.json) return;
        updates = nlohmann::json::parse(r.json, nullptr, false).value("updates", std::int64_t(-1));
      });
    }
    return updates;
  }

 private:
  static constexpr const char* kClientId = "kill-loop";
  dds::Participant participant_;
  dds::Writer<vbrl_msg_ControlRequest> writer_;
  dds::Reader<vbrl_msg_ControlReply> reader_;
  dds::WaitSet waitset_;
  std::uint32_t request_id_ = 0;
};

inline double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

inline std::vector<std::string> kill_loop_server_args(const KillLoopConfig& c) {
  return {bin("qserver"), "--domain", std::to_string(c.domain), "--store", (c.dir / "vbrl.sqlite").string(), "--seed",
          std::to_string(c.seed), "--checkpoint-period", std::to_string(c.checkpoint_period_s), "--progress", "60"};
}

// What the store holds now: (updates, checkpoint time); throws when the store cannot be opened.
inline std::pair<std::int64_t, double> stored_progress(const std::filesystem::path& store) {
  const Store s(store.string(), Store::Mode::kReadOnly);
  const std::optional<Checkpoint> c = s.load_checkpoint();
  if (!c) return {0, 0.0};
  return {c->counters.at("updates").get<std::int64_t>(), c->counters.value("checkpoint_unix_s", 0.0)};
}

// Whether a life had opened its store when it was killed (its log says so; a kill can also come
// while it starts, before it opened anything). Throws when it failed: qserver logs an error
// ("qserver: ...") and exits when it cannot open or load its store.
inline bool came_up(const std::filesystem::path& log, int life) {
  const std::string out = read_file(log);
  if (out.find("qserver: ") != std::string::npos) {
    throw std::runtime_error("qserver life " + std::to_string(life) + " failed: " + out);
  }
  return out.find("resumed from") != std::string::npos || out.find("new store") != std::string::npos;
}

// Runs the loop; the robots learn throughout and are stopped at the end.
inline KillLoopResult run_kill_loop(const KillLoopConfig& c) {
  std::mt19937_64 rng(c.seed);
  StatusClient client(c.domain);
  Process robots({bin("sim_agent"), "--domain", std::to_string(c.domain), "--count", std::to_string(c.robots), "--episodes",
                  "100000000", "--seed", std::to_string(c.seed), "--connect-timeout", "600"},
                 c.dir / "robots.out");
  KillLoopResult result;
  for (int life = 0; life < c.kills; ++life) {
    const std::filesystem::path log = c.dir / ("qserver-" + std::to_string(life % 2) + ".out");
    std::optional<Process> server(std::in_place, kill_loop_server_args(c), log);
    const double started = unix_now_s();
    const auto kill_at = std::chrono::steady_clock::now() + std::chrono::duration<double>(uniform_draw(rng, c.min_up_s, c.max_up_s));
    std::this_thread::sleep_until(kill_at - std::chrono::milliseconds(30));
    KillSample sample;
    const std::optional<std::int64_t> asked = client.updates(std::chrono::milliseconds(30));
    const double killed = unix_now_s();
    server.reset();  // SIGKILL, and wait for it
    sample.came_up = came_up(log, life);
    const auto [stored, stored_at] = stored_progress(c.dir / "vbrl.sqlite");
    // The server learns on between its answer and the kill, and a checkpoint in that gap may
    // hold more updates than it said (seen once at a 0.1 s period on a loaded machine): no loss.
    if (asked) sample.updates_lost = std::max<std::int64_t>(0, *asked - stored);
    if (sample.came_up) sample.seconds_lost = killed - std::max(stored_at, started);
    result.samples.push_back(sample);
    result.stored_updates = stored;
  }
  return result;
}

// The q-quantile (0..1, nearest rank) of some figures; 0 for none.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}
// The median and the largest of some figures (0, 0 for none).
inline std::pair<double, double> median_and_max(const std::vector<double>& v) { return {quantile(v, 0.5), quantile(v, 1.0)}; }

}  // namespace vbrl::test
