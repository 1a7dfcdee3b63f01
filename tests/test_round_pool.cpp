// test_round_pool.cpp: RoundPool (trainer/round_pool.h) runs every job of a round exactly once,
// on any thread count, round after round, and hands a job's exception to the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "trainer/round_pool.h"

namespace vbrl {
namespace {

TEST(RoundPool, EveryJobRunsOncePerRound) {
  for (int threads : {1, 2, 4}) {
    RoundPool pool(threads);
    std::vector<std::atomic<int>> runs(37);
    for (int round = 0; round < 500; ++round) {
      const int n = round % 38;  // 0 .. 37 jobs, 0 and 1 included
      pool.run(n, [&](int i) { runs[std::size_t(i)].fetch_add(1); });
    }
    for (int i = 0; i < 37; ++i) {
      int expected = 0;
      for (int round = 0; round < 500; ++round) expected += i < round % 38;
      EXPECT_EQ(runs[std::size_t(i)].load(), expected) << "job " << i << " with " << threads << " threads";
    }
  }
}

TEST(RoundPool, AJobsExceptionReachesTheCallerAfterTheRound) {
  RoundPool pool(2);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.run(8, [&](int i) {
    ran.fetch_add(1);
    if (i == 5) throw std::runtime_error("job 5 failed");
  }), std::runtime_error);
  EXPECT_EQ(ran.load(), 8);
  pool.run(3, [&](int) { ran.fetch_add(1); });  // the pool still works
  EXPECT_EQ(ran.load(), 11);
}

TEST(RoundPool, RejectsNoThreads) { EXPECT_THROW(RoundPool(0), std::invalid_argument); }

}  // namespace
}  // namespace vbrl
