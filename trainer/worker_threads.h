// worker_threads.h: independent jobs spread over a few threads that each own a worker (a
// Learner and the robot it answers: a seat). on_workers(workers, n, job) calls job(w, i) once
// for every i in [0, n), w being the worker of the thread that took i: the calling thread is
// worker 0, workers - 1 new threads the others, each taking the next i until none is left.
// Each job must write only its own output (out[i]), so no result depends on which worker ran
// it nor on how many there are. Used by the policy search's replays (policy_search.cpp) and
// the greedy evaluation (spec_evaluation.cpp). Unlike RoundPool (round_pool.h), whose rounds
// are many and short, a call here is one long batch: its threads live for that call only.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace vbrl {

// Every core the machine reports (at least 1, at most 64): the default of the trainer's
// evaluations and searches, whose results do not depend on it.
inline int every_core() {
  const unsigned cores = std::thread::hardware_concurrency();
  return std::clamp(int(cores), 1, 64);
}

// job(w, i) for every i in [0, n) on min(workers, n) threads (see the header comment). The
// first exception a job throws stops the others from taking more and is rethrown here, once
// every thread has stopped.
template <class Job>
void on_workers(int workers, int n, Job&& job) {
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> failure(std::size_t(std::max(workers, 1)));
  auto work = [&](int w) {
    try {
      for (int i = next++; i < n; i = next++) job(w, i);
    } catch (...) {
      failure[std::size_t(w)] = std::current_exception();
      next = n;  // the other threads stop too
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < std::min(workers, n); ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : failure)
    if (e) std::rethrow_exception(e);
}

}  // namespace vbrl
