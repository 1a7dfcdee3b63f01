// test_co_learning.cpp: issue 29 item 5, the shooter and the keeper learning against each other
// in one process (trainer/co_learning.h): who learns when under each scheme, a frozen role's
// table untouched through its turn, every report taken, and a seeded run a function of its
// options.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "server/preset.h"
#include "trainer/co_learning.h"
#include "trainer/in_process_learning.h"

namespace vbrl {
namespace {

Learner taught_shooter(SimRobotConfig& rc) {
  LearnerConfig c = preset_config("rich-far");
  c.states = StateLayout::parse("bearing=6,walls=1,keeper=1");
  c.seed = 3;
  rc.discretiser.layout = c.states;
  Learner shooter(c);
  learn_in_process(shooter, rc, {1200, 8, c.seed, 1});
  return shooter;
}

Learner copy_of(const Learner& learner) {
  Learner copy(learner.config());
  copy.restore(learner.checkpoint());
  return copy;
}

CoLearningConfig small(CoLearningScheme scheme, std::uint64_t seed) {
  CoLearningConfig c;
  c.scheme = scheme;
  c.episodes = 60;
  c.block = 30;
  c.seed = seed;
  c.curve_every = 20;
  c.curve_starts = 5;
  return c;
}

struct CoRun {
  std::uint64_t shooter_hash, keeper_hash;
  std::string curve;
  std::uint64_t rejected;
};

CoRun co_run(const Learner& taught, const SimRobotConfig& rc, const CoLearningConfig& config) {
  Learner shooter = copy_of(taught);
  Learner keeper(keeper_learner_config());
  const auto rows = co_learn(shooter, keeper, rc, config);
  return {shooter.table().hash(), keeper.table().hash(), curve_csv(rows), shooter.rejected_total() + keeper.rejected_total()};
}

TEST(CoLearning, SchemesSayWhoLearnsEachEpisode) {
  CoLearningConfig c;
  c.block = 3;
  c.scheme = CoLearningScheme::kAlternating;
  for (long long n : {0, 1, 2, 6, 8}) EXPECT_TRUE(turn_of(c, n).keeper && !turn_of(c, n).shooter) << n;
  for (long long n : {3, 5, 9}) EXPECT_TRUE(turn_of(c, n).shooter && !turn_of(c, n).keeper) << n;
  c.scheme = CoLearningScheme::kSimultaneous;
  EXPECT_TRUE(turn_of(c, 4).shooter && turn_of(c, 4).keeper);
  c.scheme = CoLearningScheme::kFrozen;
  EXPECT_TRUE(turn_of(c, 4).keeper && !turn_of(c, 4).shooter);
  for (const char* name : {"simultaneous", "alternating", "frozen"}) EXPECT_EQ(scheme_name(*parse_scheme(name)), std::string(name));
  EXPECT_FALSE(parse_scheme("both"));
}

TEST(CoLearning, ASeededRunIsAFunctionOfItsOptionsAndBothRolesLearn) {
  SimRobotConfig rc;
  const Learner taught = taught_shooter(rc);
  const CoRun a = co_run(taught, rc, small(CoLearningScheme::kSimultaneous, 5));
  const CoRun b = co_run(taught, rc, small(CoLearningScheme::kSimultaneous, 5));
  const CoRun c = co_run(taught, rc, small(CoLearningScheme::kSimultaneous, 6));
  EXPECT_EQ(a.shooter_hash, b.shooter_hash);
  EXPECT_EQ(a.keeper_hash, b.keeper_hash);
  EXPECT_EQ(a.curve, b.curve);
  EXPECT_NE(a.keeper_hash, c.keeper_hash);
  EXPECT_NE(a.shooter_hash, taught.table().hash());  // the shooter learned
  EXPECT_NE(a.keeper_hash, Learner(keeper_learner_config()).table().hash());  // and the keeper
  EXPECT_EQ(a.rejected, 0u);
  // A header and one row per 20 episodes, each with its greedy match measured.
  std::istringstream lines(a.curve);
  std::string line;
  int rows = -1;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 3);
}

TEST(CoLearning, AFrozenRoleKeepsItsTableThroughItsTurn) {
  SimRobotConfig rc;
  const Learner taught = taught_shooter(rc);
  CoLearningConfig keepers_turn = small(CoLearningScheme::kAlternating, 5);
  keepers_turn.episodes = keepers_turn.block;  // the keeper's first turn only
  const CoRun k = co_run(taught, rc, keepers_turn);
  EXPECT_EQ(k.shooter_hash, taught.table().hash());
  EXPECT_NE(k.keeper_hash, Learner(keeper_learner_config()).table().hash());
  const CoRun both = co_run(taught, rc, small(CoLearningScheme::kAlternating, 5));  // then the shooter's turn
  EXPECT_NE(both.shooter_hash, taught.table().hash());
  EXPECT_EQ(both.keeper_hash, k.keeper_hash);  // frozen through the shooter's turn
  const CoRun frozen = co_run(taught, rc, small(CoLearningScheme::kFrozen, 5));
  EXPECT_EQ(frozen.shooter_hash, taught.table().hash());
  EXPECT_EQ(both.rejected + frozen.rejected, 0u);
}

}  // namespace
}  // namespace vbrl
