// test_sim_robot.cpp: an action repeats its primitive until the state changes, with a cap; a
// snapshot resumes an episode exactly, vision noise included.
#include <gtest/gtest.h>

#include <vector>

#include "robot_agent/sim/sim_robot.h"
#include "tests/sim_starts.h"

namespace vbrl {

TEST(SimRobot, ActionRepeatsUntilTheStateChanges) {
  SimRobot robot(SimRobotConfig{});
  const StartConfig s = at(100, 100, 90, 100, 140);
  const int first = robot.begin_episode(s, 1);
  const ActionResult r = robot.execute(*parse_action_label("FB"));  // spin right
  EXPECT_NE(r.state, first);
  EXPECT_GE(r.primitives, 1u);
  EXPECT_FALSE(r.capped);
  EXPECT_EQ(robot.world().primitives(), int(r.primitives));
}

TEST(SimRobot, StopStopHitsTheCapAndReportsTheSameState) {
  SimRobotConfig cfg;
  cfg.repeat_cap = 30;
  SimRobot robot(cfg);
  const StartConfig s = at(100, 100, 90, 100, 140);
  const int first = robot.begin_episode(s, 1);
  const ActionResult r = robot.execute(*parse_action_label("SS"));
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.primitives, 30u);
  EXPECT_EQ(r.state, first);
  EXPECT_FALSE(r.terminated || r.truncated);
}

TEST(SimRobot, DrivingTheBallInScoresWithRewardOne) {
  SimRobot robot(SimRobotConfig{});
  const StartConfig s = at(100, 155, 90, 100, 178);
  robot.begin_episode(s, 1);
  ActionResult r;
  for (int i = 0; i < 100 && !r.terminated; ++i) r = robot.execute(*parse_action_label("FF"));
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.outcome, Outcome::kGoal);
  EXPECT_EQ(r.reward, 1.0);
}

TEST(SimRobot, RenderModeCountsNoMisdetectionsOnAPlainScene) {
  SimRobotConfig cfg;
  cfg.vision = VisionMode::kRender;
  SimRobot robot(cfg);
  const StartConfig s = at(100, 120, 90, 100, 150);
  robot.begin_episode(s, 1);
  for (int i = 0; i < 5; ++i) robot.execute(*parse_action_label("FS"));
  EXPECT_GT(robot.stats().frames, 5u);
  EXPECT_LE(double(robot.stats().misdetected) / double(robot.stats().frames), 0.05);
}

// Plays `actions` from where the robot is; returns every result's state, primitives and outcome.
std::vector<int> play(SimRobot& robot, const std::vector<const char*>& actions) {
  std::vector<int> out;
  for (const char* a : actions) {
    const ActionResult r = robot.execute(*parse_action_label(a));
    out.insert(out.end(), {r.state, int(r.primitives), int(r.outcome)});
  }
  return out;
}

TEST(SimRobot, ASnapshotResumesTheEpisodeExactlyInAnotherRobot) {
  SimRobotConfig cfg;
  cfg.noise = 0.3;  // the noise stream is part of the snapshot
  const std::vector<const char*> before{"FB", "FF", "FS", "FF"}, after{"BF", "FF", "FF", "SF", "FF", "BB"};
  SimRobot a(cfg), b(cfg);
  a.begin_episode(at(60, 90, 45, 100, 130), 7);
  play(a, before);
  const SimRobot::Snapshot snap = a.snapshot();
  const std::vector<int> first = play(a, after);
  b.begin_episode(at(150, 40, 180, 30, 30), 99);  // another episode, elsewhere
  play(b, {"FF", "BF"});
  b.restore(snap);
  EXPECT_EQ(play(b, after), first);
  EXPECT_EQ(b.world().primitives(), a.world().primitives());
  EXPECT_EQ(b.world().ball_x(), a.world().ball_x());
}

}  // namespace vbrl
