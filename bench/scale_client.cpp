// scale_client: K evaluation agents in one process against a running qserver, each keeping
// one StateReport in flight (an answer is followed at once by that agent's next report), so
// the K loops are pipelined the way sim_agent --count K runs them, minus the simulation.
// Like sim_agent it takes every action that has arrived in one burst and flushes the
// reports written for them once (write batching, see common/dds.h Writer::write_batched).
// It counts the exchanges answered inside a fixed wall-clock window shared by every client
// process of one measurement (--start-at, Unix milliseconds), so deploy/bench.sh can add
// up several processes. With --batch the reports written in one pass go as StateBatch samples
// (vbrl/state_batch, docs/PROTOCOL.md "Batches"; --batch-split 2 sends the first half of a
// round as soon as it is gathered) and the answers come as ActionBatch samples. Prints one
// summary line (window_cpu_s: this process's user + system CPU within the window, seconds;
// window_samples: report samples written in it, single or batch; batch_bytes: the largest
// batch sample's XCDR1 size):
//   agents=K exchanges=N window_s=S exchanges_per_s=R mean_rtt_us=T path=single|batch
//   window_samples=M window_cpu_s=C batch_bytes=B
#include <CLI/CLI.hpp>
#include <spdlog/fmt/fmt.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <optional>

#include <charconv>
#include <chrono>
#include <cstring>
#include <iostream>
#include <memory>
#include <string_view>
#include <vector>

#include "common/dds.h"
#include "bench/protocol_agent.h"
#include "common/state_batch.h"
#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct ScaleOptions {
  int domain = 150;
  int agents = 1;                   // K agents in this process
  double seconds = 5.0;             // measurement window
  long long start_at_ms = 0;        // window start, Unix ms; 0 = one second after matching
  int actions_per_episode = 100;
  std::string id_prefix;            // agent ids "<prefix>-<k>"; default bench-scale-<pid>
  double connect_timeout_s = 20.0;
  bool batch = false;               // reports as StateBatch samples, answers as ActionBatch
  int batch_split = 1;              // batches one round is cut into (2: pipelined halves)
};

// The XCDR1 size of a StateBatch sample, bytes, with its 4-byte encapsulation header: what
// ddsperf's `size` is set to for the same payload (deploy/bench.sh). @final structs serialise
// field by field, each aligned to its own size (8 at most) from the start of the payload;
// a string is a 4-byte length (with the NUL) and its characters, a sequence a 4-byte count
// and its elements.
class Xcdr1Size {
 public:
  void align_add(std::size_t n) { at_ = (at_ + n - 1) / n * n + n; }
  void string(const char* s) {
    align_add(4);
    at_ += std::strlen(s) + 1;
  }
  void report(const vbrl_msg_StateReport& r) {
    string(r.agent_id);
    for (int i = 0; i < 3; ++i) align_add(4);  // episode, seq, state
    align_add(8);                              // reward
    at_ += 3;                                  // terminated, truncated, capped
    align_add(4);                              // primitives
    at_ += 1;                                  // mode
    align_add(4);                              // state_layout
    string(r.reply_partition);
    at_ += 1;                                  // body
    string(r.role);
  }
  std::size_t batch(const vbrl_msg_StateBatch& b) {
    at_ = 0;
    string(b.batch_id);
    align_add(8);  // batch_seq
    string(b.reply_partition);
    align_add(4);  // the entries' count
    for (std::uint32_t i = 0; i < b.reports._length; ++i) report(b.reports._buffer[i]);
    return at_ + 4;
  }

 private:
  std::size_t at_ = 0;
};

// User + system CPU this process has used, seconds.
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

struct Slot {
  explicit Slot(ProtocolAgent a) : agent(std::move(a)) {}
  ProtocolAgent agent;
  Clock::time_point sent_at;
};

class ScaleClient {
 public:
  explicit ScaleClient(const ScaleOptions& o)
      : o_(o),
        prefix_((o.id_prefix.empty() ? fmt::format("bench-scale-{}", ::getpid()) : o.id_prefix) + "-"),
        partition_(topics::agent_reply_partition()),
        participant_(o.domain),
        state_writer_(participant_, topics::kState, topics::control_loop_qos()),
        action_reader_(participant_, topics::kAction, topics::control_loop_qos(), {}, partition_),
        waitset_(participant_) {
    for (int k = 0; k < o.agents; ++k) slots_.emplace_back(ProtocolAgent(prefix_ + std::to_string(k), o.actions_per_episode, 1000 + k, partition_));
    waitset_.attach_reader(action_reader_.get());
    if (o.batch) {
      batch_writer_.emplace(participant_, topics::kStateBatch, topics::batch_qos());
      batch_reader_.emplace(participant_, topics::kActionBatch, topics::batch_qos(), dds::Reader<vbrl_msg_ActionBatch>::Handler{}, partition_);
      waitset_.attach_reader(batch_reader_->get());
      const int split = std::max(1, o.batch_split);
      chunk_ = std::size_t(std::clamp((o.agents + split - 1) / split, 1, int(vbrl_msg_MAX_BATCH)));
      pending_.reserve(chunk_);
    }
  }

  void run() {
    const auto timeout = std::chrono::milliseconds(long(o_.connect_timeout_s * 1000));
    // The server opens this process's reply partition on its first report, so only the
    // report side can be waited for here.
    const bool matched = batch_writer_ ? dds::wait_for_match(*batch_writer_, 1, timeout) : dds::wait_for_match(state_writer_, 1, timeout);
    if (!matched) {
      throw std::runtime_error(fmt::format("no qserver found on DDS domain {} within {} s", o_.domain, o_.connect_timeout_s));
    }
    set_window();
    for (Slot& s : slots_) write(s, s.agent.first());
    flush();
    const auto stop_at = window_end_ + std::chrono::milliseconds(200);
    while (Clock::now() < stop_at) {
      waitset_.wait(std::chrono::milliseconds(20));
      note_window_cpu(Clock::now());
      action_reader_.take_each([this](const vbrl_msg_ActionCommand& a) { on_action(a); });
      if (batch_reader_) {
        batch_reader_->take_each([this](const vbrl_msg_ActionBatch& b) {
          for (std::uint32_t i = 0; i < b.actions._length; ++i) on_action(b.actions._buffer[i]);
        });
      }
      resend_unanswered();
      flush();
    }
    const double window_s = std::chrono::duration<double>(window_end_ - window_begin_).count();
    std::cout << fmt::format(
                     "agents={} exchanges={} window_s={:.3f} exchanges_per_s={:.1f} mean_rtt_us={:.1f} path={} window_samples={} "
                     "window_cpu_s={:.3f} batch_bytes={}",
                     o_.agents, exchanges_, window_s, double(exchanges_) / window_s, exchanges_ ? rtt_sum_us_ / double(exchanges_) : 0.0,
                     batch_writer_ ? "batch" : "single", window_samples_, cpu_end_s_ - cpu_begin_s_, batch_bytes_)
              << std::endl;
  }

 private:
  // The window in this process's steady clock; the agents warm up until it opens.
  void set_window() {
    const auto now = Clock::now();
    if (o_.start_at_ms == 0) {
      window_begin_ = now + std::chrono::seconds(1);
    } else {
      const long long now_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                                   std::chrono::system_clock::now().time_since_epoch()).count();
      if (now_ms >= o_.start_at_ms) throw std::runtime_error("matched the server only after the window opened; start earlier");
      window_begin_ = now + std::chrono::milliseconds(o_.start_at_ms - now_ms);
    }
    window_end_ = window_begin_ + std::chrono::milliseconds(long(o_.seconds * 1000));
  }

  // The process's CPU when the window opens and when it closes (checked once a pass).
  void note_window_cpu(Clock::time_point now) {
    if (cpu_begin_s_ < 0 && now >= window_begin_) {
      cpu_begin_s_ = process_cpu_s();
      samples_at_begin_ = samples_;
    }
    if (cpu_end_s_ < 0 && now >= window_end_) {
      cpu_end_s_ = process_cpu_s();
      window_samples_ = samples_ - samples_at_begin_;
    }
  }

  void write(Slot& s, const vbrl_msg_StateReport& r) {
    s.sent_at = Clock::now();
    if (!batch_writer_) {
      ++samples_;
      return state_writer_.write_batched(r);
    }
    pending_.push_back(r);
    if (pending_.size() >= chunk_) send_batch();
  }

  void flush() {
    if (batch_writer_) return send_batch();
    state_writer_.flush();
  }

  void send_batch() {
    if (pending_.empty()) return;
    const vbrl_msg_StateBatch b = borrowed_state_batch(partition_, ++samples_, pending_);
    batch_writer_->write(b);
    batch_bytes_ = std::max(batch_bytes_, Xcdr1Size().batch(b));
    pending_.clear();
  }

  // A report unanswered for 1 s is sent again, as agents do (docs/PROTOCOL.md): the answers
  // to the first reports are lost when the server's writer in this process's reply partition
  // (made on the first report) matches our reader only after they were written, as with DDS
  // Security, whose match waits for the key exchange.
  void resend_unanswered() {
    const auto stale = Clock::now() - std::chrono::seconds(1);
    for (Slot& s : slots_) {
      if (s.sent_at < stale) write(s, s.agent.report());
    }
  }

  // Index k of "<prefix>-<k>", or -1 for an id that is not ours (none should arrive: the
  // actions come in this process's own reply partition).
  int slot_of(std::string_view id) const {
    if (!id.starts_with(prefix_)) return -1;
    int k = -1;
    const auto [end, ec] = std::from_chars(id.data() + prefix_.size(), id.data() + id.size(), k);
    if (ec != std::errc() || end != id.data() + id.size() || k < 0 || k >= int(slots_.size())) return -1;
    return k;
  }

  // One action of a burst: count the answer if inside the window, then go on (the report
  // is flushed with the rest of the burst's).
  void on_action(const vbrl_msg_ActionCommand& a) {
    const auto received = Clock::now();
    const int k = slot_of(wire_view(a.agent_id));
    if (k < 0) return;
    Slot& s = slots_[std::size_t(k)];
    if (!s.agent.answers(a)) return;
    if (received >= window_end_) return;  // this agent's loop stops here
    if (received >= window_begin_) {
      ++exchanges_;
      rtt_sum_us_ += std::chrono::duration<double, std::micro>(received - s.sent_at).count();
    }
    s.agent.advance([&](const vbrl_msg_StateReport& r) { write(s, r); });
  }

  ScaleOptions o_;
  std::string prefix_;  // "<prefix>-"
  std::string partition_;  // reply partition of this process
  std::vector<Slot> slots_;
  Clock::time_point window_begin_, window_end_;
  long long exchanges_ = 0;
  long long samples_ = 0;  // report samples written (single reports, or batches)
  long long samples_at_begin_ = 0, window_samples_ = 0;  // samples_ when the window opened; written within it
  double cpu_begin_s_ = -1, cpu_end_s_ = -1;            // process CPU at the window's ends, seconds
  std::size_t batch_bytes_ = 0;                          // the largest batch sample written, XCDR1 bytes
  double rtt_sum_us_ = 0.0;
  std::vector<vbrl_msg_StateReport> pending_;  // --batch: reports gathered for the next batch
  std::size_t chunk_ = vbrl_msg_MAX_BATCH;     // --batch: entries a batch is sent at
  dds::Participant participant_;
  dds::Writer<vbrl_msg_StateReport> state_writer_;
  dds::Reader<vbrl_msg_ActionCommand> action_reader_;
  std::optional<dds::Writer<vbrl_msg_StateBatch>> batch_writer_;
  std::optional<dds::Reader<vbrl_msg_ActionBatch>> batch_reader_;
  dds::WaitSet waitset_;
};

}  // namespace
}  // namespace vbrl::bench

int main(int argc, char** argv) {
  vbrl::bench::ScaleOptions o;
  CLI::App app{"scale_client: K pipelined eval agents against a running qserver, exchanges counted in a fixed window"};
  app.add_option("--domain", o.domain, "DDS domain id of the qserver")->check(CLI::Range(0, 232));
  app.add_option("--agents", o.agents, "agents in this process, one report in flight each")->check(CLI::Range(1, 4096));
  app.add_option("--seconds", o.seconds, "length of the measurement window")->check(CLI::PositiveNumber);
  app.add_option("--start-at", o.start_at_ms, "window start, Unix milliseconds (same for every client of one point)");
  app.add_option("--actions-per-episode", o.actions_per_episode, "actions before the episode ends and the next opens")
      ->check(CLI::Range(1, 1800));
  app.add_option("--id-prefix", o.id_prefix, "agent id prefix (default bench-scale-<pid>)");
  app.add_option("--connect-timeout", o.connect_timeout_s, "seconds to wait for qserver")->check(CLI::PositiveNumber);
  app.add_flag("--batch", o.batch, "send reports as StateBatch samples (vbrl/state_batch), one per pass");
  app.add_option("--batch-split", o.batch_split, "with --batch: batches a round is cut into (2: pipelined halves)")->check(CLI::Range(1, 64));
  CLI11_PARSE(app, argc, argv);
  try {
    vbrl::bench::ScaleClient client(o);
    client.run();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scale_client: %s\n", e.what());
    return 1;
  }
}
