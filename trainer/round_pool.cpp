// round_pool.cpp: the round ticket (round number, job count, next job) and the done count.
#include "trainer/round_pool.h"

#include <stdexcept>
#include <string>

namespace vbrl {
namespace {
constexpr int kSpins = 20000;  // polls of the ticket before a helper sleeps (tens of microseconds)
constexpr std::uint64_t kField = (std::uint64_t(1) << 20) - 1;
std::uint64_t jobs_of(std::uint64_t ticket) { return (ticket >> 20) & kField; }
std::uint64_t next_of(std::uint64_t ticket) { return ticket & kField; }
}  // namespace

RoundPool::RoundPool(int threads) {
  if (threads < 1) throw std::invalid_argument("RoundPool: threads must be at least 1, got " + std::to_string(threads));
  for (int t = 1; t < threads; ++t) helpers_.emplace_back([this] { help(); });
}

RoundPool::~RoundPool() {
  stop_.store(true);
  ticket_.fetch_add(std::uint64_t(1) << 40);  // wakes the sleepers; n 0: nothing to claim
  ticket_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void RoundPool::run(int n, const std::function<void(int)>& job) {
  if (n < 0 || n > kMaxJobs) throw std::invalid_argument("RoundPool::run: job count " + std::to_string(n) + " out of range");
  if (helpers_.empty() || n <= 1) {
    for (int i = 0; i < n; ++i) job(i);
    return;
  }
  job_ = &job;
  done_.store(0);
  const std::uint64_t round = (ticket_.load() >> 40) + 1;
  ticket_.store(round << 40 | std::uint64_t(n) << 20);
  ticket_.notify_all();
  while (claim_and_run()) {
  }
  for (int spin = 0;; ++spin) {  // the jobs helpers claimed and still run
    const int done = done_.load();
    if (done == n) break;
    if (spin >= kSpins) done_.wait(done);
  }
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

bool RoundPool::claim_and_run() {
  std::uint64_t t = ticket_.load();
  while (next_of(t) < jobs_of(t)) {
    if (!ticket_.compare_exchange_weak(t, t + 1)) continue;  // t reloaded: another thread claimed first
    try {
      (*job_)(int(next_of(t)));
    } catch (...) {
      const std::lock_guard lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
    if (done_.fetch_add(1) + 1 == int(jobs_of(t))) done_.notify_one();
    return true;
  }
  return false;
}

void RoundPool::help() {
  while (!stop_.load()) {
    if (claim_and_run()) continue;
    const std::uint64_t seen = ticket_.load();
    if (next_of(seen) < jobs_of(seen)) continue;  // a new round came in between
    int spin = 0;
    while (ticket_.load() == seen && spin < kSpins) ++spin;
    if (spin == kSpins) ticket_.wait(seen);
  }
}

}  // namespace vbrl
