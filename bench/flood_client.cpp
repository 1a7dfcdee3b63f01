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
#include <CLI/CLI.hpp>
#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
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
};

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

long long flood(const FloodOptions& o) {
  const std::string partition = topics::process_reply_partition();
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
