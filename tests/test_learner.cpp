// test_learner.cpp: the server's step protocol: updates, evaluation, bad input, resends.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "common/random_draws.h"
#include "server/learner.h"

namespace vbrl {

StateMsg report(std::uint32_t episode, std::uint32_t seq, int state, double reward = 0, bool terminated = false) {
  StateMsg m;
  m.agent_id = "robot-a";
  m.episode = episode;
  m.seq = seq;
  m.state = state;
  m.reward = reward;
  m.terminated = terminated;
  m.primitives = 5;
  return m;
}

TEST(Learner, AGoalUpdatesTheStepThatScoredIt) {
  LearnerConfig cfg;
  cfg.alpha = 0.5;
  Learner l(cfg);
  ASSERT_TRUE(l.on_mission_request("robot-a", 1, nullptr));
  const Answer first = l.on_state(report(1, 0, 100));
  ASSERT_TRUE(first.action);
  const Answer last = l.on_state(report(1, 1, 101, 1.0, true));
  EXPECT_FALSE(last.action);
  EXPECT_DOUBLE_EQ(l.table().value(100, *first.action), 0.5);  // 0.5 * (1 + 0)
  EXPECT_EQ(l.learn_episodes(), 1u);
  EXPECT_EQ(l.learn_goals(), 1u);
  const auto eps = l.drain_finished();
  ASSERT_EQ(eps.size(), 1u);
  EXPECT_TRUE(eps[0].goal);
  EXPECT_EQ(eps[0].stage, 0);
  EXPECT_EQ(eps[0].primitives, 5u);
}

// Optimistic initial values: every Q(s, a) starts at initial_q, a terminal step without a goal
// pulls its own value down from there, and a start outside [0, 1 / (1 - gamma)] is refused.
TEST(Learner, StartsFromTheInitialValueAndLearnsDownFromIt) {
  LearnerConfig cfg;
  cfg.alpha = 0.5;
  cfg.initial_q = 0.3;
  Learner l(cfg);
  EXPECT_EQ(l.table().value(0, 0), 0.3);
  EXPECT_EQ(l.table().value(318, 8), 0.3);
  ASSERT_TRUE(l.on_mission_request("robot-a", 1, nullptr));
  const Answer first = l.on_state(report(1, 0, 100));
  ASSERT_TRUE(first.action);
  l.on_state(report(1, 1, 101, 0.0, true));  // ball or robot out: reward 0, no bootstrap
  EXPECT_DOUBLE_EQ(l.table().value(100, *first.action), 0.15);  // 0.5 * 0.3 + 0.5 * 0
  cfg.initial_q = 1.0 / (1.0 - cfg.gamma) + 0.1;
  EXPECT_THROW(Learner{cfg}, std::invalid_argument);
  cfg.initial_q = -0.1;
  EXPECT_THROW(Learner{cfg}, std::invalid_argument);
}

// The out reward: a step that ends the episode without a goal (ball or robot out) is
// rewarded out_reward; a goal keeps its 1, a truncation its bootstrap; outside [-1, 0] refused.
TEST(Learner, AnEpisodeEndedWithoutAGoalIsRewardedTheOutReward) {
  LearnerConfig cfg;
  cfg.alpha = 0.5;
  cfg.out_reward = -0.4;
  Learner l(cfg);
  ASSERT_TRUE(l.on_mission_request("robot-a", 1, nullptr));
  const Answer first = l.on_state(report(1, 0, 100));
  ASSERT_TRUE(first.action);
  l.on_state(report(1, 1, 101, 0.0, true));
  EXPECT_DOUBLE_EQ(l.table().value(100, *first.action), -0.2);  // 0.5 * (-0.4 + 0)
  ASSERT_TRUE(l.on_mission_request("robot-a", 2, nullptr));
  const Answer second = l.on_state(report(2, 0, 200));
  ASSERT_TRUE(second.action);
  l.on_state(report(2, 1, 201, 1.0, true));
  EXPECT_DOUBLE_EQ(l.table().value(200, *second.action), 0.5);  // a goal: 0.5 * (1 + 0)
  EXPECT_EQ(to_json(cfg)["out_reward"], -0.4);
  EXPECT_FALSE(to_json(LearnerConfig{}).contains("out_reward"));  // the paper's document is unchanged
  cfg.out_reward = 0.1;
  EXPECT_THROW(Learner{cfg}, std::invalid_argument);
  cfg.out_reward = -1.5;
  EXPECT_THROW(Learner{cfg}, std::invalid_argument);
}

TEST(Learner, EvaluationLearnsNothing) {
  Learner l(LearnerConfig{});
  const std::uint64_t before = l.table().hash();
  StateMsg m = report(1, 0, 100);
  m.mode = Mode::kEval;
  ASSERT_TRUE(l.on_state(m).action);
  m = report(1, 1, 5, 1.0, true);
  m.mode = Mode::kEval;
  l.on_state(m);
  EXPECT_EQ(l.table().hash(), before);
  EXPECT_EQ(l.eval_episodes(), 1u);
  EXPECT_EQ(l.learn_episodes(), 0u);
}

TEST(Learner, BadReportsAreRejectedCountedAndLeaveTheTableAlone) {
  Learner l(LearnerConfig{});
  l.on_state(report(1, 0, 10));
  const std::uint64_t before = l.table().hash();
  EXPECT_EQ(l.on_state(report(1, 1, 319)).rejected, RejectReason::kStateOutOfRange);
  EXPECT_EQ(l.on_state(report(1, 1, -4)).rejected, RejectReason::kStateOutOfRange);
  EXPECT_EQ(l.on_state(report(1, 1, 10, std::numeric_limits<double>::quiet_NaN())).rejected, RejectReason::kNonFiniteReward);
  EXPECT_EQ(l.on_state(report(1, 1, 10, 7.0)).rejected, RejectReason::kRewardOutOfRange);
  StateMsg both = report(1, 1, 10, 0.0, true);
  both.truncated = true;
  EXPECT_EQ(l.on_state(both).rejected, RejectReason::kTerminatedAndTruncated);
  EXPECT_EQ(l.on_state(report(1, 5, 10)).rejected, RejectReason::kOutOfOrderSeq);
  StateMsg nobody = report(1, 0, 10);
  nobody.agent_id.clear();
  EXPECT_EQ(l.on_state(nobody).rejected, RejectReason::kEmptyAgentId);
  EXPECT_EQ(l.rejected_total(), 7u);
  EXPECT_EQ(l.table().hash(), before);
  EXPECT_TRUE(l.on_state(report(1, 1, 11)).action);  // the agent carries on afterwards
}

TEST(Learner, ASeqZeroMidEpisodeIsRefusedNotARestart) {
  Learner l(LearnerConfig{});
  ASSERT_TRUE(l.on_state(report(1, 0, 10)).action);
  ASSERT_TRUE(l.on_state(report(1, 1, 11)).action);
  ASSERT_TRUE(l.on_state(report(1, 2, 12)).action);
  EXPECT_EQ(l.on_state(report(1, 0, 40)).rejected, RejectReason::kOutOfOrderSeq);
  EXPECT_TRUE(l.on_state(report(1, 3, 13)).action);  // the episode goes on where it was
  EXPECT_EQ(l.updates(), 3u);
}

// What qserver's per-agent rate limit spares: the report the protocol has the agent send next.
TEST(Learner, FollowsProtocolIsTheNextReportOnly) {
  Learner l(LearnerConfig{});
  EXPECT_TRUE(l.follows_protocol(report(1, 0, 10)));   // a new agent opens an episode
  EXPECT_FALSE(l.follows_protocol(report(1, 3, 10)));  // ... not mid-episode
  ASSERT_TRUE(l.on_state(report(1, 0, 10)).action);
  EXPECT_TRUE(l.follows_protocol(report(1, 1, 11)));   // seq + 1 after the answer
  EXPECT_FALSE(l.follows_protocol(report(1, 0, 10)));  // a resend of seq 0
  EXPECT_FALSE(l.follows_protocol(report(2, 0, 10)));  // a restart in another episode
  EXPECT_FALSE(l.follows_protocol(report(1, 2, 10)));  // a seq skipped
  ASSERT_FALSE(l.on_state(report(1, 1, 11, 1.0, true)).action);  // a goal ends it
  EXPECT_TRUE(l.follows_protocol(report(2, 0, 10)));   // the next episode opens
  EXPECT_FALSE(l.follows_protocol(report(1, 2, 10)));
}

TEST(Learner, EpisodeNumbersAndAgentIdsOutsideTheProtocolAreRefused) {
  Learner l(LearnerConfig{});
  EXPECT_EQ(l.on_state(report(0, 0, 10)).rejected, RejectReason::kBadEpisode);
  EXPECT_EQ(l.on_state(report(std::numeric_limits<std::uint32_t>::max(), 0, 10)).rejected, RejectReason::kBadEpisode);
  for (const std::string& id : {std::string("robot\n-a"), std::string("robot a"), std::string("r\x1b[31m"), std::string(64, 'x')}) {
    StateMsg m = report(1, 0, 10);
    m.agent_id = id;
    EXPECT_EQ(l.on_state(m).rejected, RejectReason::kBadAgentId) << id;
  }
  RejectReason why{};
  EXPECT_FALSE(l.on_mission_request("robot\ta", 1, &why));
  EXPECT_EQ(why, RejectReason::kBadAgentId);
  EXPECT_FALSE(l.on_mission_request("robot-a", 0, &why));
  EXPECT_EQ(why, RejectReason::kBadEpisode);
  EXPECT_EQ(l.agent_count(), 0u);
}

TEST(Learner, AForgottenAgentLeavesNoRecordAndItsNextReportIsAdopted) {
  Learner l(LearnerConfig{});
  ASSERT_TRUE(l.on_state(report(1, 0, 10)).action);
  ASSERT_EQ(l.agent_count(), 1u);
  l.forget_agent("robot-a");
  EXPECT_EQ(l.agent_count(), 0u);
  EXPECT_EQ(l.on_state(report(1, 1, 11)).rejected, RejectReason::kUnknownAgentOrEpisode);
}

TEST(Learner, AnUnknownAgentMidEpisodeIsCountedAndStillAnswered) {
  Learner l(LearnerConfig{});
  const Answer a = l.on_state(report(3, 17, 20));
  EXPECT_TRUE(a.action);
  EXPECT_EQ(a.rejected, RejectReason::kUnknownAgentOrEpisode);
  EXPECT_EQ(l.rejected_total(), 1u);
  EXPECT_EQ(l.updates(), 0u);
  EXPECT_TRUE(l.on_state(report(3, 18, 21)).action);
  EXPECT_EQ(l.updates(), 1u);
}

TEST(Learner, AResentReportGetsTheSameActionAndNoSecondUpdate) {
  Learner l(LearnerConfig{});
  const int a0 = *l.on_state(report(1, 0, 30)).action;
  EXPECT_EQ(*l.on_state(report(1, 0, 30)).action, a0);
  const int a1 = *l.on_state(report(1, 1, 31)).action;
  EXPECT_EQ(l.updates(), 1u);
  EXPECT_EQ(*l.on_state(report(1, 1, 31)).action, a1);
  EXPECT_EQ(l.updates(), 1u);
}

TEST(Learner, ACappedActionIsNotAnsweredAgainInTheSameState) {
  for (const Mode mode : {Mode::kLearn, Mode::kEval}) {
    Learner l(LearnerConfig{});
    StateMsg start = report(1, 0, 50);
    start.mode = mode;
    const int first = *l.on_state(start).action;
    StateMsg stalled = report(1, 1, 50);  // same state, the action ran into the cap
    stalled.capped = true;
    stalled.mode = mode;
    EXPECT_NE(*l.on_state(stalled).action, first) << "mode " << int(mode);
  }
}

TEST(Learner, VisitCountLearningRateShrinksWithVisits) {
  LearnerConfig cfg;
  cfg.alpha = 0.5;
  cfg.alpha_visits = 1.0;  // alpha_n = 0.5 / (1 + n)
  cfg.exploration.start = cfg.exploration.floor = 0.0;
  Learner l(cfg);
  for (std::uint32_t ep = 1; ep <= 2; ++ep) {
    l.on_mission_request("robot-a", ep, nullptr);
    l.on_state(report(ep, 0, 7));
    l.on_state(report(ep, 1, 8, 1.0, true));
  }
  const int a = l.greedy(7);
  // First goal: 0 + 0.5 (1 - 0) = 0.5; second: 0.5 + 0.25 (1 - 0.5) = 0.625.
  EXPECT_DOUBLE_EQ(l.table().value(7, a), 0.625);
}

TEST(Learner, SameSeedSameTable) {
  auto run = [] {
    LearnerConfig cfg;
    cfg.seed = 9;
    Learner l(cfg);
    std::mt19937_64 world(1);
    for (std::uint32_t ep = 1; ep <= 50; ++ep) {
      l.on_mission_request("robot-a", ep, nullptr);
      l.on_state(report(ep, 0, int(world() % 319)));
      for (std::uint32_t s = 1; s <= 20; ++s) l.on_state(report(ep, s, int(world() % 319), s == 20 ? 1.0 : 0.0, s == 20));
    }
    return l.table().hash();
  };
  EXPECT_EQ(run(), run());
}

TEST(Learner, CheckpointRestoresTableCurriculumAndCounters) {
  Learner a(LearnerConfig{});
  for (std::uint32_t ep = 1; ep <= 70; ++ep) {
    a.on_mission_request("robot-a", ep, nullptr);
    a.on_state(report(ep, 0, 40));
    a.on_state(report(ep, 1, 41, 1.0, true));
  }
  ASSERT_EQ(a.curriculum().stage(), 1);
  Learner b(LearnerConfig{});
  b.restore(a.checkpoint());
  EXPECT_EQ(b.table().hash(), a.table().hash());
  EXPECT_EQ(b.curriculum().stage(), 1);
  EXPECT_EQ(b.learn_episodes(), 70u);
  Checkpoint bad = a.checkpoint();
  bad.q(3, 3) = std::nan("");
  EXPECT_THROW(b.restore(bad), std::invalid_argument);
}

// Counters are integers; a float out of range was undefined behaviour when read
// (tests/fuzz/fuzz_store_reader.cpp), and is refused like any other bad document.
TEST(Learner, RefusesStoredCountersThatAreNotIntegers) {
  const Learner a(LearnerConfig{});
  Learner b(LearnerConfig{});
  for (const char* key : {"learn_episodes", "learn_goals", "updates"}) {
    Checkpoint bad = a.checkpoint();
    bad.counters[key] = 1e300;
    EXPECT_THROW(b.restore(bad), std::runtime_error) << key;
  }
  Checkpoint bad = a.checkpoint();
  bad.counters["visits"][5] = 1e300;
  EXPECT_THROW(b.restore(bad), std::runtime_error);
  bad.counters["visits"][5] = -1;
  EXPECT_THROW(b.restore(bad), std::runtime_error);
}

TEST(Learner, RichLayoutTableHasARowPerStateAndRefusesOtherLayouts) {
  LearnerConfig cfg;
  cfg.states = StateLayout::rich();
  Learner l(cfg);
  EXPECT_EQ(l.table().states(), StateLayout::rich().count());
  const int top = StateLayout::rich().count() - 3;  // ball(lost-R) goal(lost-R): rel 0
  StateMsg m = report(1, 0, top);
  m.layout = StateLayout::rich().code();
  m.mode = Mode::kEval;
  EXPECT_TRUE(l.on_state(m).action);
  StateMsg paper = report(1, 0, 10);  // discretised in the paper's layout
  EXPECT_EQ(l.on_state(paper).rejected, RejectReason::kLayoutMismatch);
  StateMsg gap = report(2, 0, top - 2);  // ball(lost-R) goal(lost-L) rel(R): names no state
  gap.agent_id = "robot-b";
  gap.layout = StateLayout::rich().code();
  EXPECT_EQ(l.on_state(gap).rejected, RejectReason::kStateOutOfRange);
  Learner paper_learner(LearnerConfig{});
  EXPECT_THROW(paper_learner.restore(l.checkpoint()), std::runtime_error);  // the store's layout differs
  EXPECT_THROW(paper_learner.replace_table(l.table().values()), std::invalid_argument);
  Learner again(cfg);
  again.restore(l.checkpoint());
  EXPECT_EQ(again.table().hash(), l.table().hash());
}

// Q(lambda) on a small world with dead ends: the only reward is 1 at the goal, so no
// target ever exceeds 1 and every value must stay in [0, 1] up to rounding. This diverged
// (to 1e131 within 3000 simulated episodes) while the deadlock rule's "best other action"
// kept the trace alive and trace credit used the base alpha instead of each pair's own.
TEST(Learner, QLambdaValuesStayWithinTheRewardBounds) {
  LearnerConfig cfg;
  cfg.lambda = 0.9;
  cfg.alpha_visits = 100.0;
  cfg.replay = 0.25;
  Learner l(cfg);
  std::mt19937_64 world(7);
  int next_state[20][kNumActions];
  for (auto& row : next_state)
    for (int& s : row) s = index_draw(world, 20);
  for (std::uint32_t episode = 1; episode <= 3000; ++episode) {
    ASSERT_TRUE(l.on_mission_request("robot-a", episode, nullptr));
    int state = 1 + int(episode % 19);
    Answer a = l.on_state(report(episode, 0, state));
    for (std::uint32_t seq = 1; a.action; ++seq) {
      StateMsg m = report(episode, seq, state);
      const bool stuck = unit_draw(world) < 0.3;  // a dead end
      if (stuck) {
        m.capped = true;
      } else {
        state = next_state[state][*a.action];
        m.state = state;
        m.terminated = state == 0;
        m.reward = m.terminated ? 1.0 : 0.0;
      }
      m.truncated = !m.terminated && seq == 300;
      a = l.on_state(m);
    }
  }
  EXPECT_GT(l.learn_goals(), 0u);
  EXPECT_LE(l.table().values().maxCoeff(), 1.0 + 1e-9);
  EXPECT_GE(l.table().values().minCoeff(), -1e-9);
}

// SARSA(lambda): Q(s, a) moves towards r + gamma Q(s', a') for the a' the learner answered in
// s', where Q-learning takes max_a' Q(s', a').
TEST(Learner, SarsaBootstrapsFromTheActionAnswered) {
  const int s1 = 100, s2 = 101;
  QValues q = QValues::Zero(StateLayout::paper().count(), kNumActions);
  for (int a = 0; a < kNumActions; ++a) q(s2, a) = 0.1 * (a + 1);  // max 0.9 at a = 8
  for (const bool sarsa : {true, false}) {
    LearnerConfig cfg;
    cfg.alpha = 0.5;
    cfg.sarsa = sarsa;
    cfg.exploration.start = cfg.exploration.floor = 1.0;  // every answer random
    Learner l(cfg);
    l.replace_table(q);
    const int a1 = *l.on_state(report(1, 0, s1)).action;
    const int a2 = *l.on_state(report(1, 1, s2)).action;
    const double bootstrap = sarsa ? q(s2, a2) : 0.9;
    EXPECT_DOUBLE_EQ(l.table().value(s1, a1), 0.5 * 0.8 * bootstrap) << "sarsa " << sarsa << " a2 " << a2;
  }
}

// Watkins' Q(lambda) cuts the trace at an exploratory step; SARSA(lambda) does not, so a goal
// after exploratory steps still credits the episode's first step.
TEST(Learner, SarsaTracesSurviveExploration) {
  const int s1 = 100, s2 = 101, s3 = 102;
  QValues q = QValues::Zero(StateLayout::paper().count(), kNumActions);
  for (const int s : {s1, s2, s3}) q(s, 8) = 1e-6;  // every other action is exploratory
  double first_step[2];
  for (const bool sarsa : {true, false}) {
    LearnerConfig cfg;
    cfg.lambda = 0.9;
    cfg.sarsa = sarsa;
    cfg.seed = 3;
    cfg.exploration.start = cfg.exploration.floor = 1.0;
    Learner l(cfg);
    l.replace_table(q);
    const int a1 = *l.on_state(report(1, 0, s1)).action;
    const int a2 = *l.on_state(report(1, 1, s2)).action;
    const int a3 = *l.on_state(report(1, 2, s3)).action;
    ASSERT_TRUE(a1 != 8 && a2 != 8 && a3 != 8) << "the seed must draw exploratory actions";
    l.on_state(report(1, 3, 0, 1.0, true));
    first_step[sarsa] = l.table().value(s1, a1);
  }
  EXPECT_GT(first_step[true], 0.01);   // credit (gamma lambda)^2 alpha delta from the goal
  EXPECT_LT(first_step[false], 1e-5);  // only the bootstrap of its own step
}

// A learner on the table q that answers greedily in learning episodes too and barely moves q.
std::unique_ptr<Learner> greedy_learner(LearnerConfig cfg, const QValues& q) {
  cfg.exploration.start = cfg.exploration.floor = 0.0;
  cfg.alpha = 1e-9;
  auto l = std::make_unique<Learner>(cfg);
  l->replace_table(q);
  return l;
}

// The chatter rule: a greedy robot that went s1 -a-> s2 -b-> s1 is not sent back with a;
// in learning episodes, and with the rule off, the table's greedy action stands.
TEST(Learner, ChatterRuleBreaksATwoStateCycleInEvaluation) {
  const int s1 = 100, s2 = 101, a = 2, b = 5, second = 7;
  QValues q = QValues::Zero(StateLayout::paper().count(), kNumActions);
  q(s1, a) = 0.5;
  q(s1, second) = 0.4;
  q(s2, b) = 0.5;
  for (const bool rule : {true, false}) {
    for (const Mode mode : {Mode::kEval, Mode::kLearn}) {
      LearnerConfig cfg;
      cfg.chatter_rule = rule;
      const std::unique_ptr<Learner> learner = greedy_learner(cfg, q);
      Learner& l = *learner;
      StateMsg m = report(1, 0, s1);
      m.mode = mode;
      ASSERT_EQ(l.on_state(m).action, a);
      m = report(1, 1, s2);
      m.mode = mode;
      ASSERT_EQ(l.on_state(m).action, b);
      m = report(1, 2, s1);
      m.mode = mode;
      EXPECT_EQ(l.on_state(m).action, rule && mode == Mode::kEval ? second : a) << "rule " << rule << " mode " << int(mode);
    }
  }
}

// The loop rule: a greedy robot back in s1 after a three-state loop s1 -a-> s2 -b-> s3 -c->
// s1 (which the chatter rule does not see) ranks a by 0.9 Q(s1, a) = 0.45 against the
// untried second-best 0.46 and takes that; a new episode starts from a clean count. With the
// rule off, and in learning episodes, the table's greedy action stands.
TEST(Learner, LoopRuleTriesTheNextBestActionInARevisitedState) {
  const int s1 = 100, s2 = 101, s3 = 102, a = 2, b = 5, c = 6, second = 7;
  QValues q = QValues::Zero(StateLayout::paper().count(), kNumActions);
  q(s1, a) = 0.5;
  q(s1, second) = 0.46;
  q(s2, b) = 0.5;
  q(s3, c) = 0.5;
  for (const double decay : {0.9, 1.0}) {
    for (const Mode mode : {Mode::kEval, Mode::kLearn}) {
      LearnerConfig cfg;
      cfg.loop_decay = decay;
      const std::unique_ptr<Learner> learner = greedy_learner(cfg, q);
      Learner& l = *learner;
      std::uint32_t seq = 0;
      const auto answer = [&](std::uint32_t episode, int state) {
        StateMsg m = report(episode, seq++, state);
        m.mode = mode;
        return l.on_state(m).action;
      };
      ASSERT_EQ(answer(1, s1), a);
      ASSERT_EQ(answer(1, s2), b);
      ASSERT_EQ(answer(1, s3), c);
      const bool rule = decay < 1.0 && mode == Mode::kEval;
      EXPECT_EQ(answer(1, s1), rule ? second : a) << "decay " << decay << " mode " << int(mode);
      seq = 0;
      EXPECT_EQ(answer(2, s1), a) << "a new episode forgets the counts";
    }
  }
}

// The loop rule's counts: per state, how often each action was answered; cells of other
// states (the ones either side included) do not leak in, and clear() forgets everything.
TEST(AnswerCounts, CountsEachActionOfAStateAndNothingOfItsNeighbours) {
  AnswerCounts counts;
  const int s = 40;
  for (const int cell : {s * kNumActions + 3, s * kNumActions + 3, s * kNumActions + 8, s * kNumActions,
                         (s - 1) * kNumActions + 8, (s + 1) * kNumActions})
    counts.add(cell);
  int k[kNumActions];
  counts.counts(s, kNumActions, k);
  EXPECT_EQ(k[0], 1);
  EXPECT_EQ(k[3], 2);
  EXPECT_EQ(k[8], 1);
  EXPECT_EQ(k[0] + k[1] + k[2] + k[4] + k[5] + k[6] + k[7], 1);
  counts.counts(s - 1, kNumActions, k);
  EXPECT_EQ(k[8], 1);
  counts.clear();
  counts.counts(s, kNumActions, k);
  EXPECT_EQ(k[3], 0);
}

}  // namespace vbrl
