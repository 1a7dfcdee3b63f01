// test_mission_service.cpp: server/mission_service.h over real DDS (domain 181): a request is
// answered with a mission of the curriculum, a resend at the same stage, and a request
// under another participant's id is refused by the owners and answered with nothing; a mission
// goes only to the reply partition its request names, or the default one when it names none
// (domain 151), and a request naming a partition only another participant reads is refused and
// counted, the curriculum and table untouched (domain 152).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/roles.h"
#include "server/mission_service.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

constexpr int kDomain = 181;
using namespace std::chrono_literals;

vbrl_msg_MissionRequest request(const char* id, std::uint32_t episode) {
  vbrl_msg_MissionRequest m{};
  to_wire(m.agent_id, id);
  m.episode = episode;
  return m;
}

// An agent process: a participant with a request writer and a mission reader in `partition`.
struct Agent {
  explicit Agent(int domain = kDomain, const std::string& partition = {})
      : participant(domain),
        mission_reader{participant, topics::kMission, topics::control_loop_qos(),
                       [this](const vbrl_msg_Mission& m) {
                         std::lock_guard lock(mutex);
                         missions.push_back(m);
                       },
                       partition} {}
  std::vector<vbrl_msg_Mission> heard() {
    std::lock_guard lock(mutex);
    return missions;
  }
  dds::Participant participant;
  dds::Writer<vbrl_msg_MissionRequest> requests{participant, topics::kMissionRequest, topics::control_loop_qos()};
  std::mutex mutex;
  std::vector<vbrl_msg_Mission> missions;
  dds::Reader<vbrl_msg_Mission> mission_reader;
};

vbrl_msg_MissionRequest request_in(const char* id, std::uint32_t episode, const std::string& partition) {
  vbrl_msg_MissionRequest m = request(id, episode);
  to_wire(m.reply_partition, partition);
  return m;
}

// qserver's mission side on a domain of its own.
struct MissionServer {
  explicit MissionServer(int domain) : participant(domain) {}
  void wait_matched(Agent& agent) {
    ASSERT_TRUE(test::wait_until([&] { return agent.requests.matched() > 0; }));
  }
  std::uint64_t refused(AdmissionRefusal why) {
    std::lock_guard lock(mutex);
    const auto& by = routes.refused().by_reason();
    return by.count(why) ? by.at(why) : 0;
  }
  dds::Participant participant;
  std::mutex mutex;
  Roles roles{{{"shooter", LearnerConfig{}}}};
  AgentOwners owners;
  ReplyRoutes routes{participant, owners, 4};
  AgentRelease release{owners, roles};
  AnswerPath answers{participant, mutex, roles, owners, routes, release};
  MissionService missions{participant, mutex, roles, owners, routes, release, answers};
};

struct MissionServiceOverDds : ::testing::Test {
  void wait_matched(Agent& agent) {
    ASSERT_TRUE(test::wait_until([&] { return agent.requests.matched() > 0 && agent.mission_reader.matched() > 0; }));
  }
  dds::Participant participant{kDomain};
  std::mutex mutex;
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  AgentOwners owners;
  ReplyRoutes routes{participant, owners, 4};
  AgentRelease release{owners, roles};
  AnswerPath answers{participant, mutex, roles, owners, routes, release};
  MissionService missions{participant, mutex, roles, owners, routes, release, answers};
};

TEST_F(MissionServiceOverDds, ARequestIsAnsweredWithAMissionAndAResendAtTheSameStage) {
  Agent agent;
  wait_matched(agent);
  agent.requests.write(request("robot-0", 1));
  ASSERT_TRUE(test::wait_until([&] { return agent.heard().size() == 1; }));
  agent.requests.write(request("robot-0", 1));
  ASSERT_TRUE(test::wait_until([&] { return agent.heard().size() == 2; }));
  const std::vector<vbrl_msg_Mission> heard = agent.heard();
  EXPECT_EQ(heard[0].episode, 1u);
  EXPECT_EQ(heard[0].stage, 0u);
  EXPECT_EQ(heard[1].episode, 1u);
  EXPECT_EQ(heard[0].stage, heard[1].stage);  // a resend is granted the same stage
  EXPECT_EQ(heard[0].difficulty, heard[1].difficulty);
  std::lock_guard lock(mutex);
  EXPECT_EQ(owners.agents(), 1u);
}

TEST_F(MissionServiceOverDds, ARequestUnderAnotherParticipantsIdIsRefused) {
  Agent owner, intruder;
  wait_matched(owner);
  wait_matched(intruder);
  owner.requests.write(request("robot-0", 1));
  ASSERT_TRUE(test::wait_until([&] { return owner.heard().size() == 1; }));
  intruder.requests.write(request("robot-0", 2));
  ASSERT_TRUE(test::wait_until([&] {
    std::lock_guard lock(mutex);
    return owners.refused().total() == 1;
  }));
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(intruder.heard().size() <= 1);  // at most the owner's mission, which any reader of the topic sees
  for (const vbrl_msg_Mission& m : intruder.heard()) EXPECT_EQ(m.episode, 1u);
  std::lock_guard lock(mutex);
  EXPECT_EQ(owners.refused().by_reason().count(AdmissionRefusal::kNotOwner), 1u);
  EXPECT_EQ(learner.rejected_total(), 0u);
}

TEST_F(MissionServiceOverDds, ARequestTheLearnerRefusesIsCountedThere) {
  Agent agent;
  wait_matched(agent);
  agent.requests.write(request("robot-0", 0));  // episodes count from 1
  ASSERT_TRUE(test::wait_until([&] {
    std::lock_guard lock(mutex);
    return learner.rejected_total() == 1;
  }));
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(agent.heard().empty());
  std::lock_guard lock(mutex);
  EXPECT_EQ(learner.rejected().count(RejectReason::kBadEpisode), 1u);
}

TEST(MissionPartitions, AMissionGoesOnlyToThePartitionItsRequestNames) {
  constexpr int kOwnDomain = 151;
  MissionServer server(kOwnDomain);
  Agent a(kOwnDomain, "vbrl-host-1"), other(kOwnDomain, "vbrl-host-2"), old_client(kOwnDomain);
  for (Agent* agent : {&a, &other, &old_client}) server.wait_matched(*agent);
  a.requests.write(request_in("robot-a", 1, "vbrl-host-1"));
  ASSERT_TRUE(test::wait_until([&] { return a.heard().size() == 1; }));
  old_client.requests.write(request("robot-old", 1));  // names no partition: the default one, as before the field
  ASSERT_TRUE(test::wait_until([&] { return old_client.heard().size() == 1; }));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(std::string(old_client.heard()[0].agent_id), "robot-old") << "the default partition heard robot-a's mission";
  EXPECT_TRUE(other.heard().empty()) << "another process's partition heard a mission";
  EXPECT_EQ(a.heard().size(), 1u);
}

TEST(MissionPartitions, ARequestNamingAPartitionOnlyAnotherReadsIsRefused) {
  constexpr int kOwnDomain = 152;
  MissionServer server(kOwnDomain);
  const std::string victims = "vbrl-reply-robot8-host-8";
  Agent victim(kOwnDomain, victims), attacker(kOwnDomain, "vbrl-reply-robot7-host-7");
  server.wait_matched(victim);
  server.wait_matched(attacker);
  victim.requests.write(request_in("robot8-0", 1, victims));
  ASSERT_TRUE(test::wait_until([&] { return victim.heard().size() == 1; }));
  const std::uint64_t hash = [&] {
    std::lock_guard lock(server.mutex);
    return server.roles.first().table().hash();
  }();
  for (std::uint32_t episode = 1; episode <= 5; ++episode) attacker.requests.write(request_in("robot7-0", episode, victims));
  ASSERT_TRUE(test::wait_until([&] { return server.refused(AdmissionRefusal::kReplyPartitionNotSenders) == 5; }));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(victim.heard().size(), 1u) << "the attacker's missions reached the victim's partition";
  EXPECT_TRUE(attacker.heard().empty());
  victim.requests.write(request_in("robot8-0", 2, victims));
  EXPECT_TRUE(test::wait_until([&] { return victim.heard().size() == 2; })) << "the victim is still answered";
  std::lock_guard lock(server.mutex);
  EXPECT_EQ(server.roles.first().table().hash(), hash);
  EXPECT_EQ(server.roles.first().rejected_total(), 0u);
}

}  // namespace
}  // namespace vbrl
