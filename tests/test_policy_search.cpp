// test_policy_search.cpp: the policy search (trainer/policy_search.h) and qrefine, its tool:
// a search raises the goals of a table on its training starts and says so truly, is the same
// for the same seed on any number of threads, changes only the greedy actions it kept, decides
// with resumed replays as with replays from the start (never resuming at a last report),
// stops at its work budget, refuses bad tables; qrefine writes a new store with the searched
// table and the old checkpoint's rest, and refuses a damaged input, an input without
// evaluation rules and an existing output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "common/random_draws.h"
#include "common/start_sampler.h"
#include "server/preset.h"
#include "server/store.h"
#include "tests/process.h"
#include "trainer/policy_search.h"
#include "trainer/spec_evaluation.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;
using test::bin;
using test::last_json_line;
using test::run;

// The beyond preset's evaluation rules in the paper's layout.
LearnerConfig beyond_rules() { return preset_config("beyond"); }

// A table of small seeded values: no ties, so every state has actions to try.
QValues seeded_table(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  QValues q(StateLayout::paper().count(), kNumActions);
  for (int s = 0; s < StateLayout::paper().count(); ++s)
    for (int a = 0; a < kNumActions; ++a) q(s, a) = uniform_draw(rng, 0.0, 1e-3);
  return q;
}

PolicySearchConfig small_search(int threads) {
  PolicySearchConfig c;
  c.tries = 80;
  c.starts = 24;  // 4 + 8 + 8 + 24 = 44 starts
  c.seed = 3;
  c.threads = threads;
  return c;
}

TEST(PolicySearch, RaisesGoalsOnItsStartsTheSameOnAnyNumberOfThreads) {
  const QValues q = seeded_table(11);
  const PolicySearchResult two = search_policy(beyond_rules(), SimRobotConfig{}, q, small_search(2));
  const PolicySearchResult one = search_policy(beyond_rules(), SimRobotConfig{}, q, small_search(1));
  EXPECT_EQ(two.starts, 44);
  EXPECT_EQ(two.tries, 80);
  EXPECT_GT(two.accepted, 0);
  EXPECT_GT(two.goals_after, two.goals_before);  // every kept change scored more
  EXPECT_EQ(QTable(two.q).hash(), QTable(one.q).hash());
  EXPECT_EQ(two.accepted, one.accepted);
  EXPECT_EQ(two.goals_after, one.goals_after);
  // The bookkeeping is exact: the searched table, played again from scratch, scores what the
  // search said it scores.
  PolicySearchConfig replay = small_search(2);
  replay.tries = 0;
  EXPECT_EQ(search_policy(beyond_rules(), SimRobotConfig{}, two.q, replay).goals_before, two.goals_after);
}

TEST(PolicySearch, ChangesOnlyTheGreedyActionsItKept) {
  const QValues q = seeded_table(12);
  const PolicySearchResult r = search_policy(beyond_rules(), SimRobotConfig{}, q, small_search(2));
  int changed = 0;
  for (int s = 0; s < StateLayout::paper().count(); ++s)
    for (int a = 0; a < kNumActions; ++a) {
      if (r.q(s, a) == q(s, a)) continue;
      ++changed;
      EXPECT_GT(r.q(s, a), q(s, a)) << "state " << s;
      EXPECT_EQ(r.q(s, a), r.q.row(s).maxCoeff()) << "state " << s;  // made the greedy action
    }
  EXPECT_GT(changed, 0);
  EXPECT_LE(changed, r.accepted);  // one value per kept change (a value may be raised twice)
}

TEST(PolicySearch, ResumedReplaysDecideAsReplaysFromTheStart) {
  // 110 starts and 150 tries: enough to meet a change in a state some scoring episode first
  // saw at its goal; a replay resumed at an episode's last report must keep its outcome (this
  // test failed when it did not).
  PolicySearchConfig resumed = small_search(2);
  resumed.starts = 60;
  resumed.tries = 150;
  PolicySearchConfig from_start = resumed;
  from_start.resume = false;
  const QValues q = seeded_table(13);
  const PolicySearchResult a = search_policy(beyond_rules(), SimRobotConfig{}, q, resumed);
  const PolicySearchResult b = search_policy(beyond_rules(), SimRobotConfig{}, q, from_start);
  EXPECT_GT(a.accepted, 0);
  EXPECT_EQ(QTable(a.q).hash(), QTable(b.q).hash());
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.goals_after, b.goals_after);
  EXPECT_LT(a.primitives, b.primitives);  // what resuming saves
}

TEST(PolicySearch, AnEpisodeCannotBeResumedAtItsLastReport) {
  Learner learner(beyond_rules());
  GreedyPlayer player(learner, SimRobotConfig{});
  std::optional<InProcessAgent::Resume> last;
  player.agent().observe([&](const vbrl_msg_StateReport& r) {
    if (r.terminated || r.truncated) last = player.agent().resume_point();
  });
  std::mt19937_64 rng(3);
  player.play(sample_start(0.0, rng), 0);
  ASSERT_TRUE(last.has_value());  // its outcome (goal, ball out or robot out) is not in the report
  EXPECT_THROW(player.finish(*last), std::invalid_argument);
}

TEST(PolicySearch, AWorkBudgetStopsTheTriesAndIsTheSameOnAnyNumberOfThreads) {
  const QValues q = seeded_table(15);
  PolicySearchConfig unlimited = small_search(2);
  const PolicySearchResult all = search_policy(beyond_rules(), SimRobotConfig{}, q, unlimited);
  PolicySearchConfig budget = unlimited;
  budget.max_primitives = all.primitives / 3;
  const PolicySearchResult two = search_policy(beyond_rules(), SimRobotConfig{}, q, budget);
  budget.threads = 1;
  const PolicySearchResult one = search_policy(beyond_rules(), SimRobotConfig{}, q, budget);
  EXPECT_LT(two.tries, all.tries);
  EXPECT_GE(two.primitives, budget.max_primitives);  // a try begun before the budget ran out finishes
  EXPECT_EQ(two.tries, one.tries);
  EXPECT_EQ(two.primitives, one.primitives);
  EXPECT_EQ(QTable(two.q).hash(), QTable(one.q).hash());
}

TEST(PolicySearch, RefusesBadTablesAndConfigs) {
  const SimRobotConfig rc;
  QValues nan = seeded_table(1);
  nan(5, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(search_policy(beyond_rules(), rc, nan, small_search(1)), std::invalid_argument);
  EXPECT_THROW(search_policy(beyond_rules(), rc, QValues::Zero(10, kNumActions), small_search(1)), std::invalid_argument);
  PolicySearchConfig few = small_search(1);
  few.starts = 5;
  EXPECT_THROW(search_policy(beyond_rules(), rc, seeded_table(1), few), std::invalid_argument);
  PolicySearchConfig no_threads = small_search(1);
  no_threads.threads = 0;
  EXPECT_THROW(search_policy(beyond_rules(), rc, seeded_table(1), no_threads), std::invalid_argument);
}

class Qrefine : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::temp_dir("qrefine"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  // A store as qserver leaves it: a table, a curriculum and the server's config document.
  Checkpoint write_learned(const std::string& path, bool with_rules = true) {
    Checkpoint c;
    c.q = seeded_table(21);
    c.curriculum = {{"kind", "lem"}, {"stage", 7}};
    c.counters = {{"learn_episodes", 15000}};
    c.config = with_rules ? to_json(beyond_rules()) : nlohmann::json{{"gamma", 0.8}};
    Store(path).save_checkpoint(c);
    return c;
  }
  std::vector<std::string> args(const std::string& in, const std::string& out) {
    return {bin("qrefine"), "--store", in, "--out", out, "--tries", "40", "--starts", "12", "--json"};
  }
  fs::path dir_;
};

TEST_F(Qrefine, WritesTheSearchedTableWithTheRestOfTheCheckpoint) {
  const Checkpoint learned = write_learned(file("learned.sqlite"));
  ASSERT_EQ(run(args(file("learned.sqlite"), file("refined.sqlite")), file("out.txt")), 0) << test::read_file(file("out.txt"));
  const nlohmann::json j = last_json_line(file("out.txt"));
  const Checkpoint refined = read_checkpoint_file(file("refined.sqlite"));
  EXPECT_EQ(refined.states, learned.states);
  EXPECT_EQ(refined.curriculum, learned.curriculum);
  EXPECT_EQ(refined.counters, learned.counters);
  EXPECT_EQ(refined.config["policy_search"]["accepted"], j["accepted"]);
  EXPECT_EQ(j["starts"], 2 + 4 + 4 + 12);
  EXPECT_GE(j["goals_after"].get<int>(), j["goals_before"].get<int>());
  EXPECT_EQ(j["table_hash_before"].get<std::uint64_t>(), QTable(learned.q).hash());
  EXPECT_EQ(j["table_hash_after"].get<std::uint64_t>(), QTable(refined.q).hash());
  EXPECT_EQ(j["accepted"].get<int>() > 0, QTable(refined.q).hash() != QTable(learned.q).hash());
  // The input is only read.
  EXPECT_EQ(QTable(read_checkpoint_file(file("learned.sqlite")).q).hash(), QTable(learned.q).hash());
}

TEST_F(Qrefine, RefusesADamagedInputAStoreWithoutRulesAndAnExistingOutput) {
  std::ofstream(file("garbage.sqlite")) << "not a database, not a vbrl store";
  EXPECT_EQ(run(args(file("garbage.sqlite"), file("a.sqlite")), file("garbage.txt")), 1);
  EXPECT_NE(test::read_file(file("garbage.txt")).find("garbage.sqlite"), std::string::npos);
  EXPECT_FALSE(fs::exists(file("a.sqlite")));

  write_learned(file("no_rules.sqlite"), false);
  EXPECT_EQ(run(args(file("no_rules.sqlite"), file("b.sqlite")), file("no_rules.txt")), 1);
  EXPECT_NE(test::read_file(file("no_rules.txt")).find("evaluation rules"), std::string::npos);

  write_learned(file("learned.sqlite"));
  const Checkpoint other = write_learned(file("existing.sqlite"));
  EXPECT_EQ(run(args(file("learned.sqlite"), file("existing.sqlite")), file("existing.txt")), 1);
  EXPECT_NE(test::read_file(file("existing.txt")).find("never overwrites"), std::string::npos);
  EXPECT_EQ(QTable(read_checkpoint_file(file("existing.sqlite")).q).hash(), QTable(other.q).hash());
  EXPECT_NE(run({bin("qrefine"), "--store", file("learned.sqlite")}, file("no_out.txt")), 0);
}

}  // namespace
}  // namespace vbrl
