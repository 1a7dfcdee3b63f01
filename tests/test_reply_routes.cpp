// test_reply_routes.cpp: server/reply_routes.h over real DDS (domain 176): the default route,
// a writer per valid partition opened once, refusals counted (a bad name, the server's limit,
// a participant's share), unused writers retired, an answer delivered only in its own
// partition, once flushed, and a partition whose writer reaches only other participants' readers
// refused (domain 150), for actions and missions alike.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/reply_routes.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

constexpr int kDomain = 176;
using Clock = std::chrono::steady_clock;

dds::ParticipantKey key(std::uint8_t n) {
  dds::ParticipantKey k{};
  k[15] = n;
  return k;
}

// The key the server sees for `p`'s writers and readers (its participant GUID).
dds::ParticipantKey key_of(const dds::Participant& p) {
  dds_guid_t guid;
  dds::check(dds_get_guid(p.get(), &guid), "dds_get_guid");
  dds::ParticipantKey k;
  static_assert(sizeof guid == sizeof k);
  std::memcpy(k.data(), &guid, k.size());
  return k;
}

struct ReplyRoutesOverDds : ::testing::Test {
  dds::Participant participant{kDomain};
  AgentOwners owners;
  Clock::time_point now = Clock::now();
  AdmissionRefusal why{};
};

TEST_F(ReplyRoutesOverDds, TheEmptyNameIsTheDefaultWriterAndANamedOneOpensOnce) {
  ReplyRoutes routes(participant, owners, 4);
  const auto* default_writer = routes.route("", key(1), now, &why);
  ASSERT_NE(default_writer, nullptr);
  EXPECT_EQ(routes.route("", key(2), now, &why), default_writer);
  const auto* named = routes.route("agents-a", key(1), now, &why);
  ASSERT_NE(named, nullptr);
  EXPECT_NE(named, default_writer);
  EXPECT_EQ(routes.route("agents-a", key(1), now, &why), named);
  EXPECT_EQ(routes.open(), 1u);
  EXPECT_EQ(routes.refused().total(), 0u);
}

TEST_F(ReplyRoutesOverDds, AnInvalidNameIsRefusedAndCounted) {
  ReplyRoutes routes(participant, owners, 4);
  EXPECT_EQ(routes.route("agents-*", key(1), now, &why), nullptr);
  EXPECT_EQ(why, AdmissionRefusal::kBadReplyPartition);
  EXPECT_EQ(routes.route(std::string(64, 'p'), key(1), now, &why), nullptr);  // longer than the wire's string<63>
  EXPECT_EQ(routes.refused().by_reason().at(AdmissionRefusal::kBadReplyPartition), 2u);
  EXPECT_EQ(routes.open(), 0u);
}

TEST_F(ReplyRoutesOverDds, BeyondTheLimitARouteIsRefusedUntilAnUnusedOneIsRetired) {
  ReplyRoutes routes(participant, owners, 2);
  ASSERT_TRUE(routes.route("p-1", key(1), now, &why));
  ASSERT_TRUE(routes.route("p-2", key(2), now, &why));
  EXPECT_EQ(routes.route("p-3", key(3), now, &why), nullptr);  // the two are in use (less than 1 s old)
  EXPECT_EQ(why, AdmissionRefusal::kReplyPartitionLimit);
  EXPECT_EQ(routes.refused().total(), 1u);
  // No reader has matched either writer: after 1 s unused they are retired to make room.
  const auto later = now + std::chrono::seconds(2);
  ASSERT_TRUE(routes.route("p-3", key(3), later, &why));
  EXPECT_EQ(routes.open(), 1u);
  EXPECT_EQ(routes.take_retired().size(), 2u);
  EXPECT_TRUE(routes.take_retired().empty());
}

TEST_F(ReplyRoutesOverDds, AWriterWithALiveReaderIsNotRetired) {
  ReplyRoutes routes(participant, owners, 4);
  ASSERT_TRUE(routes.route("kept", key(1), now, &why));
  ASSERT_TRUE(routes.route("unused", key(1), now, &why));
  dds::Participant agents(kDomain);
  dds::Reader<vbrl_msg_ActionCommand> reader(agents, topics::kAction, topics::control_loop_qos(), {}, "kept");
  ASSERT_TRUE(test::wait_until([&] { return reader.matched() > 0; }));
  routes.prune(10.0, now + std::chrono::seconds(60));
  EXPECT_EQ(routes.open(), 1u);
  EXPECT_EQ(routes.take_retired().size(), 1u);
  EXPECT_EQ(owners.participants(), 1u);  // the retired partition's share is given back, the kept one's held
}

TEST_F(ReplyRoutesOverDds, AParticipantBeyondItsShareIsRefused) {
  AgentOwnersConfig c;
  c.max_partitions = 1;
  AgentOwners limited(c);
  ReplyRoutes routes(participant, limited, 8);
  ASSERT_TRUE(routes.route("mine", key(1), now, &why));
  EXPECT_EQ(routes.route("another", key(1), now, &why), nullptr);
  EXPECT_EQ(why, AdmissionRefusal::kReplyPartitionLimit);
  EXPECT_TRUE(routes.route("another", key(2), now, &why));  // another participant's share is its own
}

TEST_F(ReplyRoutesOverDds, AnAnswerReachesOnlyTheReaderOfItsPartitionOnceFlushed) {
  ReplyRoutes routes(participant, owners, 4);
  dds::Participant agents(kDomain);
  std::atomic<int> heard_a{0}, heard_b{0};
  dds::Reader<vbrl_msg_ActionCommand> a(agents, topics::kAction, topics::control_loop_qos(),
                                        [&](const vbrl_msg_ActionCommand&) { ++heard_a; }, "agents-a");
  dds::Reader<vbrl_msg_ActionCommand> b(agents, topics::kAction, topics::control_loop_qos(),
                                        [&](const vbrl_msg_ActionCommand&) { ++heard_b; }, "agents-b");
  const auto* to_a = routes.route("agents-a", key_of(agents), now, &why);
  ASSERT_TRUE(routes.route("agents-b", key_of(agents), now, &why));
  ASSERT_TRUE(test::wait_until([&] { return a.matched() > 0 && b.matched() > 0; }));
  EXPECT_FALSE(routes.flush());  // nothing written yet
  vbrl_msg_ActionCommand command{};
  to_wire(command.agent_id, std::string("robot-0"));
  command.episode = 1;
  command.action = 4;
  routes.write_batched(to_a, command);
  routes.write_batched(to_a, command);  // one writer, flushed once
  EXPECT_TRUE(routes.flush());
  EXPECT_FALSE(routes.flush());
  EXPECT_TRUE(test::wait_until([&] { return heard_a >= 1; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(heard_b, 0);
}

// Robot 8's process reads its partition; robot 7 names it in its own reports and mission
// requests, so that its answers would go to robot 8's readers: refused and counted, while
// robot 8 is answered there, and robot 7 in a partition it reads itself, or that no one reads.
TEST(ReplyRoutesOwnership, APartitionReadOnlyByOthersIsRefusedForActionsAndMissions) {
  constexpr int kOwnDomain = 150;
  dds::Participant server(kOwnDomain), robot8(kOwnDomain), robot7(kOwnDomain);
  AgentOwners owners;
  ReplyRoutes routes(server, owners, 8);
  const auto now = Clock::now();
  AdmissionRefusal why{};
  const std::string p8 = "vbrl-reply-robot8-host-8", p7 = "vbrl-reply-robot7-host-7";
  dds::Reader<vbrl_msg_ActionCommand> actions8(robot8, topics::kAction, topics::control_loop_qos(), {}, p8);
  dds::Reader<vbrl_msg_Mission> missions8(robot8, topics::kMission, topics::control_loop_qos(), {}, p8);
  dds::Reader<vbrl_msg_ActionCommand> actions7(robot7, topics::kAction, topics::control_loop_qos(), {}, p7);
  ASSERT_TRUE(routes.route(p8, key_of(robot8), now, &why));
  ASSERT_TRUE(routes.mission_route(p8, key_of(robot8), now, &why));
  ASSERT_TRUE(test::wait_until([&] { return actions8.matched() > 0 && missions8.matched() > 0; }));

  EXPECT_EQ(routes.route(p8, key_of(robot7), now, &why), nullptr);
  EXPECT_EQ(why, AdmissionRefusal::kReplyPartitionNotSenders);
  why = {};
  EXPECT_EQ(routes.mission_route(p8, key_of(robot7), now, &why), nullptr);
  EXPECT_EQ(why, AdmissionRefusal::kReplyPartitionNotSenders);
  EXPECT_EQ(routes.refused().by_reason().at(AdmissionRefusal::kReplyPartitionNotSenders), 2u);

  EXPECT_TRUE(routes.route(p8, key_of(robot8), now, &why)) << "the owner of the partition is still answered there";
  EXPECT_TRUE(routes.route(p7, key_of(robot7), now, &why)) << "robot 7 is answered where it reads";
  EXPECT_TRUE(routes.route("vbrl-reply-robot7-unread", key_of(robot7), now, &why)) << "a partition no one reads reaches no one";
  EXPECT_TRUE(routes.route("", key_of(robot7), now, &why)) << "the default partition is no identity's";
  EXPECT_EQ(routes.refused().total(), 2u);
}

}  // namespace
}  // namespace vbrl
