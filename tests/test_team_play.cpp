// test_team_play.cpp: issue 29 item 6, two shooters of one team on one field, one table
// (trainer/team_play.h): the world counts robot-robot contacts and ends the episode when a
// teammate leaves the field; both shooters learn into the one table, every report taken,
// and a seeded run is a function of its options.
#include <gtest/gtest.h>

#include "common/field.h"
#include "server/preset.h"
#include "trainer/in_process_learning.h"
#include "trainer/team_play.h"

namespace vbrl {
namespace {

TEST(TeamWorld, ContactsBetweenRobotsAreCountedAndClearedAtReset) {
  SimWorld world;
  world.reset({{100, 60, 90}, 30, 30});
  FieldRobot standing;
  standing.pose = {100, 85, 90};  // 25 ahead: the learner's front (10) meets its back (10) after 5 units
  const int index = world.add_robot(standing);
  for (int i = 0; i < 30; ++i) world.step({MotorCommand::kForward, MotorCommand::kForward});
  EXPECT_GT(world.contact_substeps(0, index), 0);
  EXPECT_EQ(world.contact_substeps(index, 0), world.contact_substeps(0, index));
  world.reset({{100, 60, 90}, 30, 30});
  EXPECT_EQ(world.contact_substeps(0, index), 0);
}

TEST(TeamWorld, ATeammateLeavingTheFieldEndsTheEpisodeAKeeperDoesNot) {
  for (const bool teammate : {true, false}) {
    SimWorld world;
    world.reset({{100, 60, 90}, 30, 30});
    FieldRobot other;
    other.pose = {160, 195, 90};  // facing the back line, 5 from it
    other.wheels = {MotorCommand::kForward, MotorCommand::kForward};
    other.out_ends_episode = teammate;
    world.add_robot(other);
    Outcome o = Outcome::kRunning;
    for (int i = 0; i < 30 && o == Outcome::kRunning; ++i) o = world.step({MotorCommand::kStop, MotorCommand::kStop});
    EXPECT_EQ(o, teammate ? Outcome::kRobotOut : Outcome::kRunning) << teammate;
  }
}

struct TeamRun {
  std::uint64_t hash, learn_episodes, rejected;
  TeamTally tally;
};

TeamRun team_run(int shooters, std::uint64_t seed) {
  LearnerConfig c = preset_config("rich-far");
  c.states = StateLayout::parse("bearing=6,walls=1,keeper=1");
  c.seed = 3;
  SimRobotConfig rc;
  rc.discretiser.layout = c.states;
  Learner learner(c);
  learn_in_process(learner, rc, {600, 8, c.seed, 1});
  const std::uint64_t before = learner.learn_episodes();
  const TeamConfig tc{shooters, KeeperLevel{0.25}, seed};
  const TeamTally t = learn_team(learner, rc, tc, 40);
  return {learner.table().hash(), learner.learn_episodes() - before, learner.rejected_total(), t};
}

TEST(TeamPlay, TwoShootersLearnIntoOneTableAndARunIsAFunctionOfItsSeed) {
  const TeamRun a = team_run(2, 5), b = team_run(2, 5), c = team_run(2, 6), one = team_run(1, 5);
  EXPECT_EQ(a.tally.episodes, 40);
  EXPECT_EQ(a.learn_episodes, 80u);  // both shooters' episodes, one table
  EXPECT_EQ(one.learn_episodes, 40u);
  EXPECT_EQ(a.rejected, 0u);
  EXPECT_EQ(one.rejected, 0u);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.tally.primitives, b.tally.primitives);
  EXPECT_EQ(a.tally.contact_substeps, b.tally.contact_substeps);
  EXPECT_NE(a.hash, c.hash);
  EXPECT_NE(a.hash, one.hash);
  EXPECT_EQ(one.tally.contact_substeps, 0);
  EXPECT_GT(a.tally.primitives, 0);
}

}  // namespace
}  // namespace vbrl
