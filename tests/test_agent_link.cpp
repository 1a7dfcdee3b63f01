// test_agent_link.cpp: the agent's side of docs/PROTOCOL.md as AgentLink numbers and matches
// it: episodes and seq, the mission request and its answer, which actions answer the report
// in flight, the report an unusable answer ends the episode with, and when a message is
// overdue for a resend.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include "common/wire_string.h"
#include "robot_agent/link/agent_link.h"

namespace vbrl {
namespace {

using namespace std::chrono_literals;
using Clock = AgentLink::Clock;

AgentLinkConfig config(const std::string& id = "robot-1") {
  AgentLinkConfig c;
  c.agent_id = id;
  c.reply_partition = "vbrl/reply/test";
  c.mode = AgentMode::kEval;
  c.body = AgentBody::kReal;
  c.resend_after_s = 1.0;
  return c;
}

vbrl_msg_ActionCommand answer(const std::string& id, std::uint32_t episode, std::uint32_t seq, std::uint8_t action) {
  vbrl_msg_ActionCommand a{};
  to_wire(a.agent_id, id);
  a.episode = episode;
  a.seq = seq;
  a.action = action;
  return a;
}

ActionResult moved_to(int state) {
  ActionResult r;
  r.state = state;
  r.primitives = 4;
  return r;
}

TEST(AgentLink, OpenNumbersTheEpisodeAndStartsAtSeqZero) {
  AgentLink link(config());
  const vbrl_msg_StateReport& r = link.open(3, 17);
  EXPECT_EQ(from_wire(r.agent_id), "robot-1");
  EXPECT_EQ(from_wire(r.reply_partition), "vbrl/reply/test");
  EXPECT_EQ(r.episode, 3u);
  EXPECT_EQ(r.seq, 0u);
  EXPECT_EQ(r.state, 17);
  EXPECT_EQ(r.body, vbrl_msg_BODY_REAL);
  EXPECT_EQ(r.mode, vbrl_msg_MODE_EVAL);
  EXPECT_EQ(r.state_layout, StateLayout::paper().code());
  EXPECT_FALSE(r.terminated || r.truncated || r.capped);
  EXPECT_EQ(link.waiting(), AgentLink::Waiting::kAction);
}

TEST(AgentLink, EachReportAfterAnActionIsTheNextSeqWithItsResult) {
  AgentLink link(config());
  link.open(1, 5);
  ASSERT_EQ(link.take_action(answer("robot-1", 1, 0, 2)).kind, AgentLink::Answered::kAction);
  EXPECT_EQ(link.report(moved_to(6)).seq, 1u);
  ASSERT_EQ(link.take_action(answer("robot-1", 1, 1, 0)).kind, AgentLink::Answered::kAction);
  ActionResult goal = moved_to(9);
  goal.terminated = true;
  goal.reward = 1.0;
  const vbrl_msg_StateReport& r = link.report(goal);
  EXPECT_EQ(r.seq, 2u);
  EXPECT_EQ(r.state, 9);
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.primitives, 4u);
  EXPECT_EQ(link.waiting(), AgentLink::Waiting::kNothing);  // no action answers the last report
  EXPECT_EQ(link.open(2, 5).seq, 0u);                       // the next episode starts again at 0
  EXPECT_EQ(link.last_report().episode, 2u);
}

// The capped s -> s transition is what the server's deadlock rule reads (server/action_selection.h).
TEST(AgentLink, ACappedActionIsReportedAsCappedInTheSameState) {
  AgentLink link(config());
  link.open(1, 5);
  link.take_action(answer("robot-1", 1, 0, 8));
  ActionResult capped = moved_to(5);
  capped.capped = true;
  capped.primitives = 30;
  const vbrl_msg_StateReport& r = link.report(capped);
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.state, 5);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_EQ(r.primitives, 30u);
  EXPECT_EQ(link.waiting(), AgentLink::Waiting::kAction);
}

TEST(AgentLink, OnlyTheAnswerToTheReportInFlightIsTaken) {
  AgentLink link(config());
  link.open(4, 5);
  EXPECT_EQ(link.take_action(answer("robot-2", 4, 0, 1)).kind, AgentLink::Answered::kNotOurs);  // another agent's
  EXPECT_EQ(link.take_action(answer("robot-1", 3, 0, 1)).kind, AgentLink::Answered::kNotOurs);  // an old episode's
  EXPECT_EQ(link.take_action(answer("robot-1", 4, 1, 1)).kind, AgentLink::Answered::kNotOurs);  // a seq not sent
  const AgentLink::Taken t = link.take_action(answer("robot-1", 4, 0, 7));
  EXPECT_EQ(t.kind, AgentLink::Answered::kAction);
  EXPECT_EQ(t.action, 7);
  // The answer to a resend repeats the first: it is not taken twice.
  EXPECT_EQ(link.take_action(answer("robot-1", 4, 0, 7)).kind, AgentLink::Answered::kNotOurs);
  EXPECT_EQ(link.bad_actions(), 0u);
}

TEST(AgentLink, AnAnswerOutOfTheActionRangeIsCountedAndEndsTheEpisodeTruncated) {
  AgentLink link(config());
  link.open(2, 11);
  const AgentLink::Taken t = link.take_action(answer("robot-1", 2, 0, 9));
  EXPECT_EQ(t.kind, AgentLink::Answered::kOutOfRange);
  EXPECT_EQ(link.bad_actions(), 1u);
  const vbrl_msg_StateReport& end = link.end_episode();
  EXPECT_EQ(end.seq, 1u);
  EXPECT_EQ(end.state, 11);  // the last state seen
  EXPECT_TRUE(end.truncated);
  EXPECT_FALSE(end.terminated);
  EXPECT_EQ(end.reward, 0.0);
  EXPECT_EQ(link.waiting(), AgentLink::Waiting::kNothing);
}

TEST(AgentLink, AMissionAnswersOnlyTheRequestInFlightAndOnlyOnce) {
  AgentLinkConfig c = config();
  c.mode = AgentMode::kLearn;
  AgentLink link(c);
  const vbrl_msg_MissionRequest& q = link.request_mission(6);
  EXPECT_EQ(from_wire(q.agent_id), "robot-1");
  EXPECT_EQ(q.episode, 6u);
  EXPECT_EQ(link.waiting(), AgentLink::Waiting::kMission);
  vbrl_msg_Mission m{};
  to_wire(m.agent_id, "robot-1");
  m.episode = 5;  // a late answer to the last request
  m.robot_x = 40;
  m.robot_y = 60;
  m.robot_heading_deg = 90;
  m.ball_x = 100;
  m.ball_y = 120;
  EXPECT_FALSE(link.take_mission(m));
  to_wire(m.agent_id, "robot-2");
  m.episode = 6;
  EXPECT_FALSE(link.take_mission(m));
  to_wire(m.agent_id, "robot-1");
  const std::optional<StartConfig> start = link.take_mission(m);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->robot.x, 40);
  EXPECT_EQ(start->robot.y, 60);
  EXPECT_EQ(start->robot.heading_deg, 90);
  EXPECT_EQ(start->ball_x, 100);
  EXPECT_EQ(start->ball_y, 120);
  EXPECT_FALSE(link.take_mission(m));  // a repeated mission
  EXPECT_EQ(link.open(6, 3).mode, vbrl_msg_MODE_LEARN);
}

TEST(AgentLink, AMessageIsOverdueOnlyWhileUnansweredAfterTheResendPeriod) {
  AgentLink link(config());
  const Clock::time_point t0 = Clock::now();
  EXPECT_FALSE(link.overdue(t0 + 5s));  // nothing sent
  link.open(1, 5, t0);
  EXPECT_FALSE(link.overdue(t0 + 999ms));
  EXPECT_TRUE(link.overdue(t0 + 1s));
  link.resent(t0 + 1s);  // the resend's clock starts again
  EXPECT_FALSE(link.overdue(t0 + 1500ms));
  EXPECT_TRUE(link.overdue(t0 + 2s));
  link.take_action(answer("robot-1", 1, 0, 3));
  EXPECT_FALSE(link.overdue(t0 + 10s));  // answered
  link.report(moved_to(6), t0 + 10s);
  EXPECT_TRUE(link.overdue(t0 + 11s));
  link.request_mission(2, t0 + 20s);
  EXPECT_FALSE(link.overdue(t0 + 20500ms));
  EXPECT_TRUE(link.overdue(t0 + 21s));
}

TEST(AgentLink, AnAgentIdMustHaveOneTo63Characters) {
  EXPECT_THROW(AgentLink{config("")}, std::invalid_argument);
  EXPECT_THROW(AgentLink{config(std::string(64, 'a'))}, std::invalid_argument);
  EXPECT_NO_THROW(AgentLink{config(std::string(63, 'a'))});
}

}  // namespace
}  // namespace vbrl
