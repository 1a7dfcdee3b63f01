// test_determinism.cpp: what vbrl learns, pinned. A fixed in-process learning run of each
// preset (trainer/in_process_learning.h: Learner and simulated robots on the agent link, in
// one thread) and a short policy search on one of the tables are hashed and compared with
// values committed here, so "the same seeds give the same results" is checked on every run.
// A change that alters what is learned must change these values on purpose, and say why.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "server/learner.h"
#include "server/preset.h"
#include "server/q_table.h"
#include "trainer/in_process_learning.h"
#include "trainer/policy_search.h"

namespace vbrl {
namespace {

LearnerConfig preset(const std::string& name) { return preset_config(name); }

SimRobotConfig robot_for(const LearnerConfig& c) {
  SimRobotConfig rc;
  rc.discretiser.layout = c.states;
  return rc;
}

// The table after `episodes` learning episodes of 8 robots, seed 1, simulated on `threads` threads.
QValues learned(const LearnerConfig& c, long long episodes, int threads = 1) {
  Learner learner(c);
  learn_in_process(learner, robot_for(c), {episodes, 8, c.seed, threads});
  return learner.table().values();
}

TEST(Determinism, PaperPresetLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("paper"), 2000)).hash(), 7829180984679401747u);
}

TEST(Determinism, BeyondPresetLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("beyond"), 2000)).hash(), 7988152185311042692u);
}

TEST(Determinism, RichPresetLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("rich"), 1000)).hash(), 8008307822928847201u);
}

// The robots' actions of a turn simulated on two or three threads: the same pinned table.
TEST(Determinism, LearningOnSeveralThreadsLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("rich"), 1000, 2)).hash(), 8008307822928847201u);
  EXPECT_EQ(QTable(learned(preset("beyond"), 2000, 3)).hash(), 7988152185311042692u);
}

TEST(Determinism, ThePolicySearchGivesThePinnedTable) {
  const LearnerConfig c = preset("beyond");
  PolicySearchConfig search;
  search.tries = 40;
  search.starts = 60;
  search.seed = 1;
  search.threads = 2;
  const PolicySearchResult r = search_policy(c, robot_for(c), learned(c, 2000), search);
  EXPECT_EQ(QTable(r.q).hash(), 10378990844504973978u);
  EXPECT_EQ(r.accepted, 5);
  EXPECT_EQ(r.goals_after, 37);
}

}  // namespace
}  // namespace vbrl
