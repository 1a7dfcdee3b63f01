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
    : learner_(learner), body_(body), mode_(mode), repeat_cap_(repeat_cap) {}

void KeeperPlayer::begin(std::uint32_t episode) {
  episode_ = episode;
  seq_ = 0;
  open_ = false;
  action_ = -1;
  if (mode_ == Mode::kLearn && !learner_.on_mission_request("keeper", episode, nullptr)) {
    throw std::runtime_error("keeper_learning: the keeper's learner refused episode " + std::to_string(episode) + "'s mission");
  }
}

StateMsg KeeperPlayer::message(int state) const {
  StateMsg m;
  m.agent_id = "keeper";
  m.episode = episode_;
  m.seq = seq_;
  m.state = state;
  m.primitives = std::uint32_t(held_);
  m.mode = mode_;
  m.layout = learner_.config().states.code();
  return m;
}

void KeeperPlayer::send(const StateMsg& m) {
  const Answer a = learner_.on_state(m);
  if (m.terminated) return;
  if (!a.action) throw std::runtime_error("keeper_learning: the keeper's learner left report " + std::to_string(m.seq) + " unanswered");
  action_ = *a.action;
  state_ = int(m.state);
  held_ = 0;
}

void KeeperPlayer::drive(SimWorld& world, int keeper_index) {
  keeper_index_ = keeper_index;
  if (!open_) {
    body_.reset();
    held_ = 0;
    send(message(body_.look(world, keeper_index)));
    open_ = true;
  } else {
    const int now = body_.look(world, keeper_index);
    if (now != state_ || held_ >= repeat_cap_) {
      ++seq_;
      StateMsg m = message(now);
      m.capped = now == state_;
      send(m);
    }
  }
  body_.command(world, keeper_index, action_);
  ++held_;
}

void KeeperPlayer::finish(const SimWorld& world, Outcome outcome) {
  if (!open_) throw std::logic_error("KeeperPlayer::finish: no episode open");
  ++seq_;
  StateMsg m = message(body_.look(world, keeper_index_));
  m.terminated = true;  // for the keeper the game is over, the clock's end included
  m.reward = keeper_reward(outcome);
  send(m);
  open_ = false;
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
