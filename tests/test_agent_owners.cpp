// test_agent_owners.cpp: server/agent_owners.h: an agent id belongs to the participant that
// first used it; shares per participant; ids freed when their writer goes or they fall idle;
// its refusals counted.
#include <gtest/gtest.h>

#include "server/agent_owners.h"

namespace vbrl {
namespace {

using Clock = std::chrono::steady_clock;

dds::ParticipantKey key(std::uint8_t n) {
  dds::ParticipantKey k{};
  k[15] = n;
  return k;
}

// Whether an off-protocol report of `id` at `t` was let through (both buckets had a token).
bool got_token(AgentOwners& owners, const std::string& id, Clock::time_point t) { return !owners.take_off_protocol_token(id, t); }

TEST(AgentOwners, AnIdBelongsToTheParticipantThatFirstUsedIt) {
  AgentOwners owners;
  const auto now = Clock::now();
  EXPECT_FALSE(owners.admit("robot-0", key(1), now));
  EXPECT_FALSE(owners.admit("robot-0", key(1), now));
  EXPECT_EQ(owners.admit("robot-0", key(2), now), AdmissionRefusal::kNotOwner);
  EXPECT_TRUE(owners.owned_by("robot-0", key(1)));
  EXPECT_FALSE(owners.owned_by("robot-0", key(2)));
}

TEST(AgentOwners, OffProtocolReportsDrawOnABucketPerId) {
  AgentOwnersConfig c;
  c.off_protocol_per_s = 10.0;
  c.off_protocol_burst = 3.0;
  AgentOwners owners(c);
  const auto t0 = Clock::now();
  ASSERT_FALSE(owners.admit("robot-0", key(1), t0));
  ASSERT_FALSE(owners.admit("robot-1", key(1), t0));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(got_token(owners, "robot-0", t0)) << i;  // the burst
  EXPECT_FALSE(got_token(owners, "robot-0", t0));
  EXPECT_TRUE(got_token(owners, "robot-1", t0));  // another id's bucket is its own
  EXPECT_FALSE(got_token(owners, "robot-0", t0 + std::chrono::milliseconds(50)));  // half a token
  EXPECT_TRUE(got_token(owners, "robot-0", t0 + std::chrono::milliseconds(110)));  // 10 per second
  EXPECT_FALSE(got_token(owners, "robot-0", t0 + std::chrono::milliseconds(110)));
  int after_10_s = 0;
  while (got_token(owners, "robot-0", t0 + std::chrono::seconds(10))) ++after_10_s;
  EXPECT_EQ(after_10_s, 3);  // refilled to the burst, no further
  EXPECT_FALSE(got_token(owners, "unknown", t0));
}

TEST(AgentOwners, IdsSpreadOverDoNotMultiplyTheirParticipantsBudget) {
  AgentOwnersConfig c;
  c.off_protocol_per_s = 10.0;
  c.off_protocol_burst = 20.0;
  c.off_protocol_per_participant_per_s = 100.0;
  c.off_protocol_per_participant_burst = 50.0;
  AgentOwners owners(c);
  const auto t0 = Clock::now();
  for (int i = 0; i < 100; ++i) ASSERT_FALSE(owners.admit("flood-" + std::to_string(i), key(1), t0));
  ASSERT_FALSE(owners.admit("robot-0", key(2), t0));
  int through = 0;
  for (int i = 0; i < 100; ++i) through += got_token(owners, "flood-" + std::to_string(i), t0);
  EXPECT_EQ(through, 50);  // the participant's burst, though each id had 20 of its own
  EXPECT_EQ(owners.take_off_protocol_token("flood-99", t0), AdmissionRefusal::kParticipantRateLimited);
  EXPECT_TRUE(got_token(owners, "robot-0", t0)) << "another participant's budget is its own";
  // A refused report spent nothing: flood-50's own bucket is whole when its participant's refills.
  int flood_50 = 0;
  while (got_token(owners, "flood-50", t0 + std::chrono::seconds(1))) ++flood_50;
  EXPECT_EQ(flood_50, 20);
  // Sustained, 100 a second for the participant: 1 s on, 100 more of 100 ids.
  through = 0;
  for (int i = 0; i < 100; ++i) through += got_token(owners, "flood-" + std::to_string(i), t0 + std::chrono::seconds(2));
  EXPECT_EQ(through, 50);  // refilled to its burst (50), no further
  EXPECT_EQ(owners.refused().by_reason().at(AdmissionRefusal::kParticipantRateLimited), 50u + 1u + 50u);
  EXPECT_EQ(owners.refused().by_reason().at(AdmissionRefusal::kRateLimited), 1u);  // flood-50's 21st, on its own bucket
}

TEST(AgentOwners, EachRefusalItMakesIsCountedByReason) {
  AgentOwnersConfig c;
  c.max_agents = 1;
  c.off_protocol_burst = 1.0;
  AgentOwners owners(c);
  const auto now = Clock::now();
  ASSERT_FALSE(owners.admit("robot-0", key(1), now));
  EXPECT_EQ(owners.admit("robot-0", key(2), now), AdmissionRefusal::kNotOwner);
  EXPECT_EQ(owners.admit("robot-1", key(1), now), AdmissionRefusal::kAgentLimit);
  EXPECT_TRUE(got_token(owners, "robot-0", now));
  EXPECT_FALSE(got_token(owners, "robot-0", now));
  const std::map<AdmissionRefusal, std::uint64_t> expected = {
      {AdmissionRefusal::kNotOwner, 1}, {AdmissionRefusal::kAgentLimit, 1}, {AdmissionRefusal::kRateLimited, 1}};
  EXPECT_EQ(owners.refused().by_reason(), expected);
  EXPECT_EQ(owners.refused().total(), 3u);
}

TEST(AgentOwners, AReleasedIdCanBeClaimedAgain) {
  AgentOwners owners;
  const auto now = Clock::now();
  ASSERT_FALSE(owners.admit("robot-0", key(1), now));
  EXPECT_TRUE(owners.release("robot-0"));
  EXPECT_FALSE(owners.release("robot-0"));
  EXPECT_FALSE(owners.admit("robot-0", key(2), now));
  EXPECT_EQ(owners.agents(), 1u);
  EXPECT_EQ(owners.participants(), 1u);
}

TEST(AgentOwners, AParticipantHoldsAtMostItsShareOfIds) {
  AgentOwners owners({3, 8, 60.0});
  const auto now = Clock::now();
  for (int i = 0; i < 3; ++i) ASSERT_FALSE(owners.admit("a-" + std::to_string(i), key(1), now));
  EXPECT_EQ(owners.admit("a-3", key(1), now), AdmissionRefusal::kAgentLimit);
  EXPECT_FALSE(owners.admit("b-0", key(2), now));  // another participant is not affected
  ASSERT_TRUE(owners.release("a-0"));
  EXPECT_FALSE(owners.admit("a-3", key(1), now));
}

// Ten participants of one process, 4096 ids each (issue 30): all of them together hold at most
// the total, and an id already held keeps working.
TEST(AgentOwners, AllParticipantsTogetherHoldAtMostTheTotal) {
  AgentOwnersConfig config;
  config.max_total_agents = 10000;
  AgentOwners owners(config);
  const auto now = Clock::now();
  int refused = 0;
  for (std::uint8_t p = 1; p <= 10; ++p) {
    for (int i = 0; i < 4096; ++i) refused += owners.admit(std::to_string(p) + "-" + std::to_string(i), key(p), now).has_value();
  }
  EXPECT_EQ(owners.agents(), 10000u);
  EXPECT_EQ(refused, 40960 - 10000);
  EXPECT_EQ(owners.refused().total(), std::uint64_t(refused));
  EXPECT_FALSE(owners.admit("1-0", key(1), now));
}

TEST(AgentOwners, AParticipantNamesAtMostItsShareOfReplyPartitions) {
  AgentOwners owners({16, 2, 60.0});
  EXPECT_TRUE(owners.admit_partition("p1", key(1)));
  EXPECT_TRUE(owners.admit_partition("p2", key(1)));
  EXPECT_TRUE(owners.admit_partition("p2", key(1)));  // open already
  EXPECT_FALSE(owners.admit_partition("p3", key(1)));
  EXPECT_TRUE(owners.admit_partition("q1", key(2)));
  owners.partition_closed("p1");
  EXPECT_TRUE(owners.admit_partition("p3", key(1)));
}

TEST(AgentOwners, IdleIdsExpireAndActiveOnesStay) {
  AgentOwners owners({16, 8, 10.0});
  const auto t0 = Clock::now();
  ASSERT_FALSE(owners.admit("quiet", key(1), t0));
  ASSERT_FALSE(owners.admit("busy", key(1), t0));
  ASSERT_FALSE(owners.admit("busy", key(1), t0 + std::chrono::seconds(8)));
  const std::vector<std::string> gone = owners.expire(t0 + std::chrono::seconds(12));
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], "quiet");
  EXPECT_TRUE(owners.owned_by("busy", key(1)));
}

TEST(AgentOwners, TenThousandIdsAreAllReturnedWhenTheirWriterLeaves) {
  AgentOwners owners({20000, 8, 60.0});
  const auto now = Clock::now();
  for (int i = 0; i < 10000; ++i) ASSERT_FALSE(owners.admit("flood-" + std::to_string(i), key(9), now));
  EXPECT_EQ(owners.agents(), 10000u);
  for (int i = 0; i < 10000; ++i) ASSERT_TRUE(owners.release("flood-" + std::to_string(i)));
  EXPECT_EQ(owners.agents(), 0u);
  EXPECT_EQ(owners.participants(), 0u);
}

}  // namespace
}  // namespace vbrl
