// test_refereed_body.cpp: the referee's word on a body's episode (refereed_body.h), on the
// simulated body and a real RefereeWriter / RefereeListener pair over DDS (domains 215, 216):
// an ending call ends the episode with its outcome, "ready" mid-episode cuts it, and without
// a referee the body's frames pass as they are.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "common/action_space.h"
#include "robot_agent/real/refereed_body.h"
#include "robot_agent/referee/referee_writer.h"
#include "robot_agent/sim/sim_body.h"
#include "tests/sim_starts.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

using namespace std::chrono_literals;

const StartConfig kStart = at(100, 100, 90, 100, 140);
const WheelCommand kStill = wheel_command(*parse_action_label("SS"));

// Primitives on `body` until its sight says the episode ended (or 3 s pass); that sight.
Sight until_ended(RefereedBody& body) {
  Sight sight;
  test::wait_until([&] { return (sight = body.primitive(kStill)).outcome != Outcome::kRunning; }, 3s);
  return sight;
}

// A listener and a referee calling the same robot on `domain`, matched.
struct Field {
  explicit Field(int domain)
      : participant(domain), listener(participant, {robot, ""}), referee(domain, robot, "field-test") {
    EXPECT_TRUE(test::wait_until([&] { return referee.listeners() >= 1; }));
  }
  std::string robot = "refereed-" + std::to_string(::getpid());
  dds::Participant participant;
  RefereeListener listener;
  RefereeWriter referee;
};

TEST(RefereedBody, WithoutARefereeTheBodysFramesPassAsTheyAre) {
  SimRobotConfig config;
  SimBody plain(config), inner(config);
  plain.reset(kStart, 1);
  inner.reset(kStart, 1);
  RefereedBody body(inner, nullptr);
  for (int i = 0; i < 40; ++i) {
    const Sight expected = plain.primitive(kStill);
    const Sight seen = body.primitive(kStill);
    EXPECT_EQ(seen.outcome, expected.outcome);
    EXPECT_EQ(seen.features.ball.visible, expected.features.ball.visible);
    EXPECT_EQ(seen.features.ball.area_px2, expected.features.ball.area_px2);
    EXPECT_EQ(seen.features.goal.centroid_x_px, expected.features.goal.centroid_x_px);
  }
  EXPECT_FALSE(body.call());
}

TEST(RefereedBody, AGoalCallEndsTheEpisodeAsAGoal) {
  Field field(215);
  SimBody inner{SimRobotConfig{}};
  inner.reset(kStart, 1);
  RefereedBody body(inner, &field.listener);
  EXPECT_EQ(body.primitive(kStill).outcome, Outcome::kRunning);  // no call yet
  field.referee.call(RefereeSignal::kGoal, 1.0);
  EXPECT_EQ(until_ended(body).outcome, Outcome::kGoal);
  ASSERT_TRUE(body.call());
  EXPECT_EQ(*body.call(), RefereeSignal::kGoal);
  EXPECT_EQ(inner.world().outcome(), Outcome::kRunning);  // the simulated world saw no goal: the referee's word counts
  body.new_episode();
  EXPECT_FALSE(body.call());
}

TEST(RefereedBody, ReadyMidEpisodeCutsItTruncated) {
  Field field(216);
  SimBody inner{SimRobotConfig{}};
  inner.reset(kStart, 1);
  RefereedBody body(inner, &field.listener);
  field.referee.call(RefereeSignal::kReady, 1.0);
  EXPECT_EQ(until_ended(body).outcome, Outcome::kTruncated);
  ASSERT_TRUE(body.call());
  EXPECT_EQ(*body.call(), RefereeSignal::kReady);
}

}  // namespace
}  // namespace vbrl
