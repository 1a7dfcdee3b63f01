// keeper_learning.cpp: the keeper's reports, the match loop, learning and evaluation.
#include "trainer/keeper_learning.h"

#include <random>
#include <stdexcept>

#include "common/random_draws.h"
#include "common/start_sampler.h"

namespace vbrl {

LearnerConfig keeper_learner_config() {
  LearnerConfig c;
  c.states = StateLayout::parse("goalie");
  // A save is rewarded at the episode's end, often many keeper actions after the block (the
  // ball comes back and the shooter tries again): gamma 0.99 keeps 0.99^50 = 0.6 of a save 50
  // actions away, and SARSA(lambda)'s traces carry it back to the states before the block in
  // one episode. Against rich-far's shooter (seed 1, 20000 episodes) the greedy keeper saved
  // 83.3% (mean over d) with gamma 0.95 and one-step Q-learning, 87.9% with gamma 0.99 and
  // Watkins' Q(0.8), 98.0% with gamma 0.99 and SARSA(0.8).
  c.gamma = 0.99;
  c.lambda = 0.8;
  c.sarsa = true;
  // Each return is one save or goal at the end of a long episode: with a constant alpha the
  // values follow the last few episodes and the greedy action flips (SARSA(0.8) at alpha 0.25
  // saved 98.0, 75.9, 74.2, 71.9% with seeds 1-4); beyond's visit-count rate settles them to
  // the mean return (92.2, 86.1, 90.5, 89.3% with seeds 1-4).
  c.alpha_visits = 100.0;
  c.alpha_floor = 0.005;
  c.curriculum.kind = CurriculumKind::kUniform;  // one stage: missions only count episodes
  return c;
}

KeeperPlayer::KeeperPlayer(Learner& learner, const KeeperBodyConfig& body, Mode mode, int repeat_cap)
    : body_(body), mode_(mode), reports_(learner, "keeper", repeat_cap) {}

void KeeperPlayer::begin(std::uint32_t episode) { reports_.begin(episode, mode_); }

void KeeperPlayer::drive(SimWorld& world, int keeper_index) {
  keeper_index_ = keeper_index;
  if (!reports_.is_open()) {
    body_.reset();
    reports_.open(body_.look(world, keeper_index));
  } else {
    reports_.look(body_.look(world, keeper_index));
  }
  body_.command(world, keeper_index, reports_.action());
  reports_.hold();
}

void KeeperPlayer::finish(const SimWorld& world, Outcome outcome) {
  // For the keeper the game is over, the clock's end included.
  reports_.finish(body_.look(world, keeper_index_), keeper_reward(outcome), /*terminated=*/true, /*truncated=*/false);
}

SimRobotConfig KeeperMatch::with_keeper(SimRobotConfig rc) {
  rc.keeper = KeeperLevel{0.0};  // the scripted keeper's robot and place; the learning one drives it
  return rc;
}

KeeperMatch::KeeperMatch(Learner& shooter, Learner& keeper, SimRobotConfig rc, const KeeperBodyConfig& body, Mode keeper_mode)
    : keeper_(keeper, body, keeper_mode), shooter_(shooter, with_keeper(rc)) {
  shooter_.agent().robot().body().drive_keeper([this](SimWorld& world, int index) {
    keeper_.drive(world, index);
    if (observer_) observer_(j_, world, index, keeper_);
  });
}

Outcome KeeperMatch::play(const StartConfig& start, int j) {
  j_ = j;
  keeper_.begin(std::uint32_t(j) + 1);
  const Outcome outcome = shooter_.play(start, j);
  keeper_.finish(shooter_.agent().robot().world(), outcome);
  return outcome;
}

void learn_keeper(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const KeeperLearningConfig& config) {
  KeeperMatch match(shooter, keeper, rc, config.body, Mode::kLearn);
  std::mt19937_64 rng(config.seed);
  if (config.scripted_share > 0 && !config.scripted) throw std::invalid_argument("learn_keeper: a scripted share without a scripted shooter");
  for (long long n = 0; n < config.episodes; ++n) {
    const double d = unit_draw(rng);
    const StartConfig start = sample_start(d, rng);
    if (config.scripted_share > 0 && unit_draw(rng) < config.scripted_share) {
      config.scripted(start, std::uint32_t(n) + 1, match.keeper());
    } else {
      match.play(start, int(n));
    }
  }
}

double evaluate_keeper(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const KeeperBodyConfig& body, double d,
                       int starts, std::uint64_t seed, EvalTally& tally, const KeeperMatch::Observer& observer) {
  KeeperMatch match(shooter, keeper, rc, body, Mode::kEval);
  match.observe(observer);
  std::mt19937_64 rng(seed);
  int saves = 0;
  for (int j = 0; j < starts; ++j) {
    const Outcome outcome = match.play(sample_start(d, rng), j);
    const char* name = outcome_name(outcome);
    tally.outcomes[name] = tally.outcomes.value(name, 0) + 1;
    saves += outcome != Outcome::kGoal;
  }
  return double(saves) / starts;
}

nlohmann::json evaluate_keeper_every_d(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const KeeperBodyConfig& body,
                                       int starts, std::uint64_t seed, nlohmann::json* outcomes,
                                       const KeeperMatch::Observer& d1_tracer) {
  nlohmann::json saves;
  for (const auto& [d, name] : kEvalDifficulties) {
    EvalTally tally;
    saves[name] = evaluate_keeper(shooter, keeper, rc, body, d, starts, seed, tally, d == 1.0 ? d1_tracer : KeeperMatch::Observer{});
    if (outcomes) (*outcomes)[name] = tally.outcomes;
  }
  return saves;
}

}  // namespace vbrl
