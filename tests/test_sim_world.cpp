// test_sim_world.cpp: PWS kinematics, ball contact and friction, end rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/field.h"
#include "robot_agent/sim/sim_world.h"
#include "tests/sim_starts.h"

namespace vbrl {

constexpr WheelCommand kFF{MotorCommand::kForward, MotorCommand::kForward};
constexpr WheelCommand kFB{MotorCommand::kForward, MotorCommand::kBack};
constexpr WheelCommand kSS{MotorCommand::kStop, MotorCommand::kStop};

TEST(SimWorld, ForwardMovesOneUnitPerPrimitive) {
  SimWorld w;
  w.reset(at(50, 50, 90, 150, 20));
  for (int i = 0; i < 30; ++i) w.step(kFF);
  EXPECT_NEAR(w.robot().x, 50.0, 1e-9);
  EXPECT_NEAR(w.robot().y, 80.0, 1e-9);  // 30 field units / s for 1 s
}

TEST(SimWorld, SpinInPlaceTurnsClockwiseAtAnEighthRadianPerPrimitive) {
  SimWorld w;
  w.reset(at(50, 50, 90, 150, 20));
  w.step(kFB);  // left forward, right back: turns right
  EXPECT_NEAR(w.robot().heading_deg, 90.0 - 0.125 * 180.0 / M_PI, 1e-9);  // 3.75 rad/s x 1/30 s
  EXPECT_NEAR(w.robot().x, 50.0, 1e-9);
  EXPECT_NEAR(w.robot().y, 50.0, 1e-9);
}

TEST(SimWorld, PushedBallRunsAheadAndFrictionStopsIt) {
  SimWorld w;
  w.reset(at(100, 50, 90, 100, 64));  // ball 1 unit in front of the bumper (y = 60 + 3)
  for (int i = 0; i < 5; ++i) w.step(kFF);
  const double after_push = w.ball_y();
  EXPECT_GT(after_push, 64.0);
  for (int i = 0; i < 300; ++i) w.step(kSS);
  const double rest = w.ball_y();
  for (int i = 0; i < 30; ++i) w.step(kSS);
  EXPECT_NEAR(w.ball_y(), rest, 1e-3);  // at rest after 10 s of friction
  EXPECT_GT(rest, after_push + 10.0);   // and it rolled well ahead of the robot
  EXPECT_NEAR(w.ball_x(), 100.0, 1e-9);
}

TEST(SimWorld, BallIntoTheMouthIsAGoal) {
  SimWorld w;
  w.reset(at(100, 160, 90, 100, 180));
  Outcome o = Outcome::kRunning;
  for (int i = 0; i < 200 && o == Outcome::kRunning; ++i) o = w.step(kFF);
  EXPECT_EQ(o, Outcome::kGoal);
}

TEST(SimWorld, BallOverTheLineBesideThePostsIsOut) {
  SimWorld w;
  w.reset(at(40, 160, 90, 40, 180));
  Outcome o = Outcome::kRunning;
  for (int i = 0; i < 200 && o == Outcome::kRunning; ++i) o = w.step(kFF);
  EXPECT_EQ(o, Outcome::kBallOut);
}

TEST(SimWorld, RobotLeavingTheFieldEndsTheEpisode) {
  SimWorld w;
  w.reset(at(100, 20, 270, 100, 100));
  Outcome o = Outcome::kRunning;
  for (int i = 0; i < 100 && o == Outcome::kRunning; ++i) o = w.step(kFF);
  EXPECT_EQ(o, Outcome::kRobotOut);
}

TEST(SimWorld, SixtySecondsTruncate) {
  SimWorld w;
  w.reset(at(100, 100, 90, 20, 20));
  Outcome o = Outcome::kRunning;
  int n = 0;
  while (o == Outcome::kRunning) {
    o = w.step(kSS);
    ++n;
  }
  EXPECT_EQ(o, Outcome::kTruncated);
  EXPECT_EQ(n, field::kEpisodePrimitiveLimit);
}

// Left wheel forward, right stopped: v = 15, omega = -30 / 16 rad/s (clockwise), an arc of
// radius 8 (half the track) about the stopped right wheel, at (58, 50) for a robot at
// (50, 50) facing +y. The centre starts at angle pi about it and turns by omega t:
// x = 58 + 8 cos(pi + omega t) = 58 - 8 cos(omega t), y = 50 - 8 sin(omega t).
TEST(SimWorld, OneWheelDrivesTheExactArcAboutTheOther) {
  constexpr WheelCommand kFS{MotorCommand::kForward, MotorCommand::kStop};
  SimWorld w;
  w.reset(at(50, 50, 90, 150, 20));
  for (int i = 0; i < 20; ++i) w.step(kFS);  // 2/3 s: 1.25 rad
  const double turned = -30.0 / 16.0 * 20.0 / 30.0;
  EXPECT_NEAR(w.robot().x, 58.0 - 8.0 * std::cos(turned), 1e-9);
  EXPECT_NEAR(w.robot().y, 50.0 - 8.0 * std::sin(turned), 1e-9);
  EXPECT_NEAR(w.robot().heading_deg, 90.0 + turned * 180.0 / M_PI, 1e-9);
}

// The heading's cos and sin are carried by rotation, not taken from the heading: over a
// whole episode of spinning (7200 substeps, about 143 turns) they stay on the heading, and
// the heading in [0, 360).
TEST(SimWorld, TheCarriedHeadingPairStaysOnTheHeading) {
  SimWorld w;
  w.reset(at(100, 100, 10, 20, 20));
  double worst = 0.0;
  while (w.step(kFB) == Outcome::kRunning) {
    const HeadingTrig exact = HeadingTrig::of_degrees(w.robot().heading_deg);
    worst = std::max({worst, std::abs(w.robot_trig().cos - exact.cos), std::abs(w.robot_trig().sin - exact.sin)});
    ASSERT_GE(w.robot().heading_deg, 0.0);
    ASSERT_LT(w.robot().heading_deg, 360.0);
  }
  EXPECT_EQ(w.primitives(), field::kEpisodePrimitiveLimit);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace vbrl
