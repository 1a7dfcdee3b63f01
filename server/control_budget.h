// control_budget.h: how many control requests the server answers, per participant and in
// total. Every request costs the server a reply (a whole table is 23 KB) and, for status,
// policy and table, the learner's mutex; so each participant has a token bucket of its own
// (per_participant_per_s, up to per_participant_burst) and all share one more (total_per_s, up
// to total_burst). A request finding either empty is refused unanswered and counted: a flood
// costs its sender its own answers, not the learner its time nor the server its memory. At
// most max_participants buckets are kept (full ones are dropped first; a new participant is
// refused while every kept one is in use). Pure bookkeeping, no DDS; not thread-safe (the
// control listener's thread only).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>

#include "common/dds_identity.h"

namespace vbrl {

struct ControlBudgetConfig {
  double per_participant_per_s = 20.0;  // requests a participant may send per second, sustained
  double per_participant_burst = 40.0;  // ... and at once (qctl sends one, resent every 300 ms)
  double total_per_s = 200.0;           // all participants together
  double total_burst = 400.0;
  int max_participants = 1024;          // buckets kept
};

class ControlBudget {
 public:
  using Clock = std::chrono::steady_clock;
  explicit ControlBudget(const ControlBudgetConfig& config = {});

  // Takes a token of the sender's and one of the total; false (counted) when either is empty.
  bool admit(const dds::ParticipantKey& sender, Clock::time_point now);
  std::uint64_t refused() const { return refused_; }
  std::size_t participants() const { return buckets_.size(); }

 private:
  struct Bucket {
    double tokens = 0;
    Clock::time_point refilled;
  };
  static void refill(Bucket& b, double per_s, double burst, Clock::time_point now);
  Bucket* bucket_of(const dds::ParticipantKey& sender, Clock::time_point now);
  bool drop_a_full_bucket(Clock::time_point now);

  ControlBudgetConfig config_;
  Bucket total_;
  std::map<dds::ParticipantKey, Bucket> buckets_;
  std::uint64_t refused_ = 0;
};

}  // namespace vbrl
