// test_start_sampler.cpp: the start distribution of docs/EVALUATION.md at d = 0 and d = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "common/field.h"
#include "common/start_sampler.h"

namespace vbrl {

bool within_margin(double x, double y) { return x >= 15 && x <= 185 && y >= 15 && y <= 185; }

TEST(StartSampler, EasiestMissionIsBallBeforeGoalRobotBehindFacingIt) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 500; ++i) {
    const StartConfig s = sample_start(0.0, rng);
    EXPECT_NEAR(std::hypot(s.ball_x - 100.0, s.ball_y - 200.0), 20.0, 1e-9);
    EXPECT_LE(std::abs(std::atan2(s.ball_x - 100.0, 200.0 - s.ball_y)) * 180 / M_PI, 5.0 + 1e-9);
    const double robot_ball = std::hypot(s.robot.x - s.ball_x, s.robot.y - s.ball_y);
    EXPECT_GE(robot_ball, 20.0 - 1e-9);
    EXPECT_LE(robot_ball, 25.0 + 1e-9);
    EXPECT_LT(s.robot.y, s.ball_y);  // behind the ball, away from the goal
    const double to_ball = std::atan2(s.ball_y - s.robot.y, s.ball_x - s.robot.x) * 180 / M_PI;
    EXPECT_LE(std::abs(std::remainder(s.robot.heading_deg - to_ball, 360.0)), 10.0 + 1e-9);
    EXPECT_TRUE(within_margin(s.robot.x, s.robot.y));
  }
}

TEST(StartSampler, AnywhereKeepsMarginsAndSeparation) {
  std::mt19937_64 rng(6);
  double min_heading = 360, max_heading = 0;
  for (int i = 0; i < 2000; ++i) {
    const StartConfig s = sample_start(1.0, rng);
    EXPECT_TRUE(within_margin(s.robot.x, s.robot.y));
    EXPECT_TRUE(within_margin(s.ball_x, s.ball_y));
    EXPECT_GE(std::hypot(s.robot.x - s.ball_x, s.robot.y - s.ball_y), 20.0);
    min_heading = std::min(min_heading, s.robot.heading_deg);
    max_heading = std::max(max_heading, s.robot.heading_deg);
  }
  EXPECT_LT(min_heading, 5.0);
  EXPECT_GT(max_heading, 355.0);
}

TEST(StartSampler, SameSeedSameStarts) {
  std::mt19937_64 a(11), b(11);
  for (int i = 0; i < 100; ++i) {
    const StartConfig x = sample_start(0.3, a), y = sample_start(0.3, b);
    EXPECT_EQ(x.robot.x, y.robot.x);
    EXPECT_EQ(x.ball_y, y.ball_y);
  }
}

}  // namespace vbrl
