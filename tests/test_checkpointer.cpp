// test_checkpointer.cpp: server/checkpointer.h on a real store: a new store starts the learner
// as it is, a checkpoint written is resumed from, an older checkpoint never replaces a newer
// one, checkpoints come once a period (and always when final), each stamped with the moment
// it was taken; settings and finished episodes reach the store.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "server/roles.h"
#include "server/checkpointer.h"
#include "tests/process.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;

// One learning episode of robot-a, scored: one update of the table.
void learn_one_goal(Learner& learner, std::uint32_t episode) {
  StateMsg m;
  m.agent_id = "robot-a";
  m.episode = episode;
  m.layout = learner.config().states.code();
  m.state = 100;
  ASSERT_TRUE(learner.on_state(m).action);
  m.seq = 1;
  m.state = 101;
  m.reward = 1.0;
  m.terminated = true;
  learner.on_state(m);
}

CheckpointerConfig config_in(const fs::path& dir) {
  CheckpointerConfig c;
  c.store_path = (dir / "vbrl.sqlite").string();
  c.period_s = 3600.0;  // due only when final, unless a test says otherwise
  return c;
}

TEST(Checkpointer, ANewStoreLeavesTheLearnerAsItWas) {
  const fs::path dir = test::temp_dir("checkpointer_new");
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  const std::uint64_t hash = learner.table().hash();
  Checkpointer checkpointer(config_in(dir), roles, nullptr);
  EXPECT_EQ(learner.table().hash(), hash);
  EXPECT_EQ(learner.learn_episodes(), 0u);
  EXPECT_FALSE(Store(checkpointer.store_path()).load_checkpoint());  // nothing written before a checkpoint
}

TEST(Checkpointer, AWrittenCheckpointIsWhatTheNextServerResumesFrom) {
  const fs::path dir = test::temp_dir("checkpointer_resume");
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  {
    Checkpointer checkpointer(config_in(dir), roles, nullptr);
    learn_one_goal(learner, 1);
    checkpointer.write(checkpointer.take_locked(roles));
  }
  Roles again{{{"shooter", LearnerConfig{}}}};
  const Learner& resumed = again.first();
  Checkpointer checkpointer(config_in(dir), again, nullptr);
  EXPECT_EQ(resumed.table().hash(), learner.table().hash());
  EXPECT_EQ(resumed.learn_episodes(), 1u);
  EXPECT_EQ(resumed.updates(), learner.updates());
}

TEST(Checkpointer, AnOlderCheckpointNeverReplacesANewerOne) {
  const fs::path dir = test::temp_dir("checkpointer_order");
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  Checkpointer checkpointer(config_in(dir), roles, nullptr);
  const Checkpointer::Taken older = checkpointer.take_locked(roles);
  learn_one_goal(learner, 1);
  const Checkpointer::Taken newer = checkpointer.take_locked(roles);
  EXPECT_LT(older.number, newer.number);
  checkpointer.write(newer);
  checkpointer.write(older);  // REQ_SAVE's copy, say, written after the tick's newer one
  const std::optional<Checkpoint> stored = Store(checkpointer.store_path()).load_checkpoint();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->counters["learn_episodes"], 1);
}

TEST(Checkpointer, ACheckpointIsDueOncePerPeriodAndAlwaysWhenFinal) {
  const fs::path dir = test::temp_dir("checkpointer_due");
  CheckpointerConfig c = config_in(dir);
  c.period_s = 0.05;
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Checkpointer checkpointer(c, roles, nullptr);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(checkpointer.take_if_due_locked(roles, start, false));
  EXPECT_TRUE(checkpointer.take_if_due_locked(roles, start, true));
  EXPECT_FALSE(checkpointer.take_if_due_locked(roles, start + std::chrono::milliseconds(10), false));
  const std::optional<Checkpointer::Taken> due = checkpointer.take_if_due_locked(roles, start + std::chrono::milliseconds(60), false);
  ASSERT_TRUE(due);
  EXPECT_GE(checkpointer.copy_ms(), 0.0);
  // Stamped with the wall clock it was taken at, seconds since 1970.
  const double unix_now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(due->roles.at(0).counters["checkpoint_unix_s"].get<double>(), unix_now, 60.0);
}

TEST(Checkpointer, SettingsAndFinishedEpisodesReachTheStore) {
  const fs::path dir = test::temp_dir("checkpointer_log");
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  const nlohmann::json settings = {{"preset", "paper"}, {"seed", 7}};
  Checkpointer checkpointer(config_in(dir), roles, settings);
  learn_one_goal(learner, 1);
  learn_one_goal(learner, 2);
  checkpointer.append_episodes(0, learner.drain_finished());
  checkpointer.append_episodes(0, {});
  const Store store(checkpointer.store_path(), Store::Mode::kReadOnly);
  EXPECT_EQ(store.settings(), settings);
  EXPECT_EQ(store.episode_count(false), 2);
}


// Issue 29, roles on one server: each role's table, curriculum and episodes go to a section of
// its own and come back to that role only, across a restart; the first role's section is the
// store's own tables, as before roles.
TEST(Checkpointer, EachRoleResumesFromItsOwnSection) {
  const fs::path dir = test::temp_dir("checkpointer_roles");
  LearnerConfig keeper_config;
  keeper_config.states = StateLayout::rich();
  keeper_config.seed = 2;
  std::uint64_t shooter_hash = 0, keeper_hash = 0;
  {
    Roles roles{{{"shooter", LearnerConfig{}}, {"keeper", keeper_config}}};
    Checkpointer checkpointer(config_in(dir), roles, nullptr);
    learn_one_goal(roles.learner(1), 1);  // the keeper learns, the shooter does not
    learn_one_goal(roles.learner(1), 2);
    checkpointer.append_episodes(1, roles.learner(1).drain_finished());
    checkpointer.write(checkpointer.take_locked(roles));
    shooter_hash = roles.learner(0).table().hash();
    keeper_hash = roles.learner(1).table().hash();
    ASSERT_NE(keeper_hash, Learner(keeper_config).table().hash());
  }
  Roles again{{{"shooter", LearnerConfig{}}, {"keeper", keeper_config}}};
  Checkpointer checkpointer(config_in(dir), again, nullptr);
  EXPECT_EQ(again.learner(0).table().hash(), shooter_hash);
  EXPECT_EQ(again.learner(0).learn_episodes(), 0u);
  EXPECT_EQ(again.learner(1).table().hash(), keeper_hash);
  EXPECT_EQ(again.learner(1).learn_episodes(), 2u);
  const Store store(checkpointer.store_path(), Store::Mode::kReadOnly);
  EXPECT_EQ(store.episode_count(false), 0);               // the shooter's log
  EXPECT_EQ(store.episodes(false, "keeper").size(), 2u);  // the keeper's
  EXPECT_EQ(store.load_checkpoint("keeper")->states.code(), StateLayout::rich().code());
  EXPECT_FALSE(store.load_checkpoint("nobody"));

  // A role whose section holds another layout's table is refused, naming the layouts.
  Roles swapped{{{"shooter", LearnerConfig{}}, {"keeper", LearnerConfig{}}}};
  EXPECT_THROW(Checkpointer(config_in(dir), swapped, nullptr), std::runtime_error);
}

}  // namespace
}  // namespace vbrl
