// test_checkpointer.cpp: server/checkpointer.h on a real store: a new store starts the learner
// as it is, a checkpoint written is resumed from, an older checkpoint never replaces a newer
// one, checkpoints come once a period (and always when final), each stamped with the moment
// it was taken; settings and finished episodes reach the store.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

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
  Learner learner{LearnerConfig{}};
  const std::uint64_t hash = learner.table().hash();
  Checkpointer checkpointer(config_in(dir), learner, nullptr);
  EXPECT_EQ(learner.table().hash(), hash);
  EXPECT_EQ(learner.learn_episodes(), 0u);
  EXPECT_FALSE(Store(checkpointer.store_path()).load_checkpoint());  // nothing written before a checkpoint
}

TEST(Checkpointer, AWrittenCheckpointIsWhatTheNextServerResumesFrom) {
  const fs::path dir = test::temp_dir("checkpointer_resume");
  Learner learner{LearnerConfig{}};
  {
    Checkpointer checkpointer(config_in(dir), learner, nullptr);
    learn_one_goal(learner, 1);
    checkpointer.write(checkpointer.take_locked(learner));
  }
  Learner resumed{LearnerConfig{}};
  Checkpointer checkpointer(config_in(dir), resumed, nullptr);
  EXPECT_EQ(resumed.table().hash(), learner.table().hash());
  EXPECT_EQ(resumed.learn_episodes(), 1u);
  EXPECT_EQ(resumed.updates(), learner.updates());
}

TEST(Checkpointer, AnOlderCheckpointNeverReplacesANewerOne) {
  const fs::path dir = test::temp_dir("checkpointer_order");
  Learner learner{LearnerConfig{}};
  Checkpointer checkpointer(config_in(dir), learner, nullptr);
  const Checkpointer::Taken older = checkpointer.take_locked(learner);
  learn_one_goal(learner, 1);
  const Checkpointer::Taken newer = checkpointer.take_locked(learner);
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
  Learner learner{LearnerConfig{}};
  Checkpointer checkpointer(c, learner, nullptr);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(checkpointer.take_if_due_locked(learner, start, false));
  EXPECT_TRUE(checkpointer.take_if_due_locked(learner, start, true));
  EXPECT_FALSE(checkpointer.take_if_due_locked(learner, start + std::chrono::milliseconds(10), false));
  const std::optional<Checkpointer::Taken> due = checkpointer.take_if_due_locked(learner, start + std::chrono::milliseconds(60), false);
  ASSERT_TRUE(due);
  EXPECT_GE(checkpointer.copy_ms(), 0.0);
  // Stamped with the wall clock it was taken at, seconds since 1970.
  const double unix_now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(due->checkpoint.counters["checkpoint_unix_s"].get<double>(), unix_now, 60.0);
}

TEST(Checkpointer, SettingsAndFinishedEpisodesReachTheStore) {
  const fs::path dir = test::temp_dir("checkpointer_log");
  Learner learner{LearnerConfig{}};
  const nlohmann::json settings = {{"preset", "paper"}, {"seed", 7}};
  Checkpointer checkpointer(config_in(dir), learner, settings);
  learn_one_goal(learner, 1);
  learn_one_goal(learner, 2);
  checkpointer.append_episodes(learner.drain_finished());
  checkpointer.append_episodes({});
  const Store store(checkpointer.store_path(), Store::Mode::kReadOnly);
  EXPECT_EQ(store.settings(), settings);
  EXPECT_EQ(store.episode_count(false), 2);
}

}  // namespace
}  // namespace vbrl
