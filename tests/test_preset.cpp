// test_preset.cpp: the named learning configurations (server/preset.h) and that a preset
// leaves alone what the command line gave.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "server/preset.h"

namespace vbrl {

TEST(Preset, PaperIsTheOneStepQLearningOf1994) {
  LearnerConfig c;
  EXPECT_EQ(apply_preset("paper", c, [](const char*) { return false; }), "paper");
  EXPECT_EQ(c.lambda, 0.0);
  EXPECT_FALSE(c.sarsa);
  EXPECT_EQ(c.alpha_visits, 0.0);
  EXPECT_EQ(c.gamma, 0.8);
}

TEST(Preset, BeyondIsWatkinsQLambdaOnThePaperStates) {
  LearnerConfig c;
  EXPECT_EQ(apply_preset("beyond", c, [](const char*) { return false; }), "paper");
  EXPECT_EQ(c.lambda, 0.8);
  EXPECT_FALSE(c.sarsa);
  EXPECT_EQ(c.gamma, 0.8);
  EXPECT_TRUE(c.chatter_rule);
  EXPECT_EQ(c.loop_decay, 0.9);
}

TEST(Preset, RichIsSarsaLambdaOnDeadReckonedBearingsAndWalls) {
  LearnerConfig c;
  EXPECT_EQ(apply_preset("rich", c, [](const char*) { return false; }), "bearing=6,walls=1");
  EXPECT_TRUE(c.sarsa);
  EXPECT_EQ(c.lambda, 0.95);
  EXPECT_EQ(c.gamma, 0.95);
  EXPECT_EQ(c.alpha_visits, 100.0);  // beyond's rules otherwise
  EXPECT_EQ(c.loop_decay, 0.98);     // but a slower loop rule
}

TEST(Preset, OptionsGivenOnTheCommandLineAreLeftAlone) {
  LearnerConfig c;
  c.gamma = 0.7;
  c.lambda = 0.3;
  c.sarsa = false;
  const std::set<std::string> given = {"--gamma", "--lambda", "--sarsa"};
  apply_preset("rich", c, [&](const char* o) { return given.count(o) > 0; });
  EXPECT_EQ(c.gamma, 0.7);
  EXPECT_EQ(c.lambda, 0.3);
  EXPECT_FALSE(c.sarsa);
}

}  // namespace vbrl
