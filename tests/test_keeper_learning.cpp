// test_keeper_learning.cpp: the learning goalkeeper of issue 29: its state layout
// (common/keeper_layout.h, StateLayout goalie=K) beside the shooter's unchanged codes, what its
// camera puts in which bin, the 9 actions as its slide, its reward rule, and its learning
// against a frozen shooter (trainer/keeper_learning.h) and the expert shooter: every report
// taken, deterministic under a seed.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "common/action_space.h"
#include "common/field.h"
#include "common/state_layout.h"
#include "robot_agent/sim/keeper_body.h"
#include "research/expert_against_keeper.h"
#include "robot_agent/sim/keeper_script.h"
#include "server/preset.h"
#include "trainer/in_process_learning.h"
#include "trainer/keeper_learning.h"

namespace vbrl {
namespace {

TEST(KeeperLayout, TheKeeperLayoutIsBallTimesShooterTimesPlace) {
  const StateLayout k = StateLayout::parse("goalie");
  EXPECT_EQ(k.positions, 5);
  EXPECT_EQ(k.goalie, 5);
  EXPECT_EQ(k.count(), (3 * 5 + 2) * (5 + 1) * 5);  // 510
  EXPECT_EQ(k.name(), "goalie");
  EXPECT_EQ(StateLayout::parse("goalie=3,positions=3").count(), (3 * 3 + 2) * 4 * 3);
}

TEST(KeeperLayout, EveryIndexRoundTripsThroughBinsLabelNameAndCode) {
  for (const char* spec : {"goalie", "goalie=3,positions=3", "goalie=7,positions=5", "goalie=1"}) {
    const StateLayout l = StateLayout::parse(spec);
    EXPECT_EQ(StateLayout::parse(l.name()), l) << spec;
    EXPECT_EQ(StateLayout::from_code(l.code()), l) << spec;
    std::set<std::string> labels;
    for (int i = 0; i < l.count(); ++i) {
      ASSERT_TRUE(l.valid(i));
      ASSERT_EQ(l.keeper_layout().index(l.keeper_layout().bins(i)), i) << spec;
      labels.insert(l.label(i));
      ASSERT_EQ(l.parse_label(l.label(i)), i) << spec << " " << l.label(i);
    }
    EXPECT_EQ(labels.size(), std::size_t(l.count())) << spec;
    EXPECT_FALSE(l.valid(l.count()));
    EXPECT_FALSE(l.valid(-1));
  }
}

TEST(KeeperLayout, LabelsNameTheBallTheShooterAndThePlace) {
  const StateLayout l = StateLayout::parse("goalie");
  KeeperBins b;
  b.ball_visible = true, b.ball_pos = 2, b.ball_size = 0, b.shooter_visible = true, b.shooter_pos = 0, b.place = 2;
  EXPECT_EQ(l.label(l.keeper_layout().index(b)), "ball(C,N) shooter(LL) place(3/5)");
  b = {};
  b.ball_lost = 1, b.place = 4;
  EXPECT_EQ(l.label(l.keeper_layout().index(b)), "ball(lost-R) shooter(none) place(5/5)");
}

TEST(KeeperLayout, TheShootersCodesAreUnchangedAndDifferFromTheKeepers) {
  EXPECT_EQ(StateLayout::paper().code(), 3u | 3u << 4);
  EXPECT_EQ(StateLayout::rich().code(), 5u | 5u << 4 | 1u << 8 | 1u << 9);
  EXPECT_EQ(StateLayout::parse("bearing=6,walls=1").code(), 3u | 3u << 4 | 6u << 12 | 1u << 15);
  const std::uint32_t keeper = StateLayout::parse("goalie").code();
  EXPECT_EQ(keeper, 5u | 5u << 24);
  EXPECT_NE(keeper, StateLayout::rich().code());
}

TEST(KeeperLayout, BadKeeperSpecsAndCodesAreRefused) {
  for (const char* spec : {"goalie=0", "goalie=8", "goalie=x", "goalie=5,touching=1", "goalie=5,bearing=6", "goalie=5,orientations=5", "goalie=5,keeper=1"}) {
    EXPECT_THROW(StateLayout::parse(spec), std::invalid_argument) << spec;
  }
  const std::uint32_t keeper = StateLayout::parse("goalie").code();
  EXPECT_FALSE(StateLayout::from_code(keeper | 1u << 8));  // a shooter key on a keeper layout
  EXPECT_FALSE(StateLayout::from_code(4u | 5u << 24));    // 4 positions
  EXPECT_FALSE(StateLayout::from_code(5u | 9u << 24));    // 9 places
}

TEST(KeeperActions, TheNineActionsAreTheMeanOfTheTwoWheelsAsASlide) {
  const std::pair<const char*, double> expected[] = {{"FF", 1.0},  {"FS", 0.5},  {"SF", 0.5}, {"SS", 0.0}, {"FB", 0.0},
                                                     {"BF", 0.0},  {"SB", -0.5}, {"BS", -0.5}, {"BB", -1.0}};
  for (const auto& [label, fraction] : expected) EXPECT_EQ(keeper_slide_fraction(*parse_action_label(label)), fraction) << label;
}

// A world with the learner (the shooter) at `shooter`, the ball at (ball_x, ball_y), the keeper
// on its line; returns the keeper's index.
int field_with_keeper(SimWorld& world, const RobotPose& shooter, double ball_x, double ball_y) {
  world.reset({shooter, ball_x, ball_y});
  return KeeperScript(KeeperLevel{0.0}, PhysicsConfig{}).join(world, kKeeperAgentId);
}

TEST(KeeperActions, FullSlideMovesOneFieldUnitAPrimitiveFacingTheFieldAndStopsAtThePost) {
  SimWorld world;
  const int k = field_with_keeper(world, {100, 40, 90}, 40, 60);
  KeeperBody body{KeeperBodyConfig{}};
  for (int i = 0; i < 10; ++i) {
    body.command(world, k, *parse_action_label("FF"));
    world.step({MotorCommand::kStop, MotorCommand::kStop});
  }
  EXPECT_NEAR(world.other(k).pose.x, 110.0, 1e-9);
  EXPECT_NEAR(body.believed_x(), 110.0, 1e-9);
  EXPECT_EQ(world.other(k).pose.heading_deg, 270.0);
  for (int i = 0; i < 100; ++i) {
    body.command(world, k, *parse_action_label("BS"));
    world.step({MotorCommand::kStop, MotorCommand::kStop});
  }
  EXPECT_NEAR(world.other(k).pose.x, field::kGoalLeftPostX, 1e-9);  // cut at the left post
  body.command(world, k, *parse_action_label("BB"));
  EXPECT_EQ(world.other(k).slide_speed, 0.0);
}

TEST(KeeperStates, TheCameraPutsTheBallAndTheShooterInTheirBins) {
  SimWorld world;
  const KeeperLayout layout;
  KeeperBody body{KeeperBodyConfig{}};
  // Ball straight ahead 20 from the keeper's camera (y = 182), shooter far behind it.
  int k = field_with_keeper(world, {100, 60, 90}, 100, 162);
  KeeperBins b = layout.bins(body.look(world, k));
  EXPECT_TRUE(b.ball_visible);
  EXPECT_EQ(b.ball_pos, 2);
  EXPECT_EQ(b.ball_size, 0);  // near
  EXPECT_TRUE(b.shooter_visible);
  EXPECT_EQ(b.shooter_pos, 2);
  EXPECT_EQ(b.place, 2);  // x = 100: the middle fifth of the mouth
  // Ball 100 away and to the keeper's left (+x: the right of the field seen from the goal is
  // the image's left, the keeper faces -y): far, left of centre; the shooter out of the 90
  // degree view at the field's side.
  SimWorld far_world;
  k = field_with_keeper(far_world, {20, 175, 0}, 130, 82);
  b = layout.bins(body.look(far_world, k));
  EXPECT_TRUE(b.ball_visible);
  EXPECT_LT(b.ball_pos, 2);
  EXPECT_EQ(b.ball_size, 2);  // far
  EXPECT_FALSE(b.shooter_visible);
}

TEST(KeeperStates, TheShooterHidesTheBallAndTheSideItWasSeenOnIsRemembered) {
  SimWorld world;
  const KeeperLayout layout;
  KeeperBody body{KeeperBodyConfig{}};
  const int k = field_with_keeper(world, {100, 140, 90}, 90, 165);  // ball to the keeper's right (-x): image right
  KeeperBins b = layout.bins(body.look(world, k));
  ASSERT_TRUE(b.ball_visible);
  EXPECT_GT(b.ball_pos, 2);
  world.reset({{100, 140, 90}, 100, 100});  // the ball behind the shooter
  b = layout.bins(body.look(world, k));
  EXPECT_FALSE(b.ball_visible);
  EXPECT_EQ(b.ball_lost, 1);  // lost-R: last seen on the right
  EXPECT_TRUE(b.shooter_visible);
}

TEST(KeeperReward, OneForTheBallOutAndTheTimeUpZeroForAGoalAndTheShooterOut) {
  EXPECT_EQ(keeper_reward(Outcome::kBallOut), 1.0);
  EXPECT_EQ(keeper_reward(Outcome::kTruncated), 1.0);
  EXPECT_EQ(keeper_reward(Outcome::kGoal), 0.0);
  EXPECT_EQ(keeper_reward(Outcome::kRobotOut), 0.0);
  EXPECT_THROW(keeper_reward(Outcome::kRunning), std::invalid_argument);
}

// A shooter that has learned a little (rich-far's rules, alone on the field).
LearnerConfig small_shooter_config() {
  LearnerConfig c = preset_config("rich-far");
  c.seed = 3;
  return c;
}
void teach(Learner& shooter, SimRobotConfig& rc) {
  rc.discretiser.layout = shooter.config().states;
  learn_in_process(shooter, rc, {1500, 8, shooter.config().seed, 1});
}

struct KeeperRun {
  std::uint64_t hash;
  std::uint64_t episodes, saves, rejected;
  double save_rate_d1;
};
KeeperRun keeper_run(const Learner& trained_shooter, const SimRobotConfig& rc, std::uint64_t seed) {
  Learner shooter = trained_shooter;
  LearnerConfig c = keeper_learner_config();
  c.seed = seed;
  Learner keeper(c);
  KeeperLearningConfig kc;
  kc.episodes = 150;
  kc.seed = seed;
  learn_keeper(shooter, keeper, rc, kc);
  EvalTally tally;
  const double saves = evaluate_keeper(shooter, keeper, rc, kc.body, 1.0, 30, 2026, tally);
  return {keeper.table().hash(), keeper.learn_episodes(), keeper.learn_goals(), keeper.rejected_total(), saves};
}

TEST(KeeperLearning, EveryEpisodeIsTakenAndTheRunIsAFunctionOfTheSeed) {
  Learner shooter(small_shooter_config());
  SimRobotConfig rc;
  teach(shooter, rc);
  const std::uint64_t shooter_hash = shooter.table().hash();
  const KeeperRun a = keeper_run(shooter, rc, 5), b = keeper_run(shooter, rc, 5), c = keeper_run(shooter, rc, 6);
  EXPECT_EQ(a.episodes, 150u);
  EXPECT_EQ(a.rejected, 0u);
  EXPECT_GT(a.saves, 0u);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.saves, b.saves);
  EXPECT_EQ(a.save_rate_d1, b.save_rate_d1);
  EXPECT_NE(a.hash, c.hash);
  EXPECT_EQ(shooter.table().hash(), shooter_hash);  // the shooter only played greedily
}

// The keeper reports exactly when its state changed or it held its action repeat_cap primitives.
TEST(KeeperLearning, TheKeeperReportsWhenItsStateChangesOrItsActionIsCapped) {
  Learner shooter(small_shooter_config());
  SimRobotConfig rc;
  teach(shooter, rc);
  Learner keeper(keeper_learner_config());
  KeeperMatch match(shooter, keeper, rc, KeeperBodyConfig{}, Mode::kLearn);
  int since = 0, reports = 0, mismatches = 0;
  match.shooter().agent().robot().body().drive_keeper([&](SimWorld& world, int index) {
    KeeperBody probe = match.keeper().body();  // what the keeper sees now, its own memory untouched
    const int now = probe.look(world, index), before = match.keeper().state();
    const std::uint64_t updates = keeper.updates();
    match.keeper().drive(world, index);
    if (world.primitives() == 0) {  // the episode's first primitive: the keeper opened it
      since = 0;
    } else {
      const bool reported = keeper.updates() > updates;
      mismatches += reported != (now != before || since >= 30);
      if (reported) ++reports, since = 0;
    }
    ++since;
  });
  for (int j = 0; j < 5; ++j) match.play({{100, 60, 90}, 100.0 + 5 * j, 100}, j);
  EXPECT_GT(reports, 5);
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(keeper.rejected_total(), 0u);
  EXPECT_EQ(keeper.learn_episodes(), 5u);
}

// A share of the learning against the expert shooter: those episodes are the keeper's too.
TEST(KeeperLearning, TheScriptedShooterSharePlaysThatShareAgainstTheExpert) {
  Learner shooter(small_shooter_config());
  SimRobotConfig rc;
  teach(shooter, rc);
  Learner keeper(keeper_learner_config());
  KeeperLearningConfig kc;
  kc.episodes = 40;
  kc.scripted_share = 0.5;
  EXPECT_THROW(learn_keeper(shooter, keeper, rc, kc), std::invalid_argument);  // no scripted shooter given
  int expert_episodes = 0;
  kc.scripted = [&](const StartConfig& start, std::uint32_t episode, KeeperPlayer& player) {
    ++expert_episodes;
    return play_expert_against_keeper({}, start, episode, player);
  };
  learn_keeper(shooter, keeper, rc, kc);
  EXPECT_EQ(keeper.learn_episodes(), 40u);
  EXPECT_EQ(keeper.rejected_total(), 0u);
  EXPECT_GT(expert_episodes, 5);
  EXPECT_LT(expert_episodes, 35);
}

}  // namespace
}  // namespace vbrl
