// server_client.h: the dashboard's side of the control topics (docs/PROTOCOL.md "Control
// requests"): it asks the qserver on the domain for its status, its whole table or one state's
// Q values (reads only: it never saves or loads), under a client id of its own and the control
// QoS, as qctl does, with its replies in a partition of its own ("vbrl-dashboard-<pid>-<random>",
// the partitions the dashboard role may read on a secured domain). Any thread may ask;
// replies are matched to the question by request id, and taken only when the attached server's
// participant wrote them (server_attachment.h): a peer that reads our requests and answers
// first is refused and counted. Used by the dashboard's poller and its HTTP handlers.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/dds.h"
#include "dashboard/refusals.h"
#include "dashboard/sender_lookup.h"
#include "dashboard/server_attachment.h"

namespace vbrl::dashboard {

struct ControlAnswer {
  bool ok = false;
  std::string error;      // why the server refused, when !ok
  std::vector<double> q;  // REQ_POLICY: 9 values; REQ_TABLE: states x 9, row-major
  nlohmann::json json;    // the reply's JSON document (an empty object when it had none)
};

class ServerClient {
 public:
  ServerClient(const dds::Participant& participant, std::string client_id, const ServerAttachment& attachment, Refusals& refusals);

  // Sends the request (kind REQ_STATUS, REQ_POLICY with `state`, or REQ_TABLE), repeats it
  // every 300 ms as qctl does (a reply written before the server matched our reader is lost),
  // and returns the reply, or nullopt when none came within timeout.
  std::optional<ControlAnswer> ask(std::uint8_t kind, int state, std::chrono::milliseconds timeout);

  const std::string& client_id() const { return client_id_; }
  const std::string& reply_partition() const { return reply_partition_; }

 private:
  void take_replies();
  void on_reply(const vbrl_msg_ControlReply& r);

  std::string client_id_;
  std::string reply_partition_;  // where the server writes our replies, and only ours
  const ServerAttachment& attachment_;
  Refusals& refusals_;
  SenderLookup senders_;
  dds::Writer<vbrl_msg_ControlRequest> writer_;
  std::mutex mutex_;
  std::condition_variable answered_;
  std::map<std::uint64_t, std::optional<ControlAnswer>> pending_;  // by request id
  std::uint64_t next_request_id_;
  dds::Reader<vbrl_msg_ControlReply> reader_;  // last: its listener uses the members above
};

}  // namespace vbrl::dashboard
