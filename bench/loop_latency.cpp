// loop_latency: the control loop's round trip as one robot sees it, against a running
// qserver: a StateReport written -> the ActionCommand answering it taken, one report in
// flight, N timed exchanges after a warm-up. The agent is in MODE_EVAL, so the server only
// looks up the greedy action and the table is not touched. Like `ddsperf ping`, the answer
// is taken and the next report written in a data-available listener on Cyclone's receive
// thread, so the two figures compare the same path. Run by deploy/bench.sh (rows: loop.*).
#include <CLI/CLI.hpp>
#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <numeric>
#include <vector>

#include "bench/bench_rows.h"
#include "common/dds.h"
#include "common/percentile.h"
#include "bench/protocol_agent.h"
#include "common/topics.h"

namespace vbrl::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct LatencyOptions {
  int domain = 150;
  long long samples = 20000;        // timed exchanges
  long long warmup = 2000;          // exchanges before timing starts
  int actions_per_episode = 100;    // then a terminal report and a new episode
  double connect_timeout_s = 20.0;  // for qserver to match
  double run_timeout_s = 120.0;     // for all exchanges to complete
  std::string rows_path;
};

class LatencyClient {
 public:
  explicit LatencyClient(const LatencyOptions& o)
      : o_(o),
        agent_id_(fmt::format("bench-latency-{}", ::getpid())),
        partition_(topics::agent_reply_partition()),
        agent_(agent_id_, o.actions_per_episode, 1, partition_),
        participant_(o.domain),
        state_writer_(participant_, topics::kState, topics::control_loop_qos()),
        action_reader_(participant_, topics::kAction, topics::control_loop_qos(),
                       [this](const vbrl_msg_ActionCommand& a) { on_action(a); }, partition_) {
    rtts_us_.reserve(std::size_t(o.samples));
  }

  // Round-trip times of the timed exchanges, microseconds, in the order they happened.
  std::vector<double> run() {
    const auto timeout = std::chrono::milliseconds(long(o_.connect_timeout_s * 1000));
    // The server opens the reply partition on the first report: only the report side can be waited for.
    if (!dds::wait_for_match(state_writer_, 1, timeout)) {
      throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", o_.domain, o_.connect_timeout_s));
    }
    std::unique_lock lock(mutex_);
    // The server makes its writer in this process's reply partition on the first report, and
    // an answer written before that writer matched our reader is lost (with DDS Security the
    // match waits for the key exchange): resend the report each second until it is answered,
    // as agents do (docs/PROTOCOL.md); the server answers a repeated seq with the same action.
    const vbrl_msg_StateReport first = agent_.first();
    write(first);
    const auto give_up = Clock::now() + timeout;
    while (!finished_.wait_for(lock, std::chrono::seconds(1), [this] { return answered_ > 0; })) {
      if (Clock::now() > give_up) throw std::runtime_error(fmt::format("no answer to the first report within {} s", o_.connect_timeout_s));
      write(first);
    }
    const auto limit = std::chrono::milliseconds(long(o_.run_timeout_s * 1000));
    if (!finished_.wait_for(lock, limit, [this] { return done_; })) {
      throw std::runtime_error(fmt::format("only {} of {} exchanges answered within {} s", answered_, o_.warmup + o_.samples,
                                           o_.run_timeout_s));
    }
    return rtts_us_;
  }

 private:
  void write(const vbrl_msg_StateReport& r) {
    sent_at_ = Clock::now();
    state_writer_.write(r);
  }

  // On Cyclone's receive thread: time the answer, then write the next report at once.
  void on_action(const vbrl_msg_ActionCommand& a) {
    const auto received = Clock::now();
    std::lock_guard lock(mutex_);
    if (done_ || strncmp(a.agent_id, agent_id_.c_str(), sizeof a.agent_id) != 0 || !agent_.answers(a)) return;
    if (++answered_ > o_.warmup) rtts_us_.push_back(std::chrono::duration<double, std::micro>(received - sent_at_).count());
    if (answered_ == o_.warmup + o_.samples) {
      done_ = true;
      finished_.notify_one();
      return;
    }
    agent_.advance([this](const vbrl_msg_StateReport& r) { write(r); });
  }

  LatencyOptions o_;
  std::string agent_id_;
  std::string partition_;  // reply partition of this process
  std::mutex mutex_;  // guards everything below against the listener
  std::condition_variable finished_;
  ProtocolAgent agent_;
  Clock::time_point sent_at_;
  long long answered_ = 0;
  bool done_ = false;
  std::vector<double> rtts_us_;
  dds::Participant participant_;
  dds::Writer<vbrl_msg_StateReport> state_writer_;
  dds::Reader<vbrl_msg_ActionCommand> action_reader_;  // last: its listener uses all of the above
};

void report(const LatencyOptions& o, std::vector<double> rtts_us) {
  std::sort(rtts_us.begin(), rtts_us.end());
  const double mean = std::accumulate(rtts_us.begin(), rtts_us.end(), 0.0) / double(rtts_us.size());
  const RowFile rows(o.rows_path);
  const std::string how = fmt::format("StateReport -> ActionCommand, 1 eval agent, 1 in flight, N = {} after {} warm-up, "
                                      "min {:.1f} max {:.1f} us",
                                      rtts_us.size(), o.warmup, rtts_us.front(), rtts_us.back());
  rows.add("loop.vbrl_rtt_p50_us", percentile(rtts_us, 50), "us", how);
  rows.add("loop.vbrl_rtt_p90_us", percentile(rtts_us, 90), "us", "same run");
  rows.add("loop.vbrl_rtt_p99_us", percentile(rtts_us, 99), "us", "same run");
  rows.add("loop.vbrl_rtt_mean_us", mean, "us", "same run");
}

}  // namespace
}  // namespace vbrl::bench

int main(int argc, char** argv) {
  vbrl::bench::LatencyOptions o;
  CLI::App app{"loop_latency: state -> action round trip of one eval agent against a running qserver"};
  app.add_option("--domain", o.domain, "DDS domain id of the qserver")->check(CLI::Range(0, 232));
  app.add_option("--samples", o.samples, "timed exchanges")->check(CLI::PositiveNumber);
  app.add_option("--warmup", o.warmup, "exchanges before timing starts")->check(CLI::NonNegativeNumber);
  app.add_option("--actions-per-episode", o.actions_per_episode, "actions before the episode ends and the next opens")
      ->check(CLI::Range(1, 1800));
  app.add_option("--connect-timeout", o.connect_timeout_s, "seconds to wait for qserver")->check(CLI::PositiveNumber);
  app.add_option("--rows", o.rows_path, "append the figures as rows for deploy/bench.sh to this file");
  CLI11_PARSE(app, argc, argv);
  try {
    vbrl::bench::LatencyClient client(o);
    vbrl::bench::report(o, client.run());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loop_latency: %s\n", e.what());
    return 1;
  }
}
