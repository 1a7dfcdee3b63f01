// event_hub.h: the newest snapshot for every server-sent-events stream of the dashboard. The
// ticker publishes one snapshot at most every SSE period (4 a second by default); each stream
// waits for a snapshot newer than the one it sent last, so a slow browser skips snapshots
// instead of queueing them, and 256 agents cost one JSON document per tick whoever watches.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>

namespace vbrl::dashboard {

class EventHub {
 public:
  void publish(std::string snapshot) {
    {
      std::lock_guard lock(mutex_);
      latest_ = std::move(snapshot);
      ++version_;
    }
    changed_.notify_all();
  }
  // Waits up to timeout for a snapshot newer than `seen`; true with it in `out` (and `seen`
  // moved on), false on timeout or once closed.
  bool wait_next(std::uint64_t& seen, std::string& out, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!changed_.wait_for(lock, timeout, [&] { return closed_ || version_ != seen; }) || closed_) return false;
    seen = version_;
    out = latest_;
    return true;
  }
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }
  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::string latest_;
  std::uint64_t version_ = 0;
  bool closed_ = false;
};

}  // namespace vbrl::dashboard
