// test_preset.cpp: the named learning configurations (server/preset.h), that an unknown name
// is an error, and that the command line changes only the options it gives
// (server/config_overrides.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/config_overrides.h"
#include "server/preset.h"

namespace vbrl {

TEST(Preset, PaperIsTheOneStepQLearningOf1994) {
  const LearnerConfig c = preset_config("paper");
  EXPECT_EQ(c.lambda, 0.0);
  EXPECT_FALSE(c.sarsa);
  EXPECT_EQ(c.alpha_visits, 0.0);
  EXPECT_EQ(c.gamma, 0.8);
  EXPECT_EQ(c.states, StateLayout::paper());
  EXPECT_EQ(to_json(c), to_json(LearnerConfig{}));  // the paper's protocol is the defaults
}

TEST(Preset, BeyondIsWatkinsQLambdaOnThePaperStates) {
  const LearnerConfig c = preset_config("beyond");
  EXPECT_EQ(c.lambda, 0.8);
  EXPECT_FALSE(c.sarsa);
  EXPECT_EQ(c.gamma, 0.8);
  EXPECT_EQ(c.alpha_visits, 100.0);
  EXPECT_EQ(c.alpha_floor, 0.005);
  EXPECT_EQ(c.replay, 0.25);
  EXPECT_TRUE(c.chatter_rule);
  EXPECT_EQ(c.loop_decay, 0.9);
  EXPECT_EQ(c.states, StateLayout::paper());
}

TEST(Preset, RichIsSarsaLambdaOnDeadReckonedBearingsAndWalls) {
  const LearnerConfig c = preset_config("rich");
  EXPECT_TRUE(c.sarsa);
  EXPECT_EQ(c.lambda, 0.95);
  EXPECT_EQ(c.gamma, 0.95);
  EXPECT_EQ(c.alpha_visits, 100.0);  // beyond's rules otherwise
  EXPECT_EQ(c.loop_decay, 0.98);     // but a slower loop rule
  EXPECT_EQ(c.states, StateLayout::parse("bearing=6,walls=1"));
}

TEST(Preset, RichOptimisticIsRichFromOptimisticInitialValues) {
  LearnerConfig c = preset_config("rich-optimistic");
  EXPECT_EQ(c.initial_q, 0.3);
  EXPECT_EQ(to_json(c)["initial_q"], 0.3);
  EXPECT_FALSE(to_json(preset_config("rich")).contains("initial_q"));  // the other presets' documents are unchanged
  c.initial_q = 0.0;
  EXPECT_EQ(to_json(c), to_json(preset_config("rich")));  // rich otherwise
}

TEST(Preset, RichFarIsRichOptimisticWithALongerHorizon) {
  LearnerConfig c = preset_config("rich-far");
  EXPECT_EQ(c.gamma, 0.97);
  c.gamma = 0.95;
  EXPECT_EQ(to_json(c), to_json(preset_config("rich-optimistic")));  // rich-optimistic otherwise
}

TEST(Preset, Rich319IsRichOnThePapersStates) {
  LearnerConfig c = preset_config("rich-319");
  EXPECT_EQ(c.states, StateLayout::paper());
  EXPECT_EQ(c.states.count(), 319);
  c.states = StateLayout::parse("bearing=6,walls=1");
  EXPECT_EQ(to_json(c), to_json(preset_config("rich")));  // rich otherwise
}

TEST(Preset, RichFarGateIsRichFarWithTheGatedMemory) {
  LearnerConfig c = preset_config("rich-far-gate");
  EXPECT_EQ(c.states.gate, 2);
  EXPECT_EQ(c.states.count(), preset_config("rich-far").states.count());
  c.states = StateLayout::parse("bearing=6,walls=1");
  EXPECT_EQ(to_json(c), to_json(preset_config("rich-far")));  // rich-far otherwise
}

TEST(Preset, RichFarHoldIsRichFarGateWithTheHoldingMemory) {
  LearnerConfig c = preset_config("rich-far-hold");
  EXPECT_EQ(c.states.gate, 3);
  EXPECT_EQ(c.states.count(), preset_config("rich-far").states.count());
  c.states.gate = 2;
  EXPECT_EQ(to_json(c), to_json(preset_config("rich-far-gate")));  // rich-far-gate otherwise
}

TEST(Preset, RichFarWaryIsRichFarHoldWaryOfWhatItHasNotSeen) {
  LearnerConfig c = preset_config("rich-far-wary");
  EXPECT_TRUE(c.states.wary);
  EXPECT_EQ(c.states.gate, 3);
  EXPECT_EQ(c.states.count(), preset_config("rich-far").states.count());
  c.states.wary = false;
  EXPECT_EQ(to_json(c), to_json(preset_config("rich-far-hold")));  // rich-far-hold otherwise
}

TEST(Preset, AnUnknownNameIsAnErrorNamingTheKnownOnes) {
  EXPECT_THROW(preset_config("richer"), std::invalid_argument);
  try {
    preset_config("");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("paper, beyond, rich"), std::string::npos) << e.what();
  }
  for (const std::string& name : preset_names()) EXPECT_NO_THROW(preset_config(name)) << name;
}

TEST(Preset, OptionsGivenOnTheCommandLineChangeOnlyThemselves) {
  CLI::App app;
  ConfigOverrides given;
  given.add(app, "--gamma", &LearnerConfig::gamma, "");
  given.add(app, "--lambda", &LearnerConfig::lambda, "");
  given.add(app, "--sarsa", &LearnerConfig::sarsa, "");
  given.add(app, "--loop-decay", &LearnerConfig::loop_decay, "");
  given.add(app, "--epsilon", &LearnerConfig::exploration, &ExplorationConfig::start, "");
  std::vector<std::string> args = {"--epsilon", "0.5", "--sarsa", "false", "--lambda", "0.3", "--gamma", "0.7"};
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  LearnerConfig expected = preset_config("rich");
  expected.gamma = 0.7;
  expected.lambda = 0.3;
  expected.sarsa = false;
  expected.exploration.start = 0.5;
  EXPECT_EQ(to_json(given.apply(preset_config("rich"))), to_json(expected));  // loop_decay stays rich's
}

}  // namespace vbrl
