// test_opponent_curriculum.cpp: LEM's keeper axis (trainer/opponent_curriculum.h): it waits for
// the start curriculum's last stage, advances on its window's success only, replays earlier
// levels only, and walks the same way under the same seed, also inside in-process learning.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "server/preset.h"
#include "trainer/in_process_learning.h"
#include "trainer/opponent_curriculum.h"

namespace vbrl {
namespace {

OpponentCurriculumConfig three_levels(double replay) {
  OpponentCurriculumConfig c;
  c.levels = parse_keeper_levels("none,still,0.25");
  c.window = 10;
  c.advance_success = 0.5;
  c.replay = replay;
  c.seed = 7;
  return c;
}

TEST(OpponentCurriculum, LevelsParseAndBadOnesAreNamed) {
  const auto levels = parse_keeper_levels("none,still,0.25,1");
  ASSERT_EQ(levels.size(), 4u);
  EXPECT_FALSE(levels[0]);
  EXPECT_EQ(levels[1]->speed_fraction, 0.0);
  EXPECT_EQ(levels[2]->speed_fraction, 0.25);
  EXPECT_EQ(keeper_level_name(levels[3]), "1");
  EXPECT_EQ(keeper_level_name(levels[0]), "none");
  try {
    parse_keeper_levels("none,fast");
    FAIL() << "a bad level was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'fast'"), std::string::npos);
  }
  EXPECT_THROW(parse_keeper_levels("still,"), std::invalid_argument);  // an empty item
  EXPECT_THROW(OpponentCurriculum(OpponentCurriculumConfig{}), std::invalid_argument);  // no levels
}

TEST(OpponentCurriculum, AdvancesOnlyAtTheLastStartStageWithAFullWindowOfSuccess) {
  OpponentCurriculum c(three_levels(0.0));
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(c.record(c.draw(), true, false));  // starts not yet at d = 1
  EXPECT_EQ(c.stage(), 0);
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(c.record(c.draw(), i % 2 == 0, true));
  EXPECT_TRUE(c.record(c.draw(), true, true));  // 10 of 10 counted, 6 goals: 60% >= 50%
  EXPECT_EQ(c.stage(), 1);
  EXPECT_EQ(c.draw(), 1);  // no replay: always the current level
  for (int i = 0; i < 30; ++i) EXPECT_FALSE(c.record(1, false, true));
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(c.record(0, true, true));  // a replayed level's goals do not count
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(c.record(1, true, true));  // 4 of the last 10
  EXPECT_TRUE(c.record(1, true, true));                               // 5 of the last 10
  EXPECT_EQ(c.stage(), 2);
  for (int i = 0; i < 30; ++i) EXPECT_FALSE(c.record(2, true, true));  // the last level stays
  EXPECT_EQ(c.to_json()["advanced_at"], nlohmann::json::array({60, 100}));
}

TEST(OpponentCurriculum, ReplaysEarlierLevelsOnlyAndTheSameWayUnderASeed) {
  OpponentCurriculum a(three_levels(0.5)), b(three_levels(0.5));
  for (int i = 0; i < 10; ++i) a.record(0, true, true), b.record(0, true, true);
  for (int i = 0; i < 10; ++i) a.record(1, true, true), b.record(1, true, true);
  ASSERT_EQ(a.stage(), 2);
  std::vector<int> seen(3, 0);
  for (int i = 0; i < 2000; ++i) {
    const int level = a.draw();
    ASSERT_EQ(level, b.draw());
    ++seen[std::size_t(level)];
  }
  EXPECT_NEAR(seen[2], 1000, 100);  // the current level half the time, the two before a quarter each
  EXPECT_NEAR(seen[0], 500, 80);
  EXPECT_NEAR(seen[1], 500, 80);
}

// Inside in-process learning: the keeper axis advances, at the same episodes under the same
// seed, and the robots met the keepers (a still keeper at d = 0 costs goals).
TEST(OpponentCurriculum, InProcessLearningWalksItDeterministically) {
  auto run = [] {
    LearnerConfig config = preset_config("rich-far");
    config.states = StateLayout::parse("bearing=6,walls=1,keeper=1");
    SimRobotConfig robot;
    robot.discretiser.layout = config.states;
    OpponentCurriculumConfig oc;
    oc.levels = parse_keeper_levels("none,still,0.25");
    oc.window = 60;
    oc.advance_success = 0.2;
    oc.seed = config.seed;
    OpponentCurriculum opponents(oc);
    Learner learner(config);
    learn_in_process(learner, robot, {3000, 8, config.seed, 1, &opponents});
    return std::make_pair(opponents.to_json(), learner.table().values());
  };
  const auto [a, table_a] = run();
  const auto [b, table_b] = run();
  EXPECT_EQ(a, b);
  EXPECT_TRUE(table_a == table_b);
  EXPECT_GE(a["stage"].get<int>(), 1);
  EXPECT_GT(a["advanced_at"][0].get<long long>(), 60);
}

}  // namespace
}  // namespace vbrl
