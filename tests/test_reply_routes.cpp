// test_reply_routes.cpp: server/reply_routes.h over real DDS (domain 176): the default route,
// a writer per valid partition opened once, refusals counted (a bad name, the server's limit,
// a participant's share), unused writers retired, and an answer delivered only in its own
// partition, once flushed.
#include <gtest/gtest.h>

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
  const auto* to_a = routes.route("agents-a", key(1), now, &why);
  ASSERT_TRUE(routes.route("agents-b", key(1), now, &why));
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

}  // namespace
}  // namespace vbrl
