// test_q_table.cpp: equation (3) against hand computations, greedy ties, the hash.
#include <gtest/gtest.h>

#include "server/q_table.h"

namespace vbrl {

TEST(QTable, UpdateMatchesEquationThreeByHand) {
  QValues v = QValues::Zero(kNumStates, kNumActions);
  v(7, 3) = 0.5;  // max over s' = 7 is 0.5
  v(7, 1) = 0.2;
  v(2, 0) = 0.1;  // Q(s, a) before
  QTable q(v);
  // Q <- (1 - 0.25) 0.1 + 0.25 (0 + 0.8 * 0.5) = 0.075 + 0.1 = 0.175
  const double td = q.update({2, 0, 0.0, 7, false}, 0.25, 0.8);
  EXPECT_DOUBLE_EQ(q.value(2, 0), 0.175);
  EXPECT_DOUBLE_EQ(td, 0.8 * 0.5 - 0.1);
}

TEST(QTable, TerminalTransitionDoesNotBootstrap) {
  QValues v = QValues::Zero(kNumStates, kNumActions);
  v(7, 3) = 0.9;
  QTable q(v);
  // Goal: Q <- (1 - 0.5) 0 + 0.5 (1 + 0) = 0.5, whatever Q(s', .) holds.
  q.update({4, 0, 1.0, 7, true}, 0.5, 0.8);
  EXPECT_DOUBLE_EQ(q.value(4, 0), 0.5);
  // Failure: target 0.
  q.update({4, 0, 0.0, 7, true}, 0.5, 0.8);
  EXPECT_DOUBLE_EQ(q.value(4, 0), 0.25);
}

TEST(QTable, GreedyPicksTheMaximumAndSpreadsTies) {
  QValues v = QValues::Zero(kNumStates, kNumActions);
  v(10, 5) = 1.0;
  QTable q(v);
  std::mt19937_64 rng(3);
  EXPECT_EQ(q.greedy(10, rng), 5);
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) seen.insert(q.greedy(0, rng));
  EXPECT_EQ(seen.size(), 9u);  // an untrained row does not always answer the same action
}

TEST(QTable, HashSeesEveryBit) {
  QTable a, b;
  EXPECT_EQ(a.hash(), b.hash());
  QValues v = QValues::Zero(kNumStates, kNumActions);
  v(318, 8) = 1e-300;
  b.replace(v);
  EXPECT_NE(a.hash(), b.hash());
}

}  // namespace vbrl
