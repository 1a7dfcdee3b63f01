// test_q_table.cpp: the table and what reads or writes it: equation (3) against hand
// computations (td_update.h), the one greedy rule (greedy.h), learning's random tie-break
// (action_selection.h), the hash.
#include <gtest/gtest.h>

#include <set>

#include "server/action_selection.h"
#include "server/greedy.h"
#include "server/learner.h"
#include "server/q_table.h"
#include "server/td_update.h"

namespace vbrl {

TEST(QTable, UpdateMatchesEquationThreeByHand) {
  QValues v = QValues::Zero(StateLayout::paper().count(), kNumActions);
  v(7, 3) = 0.5;  // max over s' = 7 is 0.5
  v(7, 1) = 0.2;
  v(2, 0) = 0.1;  // Q(s, a) before
  QTable q(v);
  // Q <- (1 - 0.25) 0.1 + 0.25 (0 + 0.8 * 0.5) = 0.075 + 0.1 = 0.175
  const double td = q_update(q, {2, 0, 0.0, 7, false}, 0.25, 0.8);
  EXPECT_DOUBLE_EQ(q.value(2, 0), 0.175);
  EXPECT_DOUBLE_EQ(td, 0.8 * 0.5 - 0.1);
}

TEST(QTable, TerminalTransitionDoesNotBootstrap) {
  QValues v = QValues::Zero(StateLayout::paper().count(), kNumActions);
  v(7, 3) = 0.9;
  QTable q(v);
  // Goal: Q <- (1 - 0.5) 0 + 0.5 (1 + 0) = 0.5, whatever Q(s', .) holds.
  q_update(q, {4, 0, 1.0, 7, true}, 0.5, 0.8);
  EXPECT_DOUBLE_EQ(q.value(4, 0), 0.5);
  // Failure: target 0.
  q_update(q, {4, 0, 0.0, 7, true}, 0.5, 0.8);
  EXPECT_DOUBLE_EQ(q.value(4, 0), 0.25);
}

TEST(Greedy, PicksTheMaximumAndRotatesTiesByState) {
  double row[kNumActions] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  row[5] = 1.0;
  EXPECT_EQ(greedy_action(row, 10), 5);
  row[2] = 1.0;  // ties {2, 5}: ties[(7 s) mod 2]
  EXPECT_EQ(greedy_action(row, 0), 2);
  EXPECT_EQ(greedy_action(row, 1), 5);
  EXPECT_EQ(greedy_action(row, 1, 5), 2);  // excluded
  std::set<int> seen;
  const double zeros[kNumActions] = {};
  for (int s = 0; s < kNumActions; ++s) seen.insert(greedy_action(zeros, s));
  EXPECT_EQ(seen.size(), 9u);  // an untrained row does not always answer the same action
}

TEST(Greedy, TheLearnerAnswersTheRuleQctlShows) {
  QValues v = QValues::Zero(StateLayout::paper().count(), kNumActions);
  for (int s = 0; s < StateLayout::paper().count(); ++s) v(s, s % 3) = v(s, 4 + s % 5) = 0.5;  // two-way ties
  Learner l(LearnerConfig{});
  l.replace_table(v);
  for (int s = 0; s < StateLayout::paper().count(); ++s) {
    StateMsg m;
    m.agent_id = "eval-" + std::to_string(s);
    m.episode = 1;
    m.state = s;
    m.mode = Mode::kEval;
    ASSERT_EQ(l.on_state(m).action, greedy_action(v.row(s).data(), s)) << s;
    ASSERT_EQ(l.greedy(s), greedy_action(v.row(s).data(), s)) << s;
  }
}

TEST(ActionSelection, LearningBreaksTiesAtRandom) {
  QValues v = QValues::Zero(StateLayout::paper().count(), kNumActions);
  v(10, 5) = 1.0;
  const QTable q(v);
  ActionSelection selection(LearnerConfig{});
  AgentRecord learning;
  EXPECT_EQ(selection.choose(q, learning, 10, -1, 0.0).action, 5);
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) seen.insert(selection.choose(q, learning, 0, -1, 0.0).action);
  EXPECT_EQ(seen.size(), 9u);  // exploration: the same untrained row answers every action
}

TEST(QTable, HashSeesEveryBit) {
  QTable a, b;
  EXPECT_EQ(a.hash(), b.hash());
  QValues v = QValues::Zero(StateLayout::paper().count(), kNumActions);
  v(318, 8) = 1e-300;
  b.replace(v);
  EXPECT_NE(a.hash(), b.hash());
}

}  // namespace vbrl
