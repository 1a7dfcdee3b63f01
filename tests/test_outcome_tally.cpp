// test_outcome_tally.cpp: every ended episode counted once by how it ended, the agent's cuts
// apart from the other truncations, and the success rate the summaries print.
#include <gtest/gtest.h>

#include "robot_agent/link/outcome_tally.h"

namespace vbrl {
namespace {

TEST(OutcomeTally, EachEndingIsCountedOnceByItsKind) {
  OutcomeTally t;
  t.add(Outcome::kGoal);
  t.add(Outcome::kGoal);
  t.add(Outcome::kBallOut);
  t.add(Outcome::kRobotOut);
  t.add(Outcome::kTruncated);
  EXPECT_EQ(t.episodes, 5);
  EXPECT_EQ(t.goals, 2);
  EXPECT_EQ(t.ball_out, 1);
  EXPECT_EQ(t.robot_out, 1);
  EXPECT_EQ(t.truncated, 1);
  EXPECT_EQ(t.cut, 0);
  EXPECT_DOUBLE_EQ(t.success_rate(), 0.4);
}

TEST(OutcomeTally, ACutIsATruncationTheAgentMadeApartFromTimeUp) {
  OutcomeTally t;
  t.add(Outcome::kTruncated);  // the referee's "time up"
  t.add_cut();
  t.add_cut();
  EXPECT_EQ(t.episodes, 3);
  EXPECT_EQ(t.truncated, 3);
  EXPECT_EQ(t.cut, 2);
  EXPECT_EQ(t.time_up(), 1);
  EXPECT_EQ(t.episodes, t.goals + t.ball_out + t.robot_out + t.truncated);
}

TEST(OutcomeTally, NoEpisodeYetIsASuccessRateOfZero) {
  EXPECT_EQ(OutcomeTally{}.success_rate(), 0.0);
}

TEST(OutcomeTally, TheSummaryFieldsCarryTheCounts) {
  OutcomeTally t;
  t.add(Outcome::kGoal);
  t.add(Outcome::kBallOut);
  t.add(Outcome::kRobotOut);
  t.add(Outcome::kRobotOut);
  const nlohmann::json j = t.to_json();
  EXPECT_EQ(j.at("episodes"), 4);
  EXPECT_EQ(j.at("goals"), 1);
  EXPECT_EQ(j.at("ball_out"), 1);
  EXPECT_EQ(j.at("robot_out"), 2);
  EXPECT_EQ(j.size(), 4u);
}

}  // namespace
}  // namespace vbrl
