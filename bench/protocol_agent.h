// protocol_agent.h: the wire side of one evaluation agent, without a robot, for the DDS
// benchmarks (loop_latency, scale_client). It plays docs/PROTOCOL.md through the agent link
// sim_agent's robots use (robot_agent/link/agent_link.h), in --eval mode: seq 0 opens an episode, each ActionCommand answering the current seq
// is followed by the report seq + 1, and after a fixed number of actions a terminal report
// (no answer) closes the episode and the next one opens at once. States are drawn uniformly
// from a seeded stream, so the server's greedy lookup touches the whole table.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "common/random_draws.h"
#include "common/state_layout.h"
#include "robot_agent/link/agent_link.h"

namespace vbrl::bench {

class ProtocolAgent {
 public:
  // reply_partition: where the server is to publish this agent's actions (the process's
  // own partition, topics::agent_reply_partition(); "" = the default partition).
  ProtocolAgent(const std::string& agent_id, int actions_per_episode, std::uint64_t seed, const std::string& reply_partition = {})
      : link_(agent_link_config(agent_id, StateLayout::paper(), AgentMode::kEval, reply_partition)), actions_per_episode_(actions_per_episode), rng_(seed) {}

  // The report that opens the first episode.
  const vbrl_msg_StateReport& first() { return open_episode(); }

  // True when a is the answer to the report in flight (same episode and seq), which it then
  // takes; the agent id is the caller's business.
  bool answers(const vbrl_msg_ActionCommand& a) { return link_.take_action(a).kind == AgentLink::Answered::kAction; }

  // After the answer: writes the next report(s) with write(report). Returns after the one
  // that expects an answer; when the episode is over that is preceded by its terminal report.
  template <typename Write>
  void advance(Write&& write) {
    ActionResult r;
    r.state = draw_state();
    r.primitives = 1;
    r.terminated = int(link_.last_report().seq) + 1 >= actions_per_episode_;
    write(link_.report(r));
    if (r.terminated) write(open_episode());
  }

  const vbrl_msg_StateReport& report() const { return link_.last_report(); }

 private:
  const vbrl_msg_StateReport& open_episode() { return link_.open(++episode_, draw_state()); }
  int draw_state() { return index_draw(rng_, StateLayout::paper().count()); }

  AgentLink link_;
  int actions_per_episode_;
  std::mt19937_64 rng_;
  std::uint32_t episode_ = 0;
};

}  // namespace vbrl::bench
