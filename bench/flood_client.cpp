// flood_client: one hostile DDS participant that floods a running qserver with state reports
// for deploy/bench.sh's flood section (rows: flood.*), while loop_latency times a legitimate
// agent's round trip. Every report is well formed and under an id of its own (--ids of them),
// and each opens a new evaluation episode, so each one that passes the server's rate limits
// costs a greedy lookup and an answer; the answers are read (a reader in its reply partition),
// as a peer that wants to cost the server most would. --pattern restarts: seq 0 again and again
// (restarts, off-protocol: the server's per-agent rate limit refuses most); --pattern episodes:
// seq 0 then a terminal seq 1, one-step episodes that follow the protocol and are all taken.
// --rate caps the reports per second (0: as fast as the writer goes). Stops after --seconds or
// on SIGINT/SIGTERM, and prints "reports=N seconds=S rate_per_s=R answers=A".
// Other floods (--kind): control (REQ_TABLE or REQ_STATUS, --request, under --ids client ids),
// view (frame requests for the robots --victim-prefix-0.. --victim-robots of a sim_agent, under
// --ids client ids) and ids (--participants participants claiming --ids agent ids each and
// refreshing them). With --server-pid the server's resident memory is printed before, at the
// end of the flood and --settle seconds after it; with --measure-s the learning rate (learning
// episodes per second, from vbrl/status) over that long before the flood and during it:
// "rss_before_kb=.. rss_end_kb=.. rss_after_kb=.. learn_quiet_per_s=.. learn_flood_per_s=..".
#include <CLI/CLI.hpp>
#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include "common/dds.h"
#include "common/random_draws.h"
#include "common/state_layout.h"
#include "common/topics.h"

namespace vbrl::bench {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;  // SIGINT / SIGTERM: stop flooding and print the count
extern "C" void on_stop_signal(int) { g_stop = 1; }

struct FloodOptions {
  int domain = 150;
  int ids = 64;             // agent ids the flood is spread over
  double seconds = 5.0;     // how long it floods
  double rate_per_s = 0.0;  // reports per second; 0: unthrottled
  std::string pattern = "restarts";  // or "episodes"
  double connect_timeout_s = 20.0;
  std::string kind = "states";       // states, control, view or ids
  std::string request = "table";     // control: table or status
  std::string victim_prefix = "victim";
  int victim_robots = 16;
  int participants = 10;             // ids: participants of this process
  int server_pid = 0;                // print its resident memory when set
  double settle_s = 10.0;            // ... this long after the flood
  double measure_s = 0.0;            // learning rate over this long before the flood, and during it
};

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

long rss_kb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// Learning episodes the server reported last (vbrl/status), and when.
class LearnRate {
 public:
  explicit LearnRate(const dds::Participant& p) : reader_(p, topics::kStatus, topics::status_qos()) {}
  // Learning episodes per second over the next `window_s` seconds.
  double measure(double window_s) {
    const auto [e0, t0] = latest(Clock::now() + seconds(3.0));
    std::this_thread::sleep_for(seconds(window_s));
    const auto [e1, t1] = latest(Clock::now() + seconds(3.0));
    const double s = std::chrono::duration<double>(t1 - t0).count();
    return s > 0 ? double(e1 - e0) / s : 0.0;
  }
  // The first status newer than the last one seen, or the last one at `deadline`.
  std::pair<std::uint64_t, Clock::time_point> latest(Clock::time_point deadline) {
    bool fresh = false;
    while (!fresh && Clock::now() < deadline) {
      reader_.take_each([&](const vbrl_msg_ServerStatus& st) {
        episodes_ = st.learn_episodes;
        heard_ = Clock::now();
        fresh = true;
      });
      if (!fresh) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return {episodes_, heard_};
  }

 private:
  dds::Reader<vbrl_msg_ServerStatus> reader_;
  std::uint64_t episodes_ = 0;
  Clock::time_point heard_ = Clock::now();
};

// Sends until the flood's end, at o.rate_per_s if set; send(n) sends the n-th message and
// returns how many it sent.
template <typename Send>
long long paced(const FloodOptions& o, Send&& send) {
  const auto start = Clock::now();
  const auto end = start + seconds(o.seconds);
  long long sent = 0;
  while (Clock::now() < end && !g_stop) {
    sent += send(sent);
    if (o.rate_per_s > 0.0) std::this_thread::sleep_until(start + seconds(double(sent) / o.rate_per_s));
  }
  return sent;
}

long long flood_control(const FloodOptions& o, const dds::Participant& participant) {
  dds::Writer<vbrl_msg_ControlRequest> writer(participant, topics::kControlRequest, topics::control_qos());
  if (!dds::wait_for_match(writer, 1, std::chrono::milliseconds(long(o.connect_timeout_s * 1000)))) {
    throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", o.domain, o.connect_timeout_s));
  }
  vbrl_msg_ControlRequest req{};
  req.kind = o.request == "table" ? vbrl_msg_REQ_TABLE : vbrl_msg_REQ_STATUS;
  return paced(o, [&](long long n) {
    std::snprintf(req.client_id, sizeof req.client_id, "flood-%d-%lld", int(::getpid()), n % o.ids);
    req.request_id = std::uint64_t(n);
    writer.write_batched(req);
    if (n % 64 == 0) writer.flush();
    return 1;
  });
}

long long flood_views(const FloodOptions& o, const dds::Participant& participant) {
  dds::Writer<vbrl_msg_ViewRequest> writer(participant, topics::kViewRequest, topics::view_request_qos());
  if (!dds::wait_for_match(writer, 1, std::chrono::milliseconds(long(o.connect_timeout_s * 1000)))) {
    throw std::runtime_error(fmt::format("no sim_agent found on DDS domain {} within {} s", o.domain, o.connect_timeout_s));
  }
  vbrl_msg_ViewRequest req{};
  req.frames = true;
  return paced(o, [&](long long n) {
    std::snprintf(req.client_id, sizeof req.client_id, "flood-%d-%lld", int(::getpid()), n % o.ids);
    std::snprintf(req.agent_id, sizeof req.agent_id, "%s-%lld", o.victim_prefix.c_str(), n % o.victim_robots);
    writer.write(req);
    return 1;
  });
}

// Each participant claims its ids with seq 0 reports, again and again so none goes idle.
long long flood_ids(const FloodOptions& o) {
  std::vector<std::unique_ptr<dds::Participant>> participants;
  std::vector<std::unique_ptr<dds::Writer<vbrl_msg_StateReport>>> writers;
  for (int p = 0; p < o.participants; ++p) {
    participants.push_back(std::make_unique<dds::Participant>(o.domain));
    writers.push_back(std::make_unique<dds::Writer<vbrl_msg_StateReport>>(*participants.back(), topics::kState, topics::control_loop_qos()));
  }
  for (const auto& w : writers) {
    if (!dds::wait_for_match(*w, 1, std::chrono::milliseconds(long(o.connect_timeout_s * 1000)))) {
      throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", o.domain, o.connect_timeout_s));
    }
  }
  vbrl_msg_StateReport r{};
  r.state_layout = StateLayout::paper().code();
  r.mode = vbrl_msg_MODE_EVAL;
  return paced(o, [&](long long n) {
    const long long p = (n / o.ids) % o.participants;
    std::snprintf(r.agent_id, sizeof r.agent_id, "ids-%d-%lld-%lld", int(::getpid()), p, n % o.ids);
    r.episode = std::uint32_t(1 + n / (std::int64_t(o.ids) * o.participants));
    writers[std::size_t(p)]->write_batched(r);
    if (n % 256 == 0) writers[std::size_t(p)]->flush();
    return 1;
  });
}


std::vector<vbrl_msg_StateReport> flood_reports(const FloodOptions& o, const std::string& partition) {
  std::vector<vbrl_msg_StateReport> reports(std::size_t(o.ids));
  for (int i = 0; i < o.ids; ++i) {
    vbrl_msg_StateReport& r = reports[std::size_t(i)];
    r = vbrl_msg_StateReport{};
    std::snprintf(r.agent_id, sizeof r.agent_id, "flood-%d-%d", int(::getpid()), i);
    std::snprintf(r.reply_partition, sizeof r.reply_partition, "%s", partition.c_str());
    r.state_layout = StateLayout::paper().code();
    r.mode = vbrl_msg_MODE_EVAL;
    r.seq = 0;
  }
  return reports;
}

long long flood_states(const FloodOptions& o) {
  const std::string partition = topics::agent_reply_partition();
  dds::Participant participant(o.domain);
  dds::Writer<vbrl_msg_StateReport> writer(participant, topics::kState, topics::control_loop_qos());
  std::atomic<long long> answers{0};
  dds::Reader<vbrl_msg_ActionCommand> answers_reader(participant, topics::kAction, topics::control_loop_qos(),
                                                     [&](const vbrl_msg_ActionCommand&) { ++answers; }, partition);
  if (!dds::wait_for_match(writer, 1, std::chrono::milliseconds(long(o.connect_timeout_s * 1000)))) {
    throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", o.domain, o.connect_timeout_s));
  }
  std::vector<vbrl_msg_StateReport> reports = flood_reports(o, partition);
  std::mt19937_64 rng(1);
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds));
  long long sent = 0;
  while (Clock::now() < end && !g_stop) {
    vbrl_msg_StateReport& r = reports[std::size_t(sent % o.ids)];
    ++r.episode;  // seq 0 of a new episode: each report is answered
    r.state = index_draw(rng, StateLayout::paper().count());
    writer.write(r);
    ++sent;
    if (o.pattern == "episodes") {  // ... and ended at once: the server answered seq 0 before it reads seq 1
      vbrl_msg_StateReport end = r;
      end.seq = 1;
      end.terminated = true;
      end.primitives = 1;
      writer.write(end);
      ++sent;
    }
    if (o.rate_per_s > 0.0) {  // hold back to the rate, one report per period on average
      const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(double(sent) / o.rate_per_s));
      std::this_thread::sleep_until(due);
    }
  }
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("reports=%lld seconds=%.3f rate_per_s=%.0f answers=%lld\n", sent, s, double(sent) / s, answers.load());
  return sent;
}

long long flood_kind(const FloodOptions& o) {
  if (o.kind == "states") return flood_states(o);
  if (o.kind == "ids") return flood_ids(o);
  dds::Participant participant(o.domain);
  return o.kind == "control" ? flood_control(o, participant) : flood_views(o, participant);
}

// The flood on a thread of its own while the learning rate is measured, then the memory.
void flood(const FloodOptions& o) {
  std::optional<dds::Participant> watcher;
  std::optional<LearnRate> rate;
  double quiet = 0.0, flooded = 0.0;
  if (o.measure_s > 0.0) {
    watcher.emplace(o.domain);
    rate.emplace(*watcher);
    quiet = rate->measure(o.measure_s);
  }
  const long before = o.server_pid ? rss_kb(o.server_pid) : -1;
  const auto start = Clock::now();
  long long sent = 0;
  std::thread flooding([&] { sent = flood_kind(o); });
  if (rate) flooded = rate->measure(std::min(o.measure_s, o.seconds * 0.8));
  flooding.join();
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  if (o.kind != "states") std::printf("kind=%s messages=%lld seconds=%.3f rate_per_s=%.0f\n", o.kind.c_str(), sent, s, double(sent) / s);
  if (rate) std::printf("learn_quiet_per_s=%.1f learn_flood_per_s=%.1f\n", quiet, flooded);
  if (!o.server_pid) return;
  const long end = rss_kb(o.server_pid);
  std::this_thread::sleep_for(seconds(o.settle_s));
  std::printf("rss_before_kb=%ld rss_end_kb=%ld rss_after_kb=%ld\n", before, end, rss_kb(o.server_pid));
}

}  // namespace
}  // namespace vbrl::bench

int main(int argc, char** argv) {
  vbrl::bench::FloodOptions o;
  CLI::App app{"flood_client: one participant flooding a running qserver with state reports"};
  app.add_option("--domain", o.domain, "DDS domain id of the qserver")->check(CLI::Range(0, 232));
  app.add_option("--ids", o.ids, "agent ids the flood is spread over")->check(CLI::Range(1, 100000));
  app.add_option("--seconds", o.seconds, "how long to flood")->check(CLI::PositiveNumber);
  app.add_option("--pattern", o.pattern, "restarts (seq 0 again and again) or episodes (seq 0, then a terminal seq 1)")
      ->check(CLI::IsMember({"restarts", "episodes"}));
  app.add_option("--rate", o.rate_per_s, "reports per second (0: as fast as the writer goes)")->check(CLI::NonNegativeNumber);
  app.add_option("--kind", o.kind, "what to flood: states, control, view or ids")->check(CLI::IsMember({"states", "control", "view", "ids"}));
  app.add_option("--request", o.request, "control: table or status")->check(CLI::IsMember({"table", "status"}));
  app.add_option("--victim-prefix", o.victim_prefix, "view: the sim_agent's --id-prefix");
  app.add_option("--victim-robots", o.victim_robots, "view: its robots")->check(CLI::Range(1, 4096));
  app.add_option("--participants", o.participants, "ids: participants claiming --ids ids each")->check(CLI::Range(1, 100));
  app.add_option("--server-pid", o.server_pid, "print this process's resident memory before, after and --settle s after");
  app.add_option("--settle", o.settle_s, "seconds after the flood the memory is read again")->check(CLI::NonNegativeNumber);
  app.add_option("--measure-s", o.measure_s, "learning rate over this long before and during the flood (0: not measured)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, vbrl::bench::on_stop_signal);
  std::signal(SIGTERM, vbrl::bench::on_stop_signal);
  try {
    vbrl::bench::flood(o);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flood_client: %s\n", e.what());
    return 1;
  }
}
