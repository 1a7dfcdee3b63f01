// test_spec_evaluation.cpp: the greedy evaluation of docs/EVALUATION.md (spec_evaluation.h)
// spread over threads: the same success and tally on one thread and on several, the same as
// one player answering every start in turn from the evaluated learner itself, and the
// evaluated learner left as it was.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/start_sampler.h"
#include "server/learner.h"
#include "server/preset.h"
#include "trainer/in_process_learning.h"
#include "trainer/spec_evaluation.h"

namespace vbrl {
namespace {

constexpr int kStarts = 60;
constexpr std::uint64_t kEvalSeed = 5;

SimRobotConfig robot_for(const LearnerConfig& c) {
  SimRobotConfig rc;
  rc.discretiser.layout = c.states;
  return rc;
}

// A paper-preset learner after a short learning run: a table that scores from some starts
// and misses from others, so the counts below can differ.
const Learner& learned() {
  static const Learner learner = [] {
    const LearnerConfig c = preset_config("paper");
    Learner l(c);
    learn_in_process(l, robot_for(c), {600, 8, c.seed, 1});
    return l;
  }();
  return learner;
}

struct Evaluation {
  double success;
  EvalTally tally;
};

Evaluation evaluated_on(int threads, double d) {
  Evaluation e;
  const Learner& l = learned();
  e.success = evaluate(l, robot_for(l.config()), d, kStarts, kEvalSeed, e.tally, {}, threads);
  return e;
}

TEST(SpecEvaluation, OneThreadAndSeveralGiveTheSameFigures) {
  for (const double d : {0.0, 0.3, 1.0}) {
    const Evaluation one = evaluated_on(1, d);
    for (const int threads : {2, 3, 7}) {
      const Evaluation many = evaluated_on(threads, d);
      EXPECT_EQ(many.success, one.success) << "d " << d << ", " << threads << " threads";
      EXPECT_EQ(many.tally.outcomes, one.tally.outcomes) << "d " << d << ", " << threads << " threads";
      EXPECT_EQ(many.tally.aligned, one.tally.aligned) << "d " << d << ", " << threads << " threads";
    }
  }
  EXPECT_GT(evaluated_on(2, 0.0).success, 0.0);  // the table scores: the counts compared are not all zero
}

// What the evaluation was before it had threads: one player of the evaluated learner itself
// answering the starts in turn.
TEST(SpecEvaluation, ThreadsScoreAsOnePlayerOfTheLearnerItself) {
  Learner learner = learned();
  const SimRobotConfig rc = robot_for(learner.config());
  GreedyPlayer player(learner, rc);
  std::mt19937_64 rng(kEvalSeed);
  int goals = 0;
  for (int j = 0; j < kStarts; ++j) goals += player.play(sample_start(0.3, rng), j) == Outcome::kGoal;
  EXPECT_EQ(evaluated_on(3, 0.3).success, double(goals) / kStarts);
}

TEST(SpecEvaluation, EveryDifficultyTheSameOnAnyNumberOfThreads) {
  const Learner& l = learned();
  EvalTally d1_one, d1_many;
  const nlohmann::json one = evaluate_every_d(l, robot_for(l.config()), 30, kEvalSeed, &d1_one, {}, 1);
  const nlohmann::json many = evaluate_every_d(l, robot_for(l.config()), 30, kEvalSeed, &d1_many, {}, 4);
  EXPECT_EQ(one, many);
  EXPECT_EQ(d1_one.outcomes, d1_many.outcomes);
}

TEST(SpecEvaluation, LeavesTheEvaluatedLearnerAsItWas) {
  const Learner& l = learned();
  const std::uint64_t episodes = l.eval_episodes();
  const std::uint64_t hash = l.table().hash();
  evaluated_on(3, 0.6);
  EXPECT_EQ(l.eval_episodes(), episodes);
  EXPECT_EQ(l.table().hash(), hash);
}

// A tracer sees every primitive of every episode, in start order, and changes no figure.
TEST(SpecEvaluation, ATracedEvaluationSeesTheEpisodesInOrder) {
  const Learner& l = learned();
  EvalTally tally;
  std::vector<int> episodes_seen;
  long long primitives = 0;
  const double traced = evaluate(l, robot_for(l.config()), 0.3, kStarts, kEvalSeed, tally,
                                 [&](int j, const PrimitiveTrace&) {
                                   if (episodes_seen.empty() || episodes_seen.back() != j) episodes_seen.push_back(j);
                                   ++primitives;
                                 }, 4);
  EXPECT_EQ(traced, evaluated_on(4, 0.3).success);
  ASSERT_EQ(int(episodes_seen.size()), kStarts);
  for (int j = 0; j < kStarts; ++j) EXPECT_EQ(episodes_seen[std::size_t(j)], j);
  EXPECT_GE(primitives, kStarts);
}

}  // namespace
}  // namespace vbrl
