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
