// agent_channel.h: the DDS side of an agent process (docs/PROTOCOL.md): one participant,
// writers for state reports and mission requests, readers for actions (in this process's own
// reply partition, so it reads its own agents' actions and nothing else) and missions, and a
// waitset on both readers. Every agent link of the process (agent_link.h) sends through it:
// sim_agent's K robots and real_agent's one. Once attached to a server (server_layout.h) it
// passes on only the actions and missions that server's participant wrote; others are
// counted (foreign()) and dropped. Agents dispose their instances when they leave, so the
// server frees their records at once.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "common/dds.h"
#include "common/dds_identity.h"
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
  // From now on only this server's actions and missions are taken. A server's id names its host
  // and store, so when a status of the same id comes from another participant, that is the
  // server restarted on its store, and the channel attaches to it at once. When the server is
  // gone (its status instance has no writer left: its process exited, or its lease expired), the
  // channel attaches to another server in the same state layout once one publishes status;
  // with a pinned server_id, only to one of that id.
  void attach(const dds::ParticipantKey& server, const std::string& server_id, std::uint32_t layout_code, bool pinned);

  // Queued, and sent together at flush().
  void send(const vbrl_msg_StateReport& report) { state_writer_.write_batched(report); }
  void send(const vbrl_msg_MissionRequest& request) { mission_writer_.write_batched(request); }
  void flush();

  // Blocks until an action or a mission arrived, or timeout.
  void wait(std::chrono::milliseconds timeout) { waitset_.wait(timeout); }
  template <typename OnAction, typename OnMission>
  void take(OnAction&& on_action, OnMission&& on_mission) {
    follow_server();
    mission_reader_.take_each_with_info([&](const vbrl_msg_Mission* m, const vbrl_msg_Mission&, const dds_sample_info_t& info) {
      if (m && from_server(mission_senders_, info)) on_mission(*m);
    });
    action_reader_.take_each_with_info([&](const vbrl_msg_ActionCommand* a, const vbrl_msg_ActionCommand&, const dds_sample_info_t& info) {
      if (a && from_server(action_senders_, info)) on_action(*a);
    });
  }

  // The agent is leaving: its report and mission request instances are disposed.
  void leave(const vbrl_msg_StateReport& last_report, const vbrl_msg_MissionRequest& last_request, bool missions);

  std::uint64_t foreign() const { return foreign_; }  // samples from a participant other than the server's
  std::uint64_t reattached() const { return reattached_; }  // servers taken over from a gone one

  const dds::Participant& participant() const { return participant_; }
  const std::string& reply_partition() const { return partition_; }
  int domain() const { return domain_; }

 private:
  bool from_server(dds::WriterIdentities& senders, const dds_sample_info_t& info);
  void follow_server();  // the status topic: the server gone, another one come

  int domain_;
  std::string partition_;  // this process's reply partition: the server answers our reports there
  dds::Participant participant_;
  dds::Writer<vbrl_msg_StateReport> state_writer_;
  dds::Writer<vbrl_msg_MissionRequest> mission_writer_;
  dds::Reader<vbrl_msg_ActionCommand> action_reader_;
  dds::Reader<vbrl_msg_Mission> mission_reader_;
  dds::WaitSet waitset_;
  dds::WriterIdentities action_senders_{action_reader_.get()};
  dds::WriterIdentities mission_senders_{mission_reader_.get()};
  std::optional<dds::ParticipantKey> server_;  // unset: not attached, nothing is taken
  std::string server_id_;
  std::uint32_t layout_code_ = 0;
  bool pinned_ = false;
  bool server_gone_ = false;
  std::optional<std::pair<dds::ParticipantKey, std::string>> successor_;  // a server heard since, in our layout
  dds::Reader<vbrl_msg_ServerStatus> status_reader_;
  dds::WriterIdentities status_senders_{status_reader_.get()};
  std::uint64_t foreign_ = 0, reattached_ = 0;
};

}  // namespace vbrl
