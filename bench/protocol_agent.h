// protocol_agent.h: the wire side of one evaluation agent, without a robot, for the DDS
// benchmarks (loop_latency, scale_client). It plays docs/PROTOCOL.md exactly as sim_agent
// does in --eval mode: seq 0 opens an episode, each ActionCommand answering the current seq
// is followed by the report seq + 1, and after a fixed number of actions a terminal report
// (no answer) closes the episode and the next one opens at once. States are drawn uniformly
// from a seeded stream, so the server's greedy lookup touches the whole table.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "common/dds.h"
#include "common/state_layout.h"
#include "common/state_layout.h"

namespace vbrl::bench {

class ProtocolAgent {
 public:
  // reply_partition: where the server is to publish this agent's actions (the process's
  // own partition, topics::process_reply_partition(); "" = the default partition).
  ProtocolAgent(const std::string& agent_id, int actions_per_episode, std::uint64_t seed, const std::string& reply_partition = {})
      : actions_per_episode_(actions_per_episode), rng_(seed) {
    dds::copy_string(report_.agent_id, agent_id);
    dds::copy_string(report_.reply_partition, reply_partition);
    report_.mode = vbrl_msg_MODE_EVAL;
    report_.state_layout = StateLayout::paper().code();
  }

  // The report that opens the first episode.
  const vbrl_msg_StateReport& first() { return open_episode(); }

  // True when a is the answer to the report in flight (same episode and seq); the agent id
  // is the caller's business.
  bool answers(const vbrl_msg_ActionCommand& a) const { return a.episode == report_.episode && a.seq == report_.seq; }

  // After the answer: writes the next report(s) with write(report). Returns after the one
  // that expects an answer; when the episode is over that is preceded by its terminal report.
  template <typename Write>
  void advance(Write&& write) {
    report_.seq += 1;
    report_.state = draw_state();
    report_.primitives = 1;
    if (int(report_.seq) >= actions_per_episode_) {
      report_.terminated = true;
      write(report_);
      write(open_episode());
      return;
    }
    write(report_);
  }

  const vbrl_msg_StateReport& report() const { return report_; }

 private:
  const vbrl_msg_StateReport& open_episode() {
    report_.episode += 1;
    report_.seq = 0;
    report_.state = draw_state();
    report_.reward = 0.0;
    report_.terminated = report_.truncated = report_.capped = false;
    report_.primitives = 0;
    return report_;
  }
  int draw_state() { return std::uniform_int_distribution<int>(0, StateLayout::paper().count() - 1)(rng_); }

  int actions_per_episode_;
  std::mt19937_64 rng_;
  vbrl_msg_StateReport report_{};
};

}  // namespace vbrl::bench
