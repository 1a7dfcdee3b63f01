// test_resend_timer.cpp: docs/PROTOCOL.md's resend rule as resend_timer.h keeps it, over real
// DDS (domains 213 and 214, one per test: ctest may run them at once): the report or mission
// request left unanswered for resend_after_s is published again, the same message, and not
// again before another period has passed.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "robot_agent/link/agent_channel.h"
#include "common/wire_string.h"
#include "robot_agent/link/agent_link.h"
#include "robot_agent/link/resend_timer.h"
#include "tests/server_peer.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

using namespace std::chrono_literals;
using Clock = AgentLink::Clock;


struct Agent {
  explicit Agent(int domain) : channel(domain), server(domain, channel.reply_partition()) { channel.connect(5s, true); }
  AgentChannel channel;
  test::ServerPeer server;
  ResendTimer resend;
};

AgentLinkConfig config(AgentMode mode) { return {"robot-3", "", StateLayout::paper(), mode, 1.0, AgentBody::kSim, ""}; }

TEST(ResendTimer, TheReportInFlightIsSentAgainOncePerPeriodUntilAnswered) {
  Agent agent(213);
  AgentLink link(config(AgentMode::kEval));
  const Clock::time_point t0 = Clock::now();
  agent.channel.send(link.open(2, 21, t0));
  agent.channel.flush();
  std::vector<vbrl_msg_StateReport> reports;
  ASSERT_TRUE(agent.server.wait_reports(reports, 1));

  EXPECT_FALSE(agent.resend.resend_if_overdue(link, agent.channel, t0 + 900ms));
  EXPECT_TRUE(agent.resend.resend_if_overdue(link, agent.channel, t0 + 1s));
  agent.channel.flush();
  ASSERT_TRUE(agent.server.wait_reports(reports, 2)) << "the resend never arrived";
  EXPECT_EQ(reports[1].episode, 2u);
  EXPECT_EQ(reports[1].seq, 0u);
  EXPECT_EQ(reports[1].state, 21);
  EXPECT_FALSE(agent.resend.resend_if_overdue(link, agent.channel, t0 + 1500ms));  // its clock restarted
  EXPECT_TRUE(agent.resend.resend_if_overdue(link, agent.channel, t0 + 2s));
  EXPECT_EQ(agent.resend.resends(), 2);

  vbrl_msg_ActionCommand a{};
  to_wire(a.agent_id, "robot-3");
  a.episode = 2;
  a.seq = 0;
  a.action = 4;
  ASSERT_EQ(link.take_action(a).kind, AgentLink::Answered::kAction);
  EXPECT_FALSE(agent.resend.resend_if_overdue(link, agent.channel, t0 + 10s));  // answered: nothing to resend
  EXPECT_EQ(agent.resend.resends(), 2);
}

TEST(ResendTimer, AnUnansweredMissionRequestIsSentAgain) {
  Agent agent(214);
  AgentLink link(config(AgentMode::kLearn));
  const Clock::time_point t0 = Clock::now();
  agent.channel.send(link.request_mission(5, t0));
  agent.channel.flush();
  EXPECT_TRUE(agent.resend.resend_if_overdue(link, agent.channel, t0 + 1s));
  agent.channel.flush();
  std::vector<std::uint32_t> episodes;
  EXPECT_TRUE(test::wait_until([&] {
    agent.server.requests.take_each([&](const vbrl_msg_MissionRequest& r) { episodes.push_back(r.episode); });
    return episodes.size() >= 2;
  }));
  EXPECT_EQ(episodes, (std::vector<std::uint32_t>{5, 5}));
  EXPECT_EQ(agent.server.states.take_each([](const vbrl_msg_StateReport&) {}), 0) << "a report was sent instead of the request";
}

}  // namespace
}  // namespace vbrl
