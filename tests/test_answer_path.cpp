// test_answer_path.cpp: server/answer_path.h over real DDS (domain 179): a real Learner, owners,
// routes and release behind the answer path, and agents as participants of their own. An
// opening report is answered; a report refused at admission (unknown mode, another
// participant's id, rate limit) is counted there and never reaches the Learner; an agent
// whose writer leaves is freed; once stopped, nothing is answered.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/roles.h"
#include "server/answer_path.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

constexpr int kDomain = 179;
using namespace std::chrono_literals;

vbrl_msg_StateReport opening(const char* id) {
  vbrl_msg_StateReport r{};
  to_wire(r.agent_id, id);
  r.episode = 1;
  r.seq = 0;
  r.state = 10;
  r.mode = vbrl_msg_MODE_LEARN;
  r.state_layout = StateLayout::paper().code();
  r.body = vbrl_msg_BODY_SIM;
  return r;
}

// An agent process: a participant with a report writer and an action reader.
struct Agent {
  Agent() : participant(kDomain) {}
  void send(const vbrl_msg_StateReport& r) { reports->write(r); }
  dds::Participant participant;
  std::unique_ptr<dds::Writer<vbrl_msg_StateReport>> reports =
      std::make_unique<dds::Writer<vbrl_msg_StateReport>>(participant, topics::kState, topics::control_loop_qos());
  std::atomic<int> actions{0};
  std::atomic<int> last_action{-1};
  dds::Reader<vbrl_msg_ActionCommand> action_reader{participant, topics::kAction, topics::control_loop_qos(),
                                                    [this](const vbrl_msg_ActionCommand& a) {
                                                      last_action = a.action;
                                                      ++actions;
                                                    }};
};

struct AnswerPathOverDds : ::testing::Test {
  AgentOwnersConfig owner_config() {
    AgentOwnersConfig c;
    c.off_protocol_burst = 1.0;
    c.off_protocol_per_s = 0.001;
    return c;
  }
  // Under the learner's mutex, as every part reads them.
  template <typename F>
  auto locked(F&& f) {
    std::lock_guard lock(mutex);
    return f();
  }
  void wait_matched(Agent& agent) {
    ASSERT_TRUE(test::wait_until([&] { return agent.action_reader.matched() > 0 && agent.reports->matched() > 0; }));
  }
  dds::Participant participant{kDomain};
  std::mutex mutex;
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  AgentOwners owners{owner_config()};
  ReplyRoutes routes{participant, owners, 4};
  AgentRelease release{owners, roles};
  AnswerPath answers{participant, mutex, roles, owners, routes, release};
};

TEST_F(AnswerPathOverDds, AnOpeningReportIsAnsweredWithAnAction) {
  Agent agent;
  wait_matched(agent);
  agent.send(opening("robot-0"));
  ASSERT_TRUE(test::wait_until([&] { return agent.actions > 0; }));
  EXPECT_GE(agent.last_action, 0);
  EXPECT_LT(agent.last_action, kNumActions);
  EXPECT_EQ(locked([&] { return learner.agent_count(); }), 1u);
  EXPECT_EQ(locked([&] { return owners.agents(); }), 1u);
}

TEST_F(AnswerPathOverDds, AReportOfAnUnknownModeIsRefusedBeforeTheLearner) {
  Agent agent;
  wait_matched(agent);
  vbrl_msg_StateReport r = opening("robot-0");
  r.mode = 7;
  agent.send(r);
  ASSERT_TRUE(test::wait_until([&] { return locked([&] { return answers.refused().total(); }) == 1; }));
  EXPECT_EQ(locked([&] { return answers.refused().by_reason().count(AdmissionRefusal::kUnknownMode); }), 1u);
  EXPECT_EQ(locked([&] { return learner.rejected_total() + learner.agent_count(); }), 0u);
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(agent.actions, 0);
}

TEST_F(AnswerPathOverDds, AnotherParticipantsReportUnderAnOwnedIdIsRefusedByTheOwners) {
  Agent owner, intruder;
  wait_matched(owner);
  wait_matched(intruder);
  owner.send(opening("robot-0"));
  ASSERT_TRUE(test::wait_until([&] { return owner.actions > 0; }));
  vbrl_msg_StateReport forged = opening("robot-0");
  forged.episode = 2;  // would abandon the owner's episode
  intruder.send(forged);
  ASSERT_TRUE(test::wait_until([&] { return locked([&] { return owners.refused().total(); }) == 1; }));
  EXPECT_EQ(locked([&] { return owners.refused().by_reason().count(AdmissionRefusal::kNotOwner); }), 1u);
  EXPECT_EQ(locked([&] { return learner.abandoned_episodes() + learner.rejected_total(); }), 0u);
}

TEST_F(AnswerPathOverDds, OffProtocolReportsBeyondTheBudgetAreRefused) {
  Agent agent;
  wait_matched(agent);
  agent.send(opening("robot-0"));
  ASSERT_TRUE(test::wait_until([&] { return agent.actions == 1; }));
  vbrl_msg_StateReport restart = opening("robot-0");
  restart.episode = 2;  // a new episode while one is open: off-protocol, one token
  agent.send(restart);
  ASSERT_TRUE(test::wait_until([&] { return agent.actions == 2; }));
  restart.episode = 3;  // the bucket is empty now
  agent.send(restart);
  ASSERT_TRUE(test::wait_until([&] { return locked([&] { return owners.refused().total(); }) == 1; }));
  EXPECT_EQ(locked([&] { return owners.refused().by_reason().count(AdmissionRefusal::kRateLimited); }), 1u);
  EXPECT_EQ(locked([&] { return learner.abandoned_episodes(); }), 1u);  // episode 1, by the restart that was taken
}

TEST_F(AnswerPathOverDds, AnAgentWhoseWriterLeavesIsFreed) {
  Agent agent;
  wait_matched(agent);
  agent.send(opening("robot-0"));
  ASSERT_TRUE(test::wait_until([&] { return agent.actions > 0; }));
  agent.reports.reset();
  ASSERT_TRUE(test::wait_until([&] { return locked([&] { return release.freed(); }) == 1; }));
  EXPECT_EQ(locked([&] { return owners.agents() + learner.agent_count(); }), 0u);
}

TEST_F(AnswerPathOverDds, OnceStoppedNothingIsAnswered) {
  Agent agent;
  wait_matched(agent);
  answers.stop();
  answers.stop();  // idempotent
  agent.send(opening("robot-0"));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(agent.actions, 0);
  EXPECT_EQ(locked([&] { return learner.agent_count(); }), 0u);
}

}  // namespace
}  // namespace vbrl
