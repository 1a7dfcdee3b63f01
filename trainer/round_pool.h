// round_pool.h: one round of independent jobs spread over threads. run(n, job) calls job(i)
// once for every i in [0, n), on the calling thread and on threads - 1 helper threads, each
// claiming the next i until none is left, and returns when all are done. In-process learning
// (in_process_learning.h) runs its robots' actions of one turn this way: each robot's
// simulation reads and writes only that robot, so which thread runs it changes no result,
// and the learner answers the reports afterwards in the same order as with one thread.
//
// The caller takes jobs too and waits only for jobs a helper has claimed, never for a helper
// to wake: on a busy machine a helper that is not running simply takes no part in the round.
// A round is one 64-bit ticket (round number, job count, next job) that threads claim jobs
// from by compare-and-swap; helpers poll it a short while, then sleep on it (std::atomic
// wait). An exception thrown by a job is rethrown by run() once every job has returned.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vbrl {

class RoundPool {
 public:
  static constexpr int kMaxJobs = (1 << 20) - 1;  // per round

  explicit RoundPool(int threads);  // threads >= 1: the caller and threads - 1 helpers
  ~RoundPool();
  RoundPool(const RoundPool&) = delete;
  RoundPool& operator=(const RoundPool&) = delete;

  void run(int n, const std::function<void(int)>& job);  // 0 <= n <= kMaxJobs
  int threads() const { return int(helpers_.size()) + 1; }

 private:
  bool claim_and_run();  // one job of the current round, if one is left: true if it ran one
  void help();           // a helper's life: claim jobs, wait for the next round

  std::vector<std::thread> helpers_;
  // round << 40 | n << 20 | next; the round number 0 with n 0 until the first round.
  std::atomic<std::uint64_t> ticket_{0};
  std::atomic<int> done_{0};  // jobs of the current round finished
  std::atomic<bool> stop_{false};
  const std::function<void(int)>* job_ = nullptr;  // written before the round's ticket
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace vbrl
