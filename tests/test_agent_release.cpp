// test_agent_release.cpp: server/agent_release.h: an id is freed (its claim and its record)
// when its writer leaves, when its owner disposes it, or when it falls idle; a dispose by
// anyone else frees nothing.
#include <gtest/gtest.h>

#include "server/roles.h"
#include "server/agent_release.h"

namespace vbrl {
namespace {

using Clock = std::chrono::steady_clock;

dds::ParticipantKey key(std::uint8_t n) {
  dds::ParticipantKey k{};
  k[15] = n;
  return k;
}

StateMsg opening(const std::string& id) {
  StateMsg m;
  m.agent_id = id;
  m.episode = 1;
  m.state = 10;
  return m;
}

// An id claimed by participant 1 with an episode under way.
struct AgentReleaseOfAClaimedId : ::testing::Test {
  void SetUp() override {
    ASSERT_FALSE(owners.admit("robot-0", key(1), t0));
    ASSERT_TRUE(learner.on_state(opening("robot-0")).action);
  }
  AgentOwnersConfig config() {
    AgentOwnersConfig c;
    c.idle_s = 60.0;
    return c;
  }
  Clock::time_point t0 = Clock::now();
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  AgentOwners owners{config()};
  AgentRelease release{owners, roles};
};

TEST_F(AgentReleaseOfAClaimedId, AnIdWhoseWriterLeftIsFreed) {
  release.writer_left("robot-0");
  EXPECT_EQ(owners.agents(), 0u);
  EXPECT_EQ(learner.agent_count(), 0u);
  EXPECT_EQ(learner.abandoned_episodes(), 1u);
  EXPECT_EQ(release.freed(), 1u);
  release.writer_left("robot-0");  // gone already: nothing more freed
  EXPECT_EQ(release.freed(), 1u);
}

// A learning episode of `id` (mission stage 0) reported by participant `p`, start to goal.
void learn_one_episode(Learner& learner, const std::string& id, std::uint32_t episode, const dds::ParticipantKey& p) {
  ASSERT_TRUE(learner.on_mission_request(id, episode, nullptr));
  StateMsg m = opening(id);
  m.episode = episode;
  m.mode = Mode::kLearn;
  ASSERT_TRUE(learner.on_state(m).action);
  m.seq = 1;
  m.terminated = true;
  m.reward = 1.0;
  m.contributor = dds::to_string(p);
  learner.on_state(m);
}

// The curriculum's window of a participant goes with its last id, so an agent process that
// exited mid-stage does not hold the stage back for the others.
TEST_F(AgentReleaseOfAClaimedId, AParticipantsLastIdTakesItsCurriculumWindowWithIt) {
  ASSERT_FALSE(owners.admit("robot-1", key(1), t0));
  ASSERT_FALSE(owners.admit("other-0", key(2), t0));
  learn_one_episode(learner, "robot-1", 1, key(1));
  learn_one_episode(learner, "other-0", 1, key(2));
  ASSERT_EQ(learner.curriculum().contributors(), 2u);
  release.writer_left("robot-0");
  EXPECT_EQ(learner.curriculum().contributors(), 2u) << "participant 1 still has robot-1";
  release.writer_left("robot-1");
  EXPECT_EQ(learner.curriculum().contributors(), 1u) << "participant 1's window stayed after its last id";
  release.expire_idle(t0 + std::chrono::seconds(61));  // other-0 falls idle: its participant's goes too
  EXPECT_EQ(learner.curriculum().contributors(), 0u);
}

TEST_F(AgentReleaseOfAClaimedId, OnlyItsOwnerCanDisposeAnId) {
  release.disposed("robot-0", key(2));
  release.disposed("robot-0", std::nullopt);  // the disposing writer left before it was taken
  EXPECT_EQ(owners.agents(), 1u);
  EXPECT_EQ(learner.agent_count(), 1u);
  EXPECT_EQ(release.freed(), 0u);
  release.disposed("robot-0", key(1));
  EXPECT_EQ(owners.agents(), 0u);
  EXPECT_EQ(learner.agent_count(), 0u);
  EXPECT_EQ(release.freed(), 1u);
}

TEST_F(AgentReleaseOfAClaimedId, AnIdleIdIsFreedAfterIdleSeconds) {
  release.expire_idle(t0 + std::chrono::seconds(59));
  EXPECT_EQ(owners.agents(), 1u);
  release.expire_idle(t0 + std::chrono::seconds(61));
  EXPECT_EQ(owners.agents(), 0u);
  EXPECT_EQ(learner.agent_count(), 0u);
  EXPECT_EQ(release.freed(), 1u);
}

TEST_F(AgentReleaseOfAClaimedId, FreeingAnIdChangesNothingLearned) {
  const std::uint64_t hash = learner.table().hash(), updates = learner.updates();
  release.writer_left("robot-0");
  EXPECT_EQ(learner.table().hash(), hash);
  EXPECT_EQ(learner.updates(), updates);
}

}  // namespace
}  // namespace vbrl
