// server_client.cpp: control requests out, replies matched to them by request id.
#include "dashboard/server_client.h"

#include <spdlog/spdlog.h>

#include <cstring>
#include <random>

#include <unistd.h>

#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl::dashboard {

using namespace std::chrono_literals;

ServerClient::ServerClient(const dds::Participant& participant, std::string client_id, const ServerAttachment& attachment,
                           Refusals& refusals)
    : client_id_(std::move(client_id)),
      reply_partition_("vbrl-dashboard-" + std::to_string(::getpid()) + "-" + std::to_string(std::random_device{}())),
      attachment_(attachment),
      refusals_(refusals),
      writer_(participant, topics::kControlRequest, topics::control_qos()),
      next_request_id_(std::random_device{}() | 1),
      reader_(participant, topics::kControlReply, topics::control_qos(),
              dds::Reader<vbrl_msg_ControlReply>::OnAvailable{[this] { take_replies(); }}, reply_partition_) {}

// On the listener thread: only the attached server's replies.
void ServerClient::take_replies() {
  try {
    reader_.take_each_with_info([&](const vbrl_msg_ControlReply* r, const vbrl_msg_ControlReply&, const dds_sample_info_t& info) {
      if (!r) return;
      if (!attachment_.is_server(senders_.of(reader_.get(), info))) {
        if (attachment_.attached()) ++refusals_.reply_foreign;  // before, no reply can be checked: dropped, asked again
        return;
      }
      on_reply(*r);
    });
  } catch (const dds::DdsError& e) {  // never thrown into Cyclone
    spdlog::warn("dashboard: reading vbrl/control_reply failed: {}", e.what());
  }
}

void ServerClient::on_reply(const vbrl_msg_ControlReply& r) {
  if (client_id_ != from_wire(r.client_id)) return;  // another client's
  std::lock_guard lock(mutex_);
  const auto it = pending_.find(r.request_id);
  if (it == pending_.end() || it->second) return;  // not asked, or answered already
  ControlAnswer a;
  a.ok = r.ok;
  a.error = from_wire(r.error);
  a.q.assign(r.q._buffer, r.q._buffer + r.q._length);
  a.json = nlohmann::json::parse(r.json ? r.json : "{}", nullptr, false);
  if (a.json.is_discarded()) a.json = nlohmann::json::object();
  it->second = std::move(a);
  answered_.notify_all();
}

std::optional<ControlAnswer> ServerClient::ask(std::uint8_t kind, int state, std::chrono::milliseconds timeout) {
  vbrl_msg_ControlRequest req{};
  to_wire(req.client_id, client_id_);
  req.kind = kind;
  req.state = state;
  to_wire(req.reply_partition, reply_partition_);
  std::unique_lock lock(mutex_);
  req.request_id = next_request_id_++;
  pending_[req.request_id];
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::optional<ControlAnswer> answer;
  while (std::chrono::steady_clock::now() < deadline) {
    writer_.write(req);
    const auto until = std::min(deadline, std::chrono::steady_clock::now() + 300ms);
    if (answered_.wait_until(lock, until, [&] { return pending_[req.request_id].has_value(); })) break;
  }
  answer = std::move(pending_[req.request_id]);
  pending_.erase(req.request_id);
  return answer;
}

}  // namespace vbrl::dashboard
