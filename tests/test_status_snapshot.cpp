// test_status_snapshot.cpp: server/status_snapshot.h: one snapshot of a real Learner and real
// admission counts, rendered as qctl status's document, the ServerStatus sample and the
// progress line, which agree on every counter.
#include <gtest/gtest.h>

#include <spdlog/fmt/fmt.h>

#include <set>

#include "server/roles.h"
#include "server/agent_owners.h"
#include "server/status_snapshot.h"

namespace vbrl {
namespace {

StateMsg report(const std::string& id, std::uint32_t seq, long long state, double reward = 0, bool terminated = false) {
  StateMsg m;
  m.agent_id = id;
  m.episode = 1;
  m.seq = seq;
  m.state = state;
  m.reward = reward;
  m.terminated = terminated;
  return m;
}

dds::ParticipantKey key(std::uint8_t n) {
  dds::ParticipantKey k{};
  k[15] = n;
  return k;
}

// A learner that scored one goal and refused one report (a state beyond the layout's 319).
Learner learner_with_a_goal_and_a_refusal() {
  Learner learner{LearnerConfig{}};
  learner.on_state(report("robot-a", 0, 100));
  learner.on_state(report("robot-a", 1, 101, 1.0, true));
  learner.on_state(report("robot-b", 0, 319));
  return learner;
}

TEST(StatusSnapshot, RefusalsOfTheLearnerAndOfEachAdmissionPartAddUpByText) {
  const Learner learner = learner_with_a_goal_and_a_refusal();
  AgentOwners owners;
  const auto now = std::chrono::steady_clock::now();
  ASSERT_FALSE(owners.admit("robot-a", key(1), now));
  ASSERT_EQ(owners.admit("robot-a", key(2), now), AdmissionRefusal::kNotOwner);
  AdmissionCounts answer_path;
  answer_path.count(AdmissionRefusal::kNotOwner);  // a sender whose writer left
  answer_path.count(AdmissionRefusal::kUnknownMode);

  StatusSnapshot s = learner_status(learner, StatusDetail::kCounters);
  add_refusals(s, owners.refused());
  add_refusals(s, answer_path);
  s.control_refused = 2;

  const std::map<std::string, std::uint64_t> expected = {
      {"state out of range", 1}, {"agent id owned by another participant", 2}, {"unknown mode", 1}};
  EXPECT_EQ(s.rejected, expected);
  EXPECT_EQ(s.rejected_total, 4u);
  EXPECT_EQ(StatusMessage(s).sample.rejected, 6u);  // the sample counts refused control requests too
  EXPECT_NE(progress_detail(s).find("rejected 6"), std::string::npos) << progress_detail(s);
}

// Every field it always had, and "roles" (issue 29), which came beside them.
TEST(StatusSnapshot, QctlStatusHasTheFieldsItAlwaysHad) {
  const Learner learner = learner_with_a_goal_and_a_refusal();
  const nlohmann::json j = status_json(learner_status(learner, StatusDetail::kWithTable));
  std::set<std::string> fields;
  for (const auto& [name, value] : j.items()) fields.insert(name);
  const std::set<std::string> expected = {
      "abandoned_episodes", "agents", "agents_freed", "bodies", "config", "control_rate_limited", "control_refused", "control_wrong_topic",
      "duplicates",
      "episodes_at_stage", "epsilon", "eval_episodes", "eval_goals", "learn_episodes", "learn_goals",
      "learn_success_rate", "owned_agent_ids", "participants", "rejected", "rejected_total", "reply_partitions",
      "roles", "server_id", "stage", "stage_count", "stage_difficulty", "stage_success", "state_count", "state_layout",
      "table_hash", "updates", "wall_s"};
  EXPECT_EQ(fields, expected);
  EXPECT_EQ(j["state_layout"], learner.config().states.code());  // as every role's in "roles"
  EXPECT_EQ(j["table_hash"], learner.table().hash());
  EXPECT_EQ(j["config"], to_json(learner.config()));
  EXPECT_EQ(j["learn_episodes"], 1);
  EXPECT_EQ(j["learn_goals"], 1);
  EXPECT_EQ(j["learn_success_rate"], 1.0);
  EXPECT_EQ(j["rejected"], (nlohmann::json{{"state out of range", 1}}));
  EXPECT_EQ(j["bodies"]["sim"]["learn_goals"], 1);
  EXPECT_FALSE(j["bodies"].contains("other"));  // no body vbrl does not know came
}

TEST(StatusSnapshot, TheTableIsHashedOnlyWhenAsked) {
  const Learner learner{LearnerConfig{}};
  EXPECT_FALSE(learner_status(learner, StatusDetail::kCounters).table_hash);
  EXPECT_TRUE(learner_status(learner, StatusDetail::kCounters).config.is_null());
  EXPECT_EQ(learner_status(learner, StatusDetail::kWithTable).table_hash, learner.table().hash());
}

TEST(StatusSnapshot, TheSampleAndTheProgressLineShowTheSameCounters) {
  Learner learner = learner_with_a_goal_and_a_refusal();
  StateMsg real = report("robot-r", 0, 50);
  real.body = BodyKind::kReal;
  learner.on_state(real);
  StatusSnapshot s = learner_status(learner, StatusDetail::kCounters);
  s.reply_partitions = 3;
  const StatusMessage message(s);
  const vbrl_msg_ServerStatus& st = message.sample;
  EXPECT_EQ(st.learn_episodes, 1u);
  EXPECT_EQ(st.learn_goals, 1u);
  EXPECT_EQ(st.stage_count, 8u);  // the default LEM curriculum
  EXPECT_EQ(st.stage_success, 0.0);  // the goal came without a mission, so at no stage
  EXPECT_EQ(st.agents, 1u);  // robot-r: robot-a's record went with its episode, robot-b's refused start made none
  EXPECT_EQ(st.real_agents, 1u);
  EXPECT_EQ(st.state_layout, StateLayout::paper().code());
  EXPECT_EQ(st.state_count, 319u);
  EXPECT_EQ(progress_detail(s),
            "goals 1 success 100.0% | stage 0 of 0..7 d=0.00 stage-success 0% | epsilon " +
                fmt::format("{:.3f}", learner.epsilon()) +
                 " | eval episodes 0 goals 0 | agents 1 reply partitions 3 updates 1 rejected 1 | real robots 1 episodes 0 goals 0");
}

// Issue 29: every role is in the status, by name, with its own layout and counters; the
// fields outside `roles` stay the first role's, but agents and refusals count every role's.
TEST(StatusSnapshot, EveryRoleIsShownWithItsOwnLayoutAndCounters) {
  LearnerConfig keeper;
  keeper.states = StateLayout::rich();
  Roles roles{{{"shooter", LearnerConfig{}}, {"keeper", keeper}}};
  StateMsg bad;
  bad.agent_id = "k-0";
  bad.episode = 1;
  bad.state = -1;
  bad.layout = keeper.states.code();
  roles.learner(1).on_state(bad);  // refused: state out of range
  const StatusSnapshot s = roles_status(roles, StatusDetail::kWithTable);
  ASSERT_EQ(s.roles.size(), 2u);
  EXPECT_EQ(s.roles[1].name, "keeper");
  EXPECT_EQ(s.roles[1].state_layout, StateLayout::rich().code());
  EXPECT_EQ(s.state_layout, StateLayout::paper().code());
  EXPECT_EQ(s.rejected_total, 1u);
  const nlohmann::json doc = status_json(s);
  EXPECT_EQ(doc["roles"]["keeper"]["state_count"], StateLayout::rich().count());
  EXPECT_EQ(doc["roles"]["shooter"]["table_hash"], roles.learner(0).table().hash());
  const StatusMessage message(s);
  ASSERT_EQ(message.sample.roles._length, 2u);
  EXPECT_STREQ(message.sample.roles._buffer[1].name, "keeper");
  EXPECT_EQ(message.sample.roles._buffer[1].state_layout, StateLayout::rich().code());
}

}  // namespace
}  // namespace vbrl
