// control_budget.cpp: token buckets per participant and in total (control_budget.h).
#include "server/control_budget.h"

#include <algorithm>
#include <stdexcept>

namespace vbrl {

ControlBudget::ControlBudget(const ControlBudgetConfig& config) : config_(config) {
  if (config_.per_participant_per_s <= 0 || config_.total_per_s <= 0 || config_.per_participant_burst < 1 ||
      config_.total_burst < 1 || config_.max_participants < 1) {
    throw std::invalid_argument("control budget: rates must be > 0, bursts >= 1 and max_participants >= 1");
  }
  total_.tokens = config_.total_burst;
  total_.refilled = Clock::now();
}

void ControlBudget::refill(Bucket& b, double per_s, double burst, Clock::time_point now) {
  const double elapsed_s = std::chrono::duration<double>(now - b.refilled).count();
  if (elapsed_s > 0) b.tokens = std::min(burst, b.tokens + elapsed_s * per_s);
  b.refilled = std::max(b.refilled, now);
}

bool ControlBudget::drop_a_full_bucket(Clock::time_point now) {
  for (auto it = buckets_.begin(); it != buckets_.end(); ++it) {
    refill(it->second, config_.per_participant_per_s, config_.per_participant_burst, now);
    if (it->second.tokens >= config_.per_participant_burst) {
      buckets_.erase(it);
      return true;
    }
  }
  return false;
}

// A participant not seen (or whose bucket was dropped full) starts with a full bucket.
ControlBudget::Bucket* ControlBudget::bucket_of(const dds::ParticipantKey& sender, Clock::time_point now) {
  if (const auto it = buckets_.find(sender); it != buckets_.end()) {
    refill(it->second, config_.per_participant_per_s, config_.per_participant_burst, now);
    return &it->second;
  }
  if (buckets_.size() >= std::size_t(config_.max_participants) && !drop_a_full_bucket(now)) return nullptr;
  return &(buckets_[sender] = Bucket{config_.per_participant_burst, now});
}

bool ControlBudget::admit(const dds::ParticipantKey& sender, Clock::time_point now) {
  Bucket* own = bucket_of(sender, now);
  refill(total_, config_.total_per_s, config_.total_burst, now);
  if (!own || own->tokens < 1 || total_.tokens < 1) {
    ++refused_;
    return false;
  }
  own->tokens -= 1;
  total_.tokens -= 1;
  return true;
}

}  // namespace vbrl
