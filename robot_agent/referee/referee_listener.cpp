// referee_listener.cpp: checks, binding and the queue of referee_listener.h.
#include "robot_agent/referee/referee_listener.h"
#include "common/dds_identity.h"

#include <spdlog/spdlog.h>

#include <cstring>

namespace vbrl {
namespace {

bool power_of_two(std::uint64_t n) { return (n & (n - 1)) == 0; }

}  // namespace

RefereeListener::RefereeListener(const dds::Participant& p, RefereeListenerConfig config)
    : config_(std::move(config)),
      reader_(p, topics::kReferee, topics::referee_qos(), dds::Reader<vbrl_msg_RefereeCall>::OnAvailable{[this] {
                std::lock_guard lock(mutex_);
                take();
              }}) {
  std::lock_guard lock(mutex_);
  senders_.emplace(reader_.get());
  take();
}

std::optional<RefereeSignal> RefereeListener::next() {
  std::lock_guard lock(mutex_);
  take();
  if (pending_.empty()) return std::nullopt;
  const RefereeSignal s = pending_.front();
  pending_.pop_front();
  ++counts_.taken;
  return s;
}

void RefereeListener::clear() {
  std::lock_guard lock(mutex_);
  take();
  pending_.clear();
}

RefereeListener::Counts RefereeListener::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

std::string RefereeListener::referee() const {
  std::lock_guard lock(mutex_);
  return bound_id_;
}

void RefereeListener::take() {
  if (!senders_) return;  // the constructor has not finished: its own take follows
  reader_.take_each_with_info([&](const vbrl_msg_RefereeCall* c, const vbrl_msg_RefereeCall&, const dds_sample_info_t& info) {
    if (c) on_call(*c, info);
  });
}

void RefereeListener::on_call(const vbrl_msg_RefereeCall& c, const dds_sample_info_t& info) {
  if (const auto problem = referee_call_problem(c)) {
    ++counts_.bad;
    if (power_of_two(counts_.bad)) spdlog::warn("referee: call ignored ({}; {} so far)", *problem, counts_.bad);
    return;
  }
  if (config_.robot != c.robot) {
    ++counts_.other_robot;
    return;
  }
  if (!from_bound(c, info.publication_handle)) {
    count_foreign(c);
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

void RefereeListener::count_foreign(const vbrl_msg_RefereeCall& c) {
  ++counts_.foreign;
  if (!power_of_two(counts_.foreign)) return;
  const std::string& listening = bound_id_.empty() ? config_.referee_id : bound_id_;
  spdlog::warn("referee: a call from '{}' ignored: this robot listens to '{}'{} ({} ignored so far)", c.referee_id, listening,
               bound_left_ && config_.referee_id.empty() ? ", which left (name a referee with --referee-id to let it come back)" : "",
               counts_.foreign);
}

// Binds to the first writer heard (under the configured id), pinning its participant. A
// call from any other writer is foreign while the bound one is matched; once it is gone, only
// a named referee is bound again, to the next writer calling under its id.
bool RefereeListener::from_bound(const vbrl_msg_RefereeCall& c, dds_instance_handle_t writer) {
  if (!config_.referee_id.empty() && config_.referee_id != c.referee_id) return false;
  const std::optional<dds::ParticipantKey> participant = senders_->participant(writer);
  if (!participant) return false;  // its writer left already
  if (bound_writer_ && *bound_writer_ == writer) return bound_id_ == c.referee_id && *bound_participant_ == *participant;
  if (bound_writer_ && !bound_left_ && dds::writer_matched(reader_.get(), *bound_writer_)) return false;  // the bound one is still there
  if (bound_writer_ && !bound_left_) {
    bound_left_ = true;
    spdlog::info("referee: '{}' is gone{}", bound_id_, config_.referee_id.empty() ? "; no other is followed (it was not named)" : "");
  }
  if (bound_writer_ && config_.referee_id.empty()) return false;  // an unnamed referee is not replaced
  if (bound_writer_) {
    ++counts_.rebound;
    spdlog::info("referee: '{}' is back (participant {}); listening to it again", c.referee_id, dds::to_string(*participant));
  } else {
    spdlog::info("referee: listening to '{}' (participant {}) for robot '{}'", c.referee_id, dds::to_string(*participant), config_.robot);
  }
  bound_writer_ = writer;
  bound_participant_ = participant;
  bound_left_ = false;
  bound_id_ = c.referee_id;
  last_seq_ = 0;
  return true;
}

}  // namespace vbrl
