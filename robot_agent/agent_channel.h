// agent_channel.h: the DDS side of an agent process (docs/PROTOCOL.md): one participant,
// writers for state reports and mission requests, readers for actions (in this process's own
// reply partition, so it reads its own agents' actions and nothing else) and missions, and a
// waitset on both readers. Every agent link of the process (agent_link.h) sends through it:
// sim_agent's K robots and real_agent's one.
#pragma once

#include <chrono>
#include <string>

#include "common/dds.h"
#include "common/topics.h"

namespace vbrl {

class AgentChannel {
 public:
  explicit AgentChannel(int domain);

  // Waits until qserver's state reader (and, for learning, its mission reader and writer)
  // have matched, so nothing sent is lost; throws std::runtime_error naming the domain when
  // no server is found within timeout. The action reader is not waited for: the server
  // opens this process's reply partition on its first report.
  void connect(std::chrono::milliseconds timeout, bool missions);

  // Queued, and sent together at flush().
  void send(const vbrl_msg_StateReport& report) { state_writer_.write_batched(report); }
  void send(const vbrl_msg_MissionRequest& request) { mission_writer_.write_batched(request); }
  void flush();

  // Blocks until an action or a mission arrived, or timeout.
  void wait(std::chrono::milliseconds timeout) { waitset_.wait(timeout); }
  template <typename OnAction, typename OnMission>
  void take(OnAction&& on_action, OnMission&& on_mission) {
    mission_reader_.take_each(on_mission);
    action_reader_.take_each(on_action);
  }

  const dds::Participant& participant() const { return participant_; }
  const std::string& reply_partition() const { return partition_; }
  int domain() const { return domain_; }

 private:
  int domain_;
  std::string partition_;  // this process's reply partition: the server answers our reports there
  dds::Participant participant_;
  dds::Writer<vbrl_msg_StateReport> state_writer_;
  dds::Writer<vbrl_msg_MissionRequest> mission_writer_;
  dds::Reader<vbrl_msg_ActionCommand> action_reader_;
  dds::Reader<vbrl_msg_Mission> mission_reader_;
  dds::WaitSet waitset_;
};

}  // namespace vbrl
