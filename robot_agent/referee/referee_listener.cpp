// referee_listener.cpp: checks, binding and the queue of referee_listener.h.
#include "robot_agent/referee/referee_listener.h"

#include <spdlog/spdlog.h>

#include <cstring>

namespace vbrl {
namespace {

// True while the reader still matches the writer (it has not left, its lease has not run out).
bool matched(dds_entity_t reader, dds_instance_handle_t writer) {
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, writer);
  if (!ep) return false;
  dds_builtintopic_free_endpoint(ep);
  return true;
}

}  // namespace

RefereeListener::RefereeListener(const dds::Participant& p, RefereeListenerConfig config)
    : config_(std::move(config)), reader_(p, topics::kReferee, topics::referee_qos()) {}

std::optional<RefereeSignal> RefereeListener::next() {
  take();
  if (pending_.empty()) return std::nullopt;
  const RefereeSignal s = pending_.front();
  pending_.pop_front();
  ++counts_.taken;
  return s;
}

void RefereeListener::clear() {
  take();
  pending_.clear();
}

void RefereeListener::take() {
  reader_.take_each_with_info([&](const vbrl_msg_RefereeCall* c, const vbrl_msg_RefereeCall&, const dds_sample_info_t& info) {
    if (c) on_call(*c, info);
  });
}

void RefereeListener::on_call(const vbrl_msg_RefereeCall& c, const dds_sample_info_t& info) {
  if (const auto problem = referee_call_problem(c)) {
    ++counts_.bad;
    if ((counts_.bad & (counts_.bad - 1)) == 0) spdlog::warn("referee: call ignored ({}; {} so far)", *problem, counts_.bad);
    return;
  }
  if (config_.robot != c.robot) {
    ++counts_.other_robot;
    return;
  }
  if (!from_bound(c, info.publication_handle)) {
    ++counts_.foreign;
    if ((counts_.foreign & (counts_.foreign - 1)) == 0) {
      spdlog::warn("referee: a call from '{}' ignored: this robot listens to '{}' ({} ignored so far)", c.referee_id,
                   bound_id_.empty() ? config_.referee_id : bound_id_, counts_.foreign);
    }
    return;
  }
  if (c.call_seq <= last_seq_) {
    ++counts_.repeated;
    return;
  }
  last_seq_ = c.call_seq;
  if (pending_.size() >= kMaxPending) {
    pending_.pop_front();
    ++counts_.overflowed;
  }
  pending_.push_back(RefereeSignal(c.call));
}

// Binds to the first referee heard (of the configured id), and to the next one once the bound
// writer is no longer matched.
bool RefereeListener::from_bound(const vbrl_msg_RefereeCall& c, dds_instance_handle_t writer) {
  if (!config_.referee_id.empty() && config_.referee_id != c.referee_id) return false;
  if (bound_writer_ && *bound_writer_ == writer && bound_id_ == c.referee_id) return true;
  if (bound_writer_ && matched(reader_.get(), *bound_writer_)) return false;  // the bound one is still there
  if (!matched(reader_.get(), writer)) return false;  // its writer left already
  if (bound_writer_) spdlog::info("referee: '{}' is gone; now listening to '{}'", bound_id_, c.referee_id);
  else spdlog::info("referee: listening to '{}' for robot '{}'", c.referee_id, config_.robot);
  bound_writer_ = writer;
  bound_id_ = c.referee_id;
  last_seq_ = 0;
  return true;
}

}  // namespace vbrl
