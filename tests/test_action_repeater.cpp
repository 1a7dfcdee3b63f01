// test_action_repeater.cpp: the paper's section 4.1b on the simulated body (sim_body.h), the
// same repeater the real robot runs: an action's primitive repeats until the discretised state
// changes, the episode ends, or the repetition cap is hit; what it amounted to is one result.
#include <gtest/gtest.h>

#include <vector>

#include "common/action_space.h"
#include "robot_agent/link/action_repeater.h"
#include "robot_agent/sim/sim_body.h"
#include "tests/sim_starts.h"

namespace vbrl {
namespace {

// A simulated body at `start` with a repeater over it whose episode has begun there.
struct Rig {
  explicit Rig(const StartConfig& start, int repeat_cap = 30)
      : body(config), repeater(config.discretiser, config.camera, repeat_cap) {
    first_state = repeater.begin(body.reset(start, 1).features);
  }
  // Runs one action, recording the state every primitive gave.
  ActionResult run(const char* label) {
    states.clear();
    return repeater.execute(body, *parse_action_label(label), [&](int s) { states.push_back(s); });
  }
  SimRobotConfig config;
  SimBody body;
  ActionRepeater repeater;
  int first_state = 0;
  std::vector<int> states;  // per primitive of the last action
};

TEST(ActionRepeater, AnActionRepeatsItsPrimitiveUntilTheStateChanges) {
  Rig rig(at(100, 100, 90, 100, 140));
  const ActionResult r = rig.run("FF");  // towards the ball ahead: it grows in the image until its size bin changes
  ASSERT_FALSE(rig.states.empty());
  EXPECT_EQ(r.primitives, rig.states.size());
  EXPECT_GT(r.primitives, 1u);
  for (std::size_t i = 0; i + 1 < rig.states.size(); ++i) EXPECT_EQ(rig.states[i], rig.first_state) << "primitive " << i;
  EXPECT_NE(rig.states.back(), rig.first_state);
  EXPECT_EQ(r.state, rig.states.back());
  EXPECT_EQ(rig.repeater.state(), r.state);
  EXPECT_FALSE(r.capped || r.terminated || r.truncated);
  EXPECT_EQ(r.outcome, Outcome::kRunning);
  EXPECT_EQ(rig.body.world().primitives(), int(r.primitives));
}

// The transition s -> s with reward 0 and capped set: what the server's deadlock rule reads.
TEST(ActionRepeater, AnActionThatNeverChangesTheStateStopsAtTheCap) {
  Rig rig(at(100, 100, 90, 100, 140), 12);
  const ActionResult r = rig.run("SS");
  EXPECT_EQ(r.primitives, 12u);
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.state, rig.first_state);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_FALSE(r.terminated || r.truncated);
  EXPECT_EQ(rig.body.world().primitives(), 12);
  EXPECT_EQ(rig.repeater.repeat_cap(), 12);
}

TEST(ActionRepeater, AGoalEndsTheActionWithRewardOne) {
  Rig rig(at(100, 155, 90, 100, 178));
  ActionResult r;
  int actions = 0;
  for (; actions < 100 && !r.terminated; ++actions) r = rig.run("FF");
  ASSERT_TRUE(r.terminated) << "no goal within 100 actions";
  EXPECT_EQ(r.outcome, Outcome::kGoal);
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_FALSE(r.capped || r.truncated);
  EXPECT_EQ(rig.body.world().outcome(), Outcome::kGoal);
}

TEST(ActionRepeater, TheEpisodesTimeRunningOutEndsTheActionTruncated) {
  Rig rig(at(100, 100, 90, 100, 140));
  ActionResult r;
  long long primitives = 0;
  for (int actions = 0; actions < 100 && !r.truncated; ++actions) {
    r = rig.run("SS");
    primitives += r.primitives;
  }
  ASSERT_TRUE(r.truncated) << "the episode never ran out of time";
  EXPECT_EQ(primitives, 1800);  // 60 s of 1/30 s primitives
  EXPECT_EQ(r.outcome, Outcome::kTruncated);
  EXPECT_FALSE(r.terminated || r.capped);
  EXPECT_EQ(r.reward, 0.0);
}

}  // namespace
}  // namespace vbrl
