// server_peer.h: for the tests of the agent's DDS side (test_agent_channel, test_resend_timer):
// a participant that holds the server's end of docs/PROTOCOL.md's topics with real DDS
// entities (its status, the state and mission-request readers, a mission writer and an action
// writer in one reply partition), so each test can play the server's part message by message.
#pragma once

#include <string>
#include <vector>

#include "common/dds.h"
#include "common/state_layout.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "tests/wait_until.h"

namespace vbrl::test {

struct ServerPeer {
  // reply_partition: where its actions and missions go (the agent process's, AgentChannel::reply_partition()).
  ServerPeer(int domain, const std::string& reply_partition)
      : participant(domain),
        status(participant, topics::kStatus, topics::status_qos()),
        states(participant, topics::kState, topics::control_loop_qos()),
        requests(participant, topics::kMissionRequest, topics::control_loop_qos()),
        missions(participant, topics::kMission, topics::control_loop_qos(), reply_partition),
        actions(participant, topics::kAction, topics::control_loop_qos(), reply_partition) {}

  // Publishes a status naming this peer server_id, in `layout`.
  void announce(const std::string& server_id, const StateLayout& layout = StateLayout::paper()) {
    vbrl_msg_ServerStatus s{};
    to_wire(s.server_id, server_id);
    s.state_layout = layout.code();
    s.state_count = std::uint32_t(layout.count());
    status.write(s);
  }

  void act(const std::string& agent_id, std::uint32_t episode, std::uint32_t seq, std::uint8_t action) {
    vbrl_msg_ActionCommand a{};
    to_wire(a.agent_id, agent_id);
    a.episode = episode;
    a.seq = seq;
    a.action = action;
    actions.write(a);
  }

  // Takes the reports that arrived into `reports`; waits until there are `count`, false on timeout.
  bool wait_reports(std::vector<vbrl_msg_StateReport>& reports, std::size_t count) {
    return wait_until([&] {
      states.take_each_with_info([&](const vbrl_msg_StateReport* r, const vbrl_msg_StateReport&, const dds_sample_info_t&) {
        if (r) reports.push_back(*r);
      });
      return reports.size() >= count;
    });
  }

  dds::Participant participant;
  dds::Writer<vbrl_msg_ServerStatus> status;
  dds::Reader<vbrl_msg_StateReport> states;
  dds::Reader<vbrl_msg_MissionRequest> requests;
  dds::Writer<vbrl_msg_Mission> missions;
  dds::Writer<vbrl_msg_ActionCommand> actions;
};

}  // namespace vbrl::test
