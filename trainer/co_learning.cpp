// co_learning.cpp: the co-learning field, its schedule and its curve.
#include "trainer/co_learning.h"

#include <random>
#include <sstream>
#include <stdexcept>

#include "common/random_draws.h"
#include "common/start_sampler.h"
#include "trainer/in_process_agent.h"
#include "trainer/in_process_channel.h"
#include "trainer/spec_evaluation.h"

namespace vbrl {

const char* scheme_name(CoLearningScheme s) {
  switch (s) {
    case CoLearningScheme::kSimultaneous: return "simultaneous";
    case CoLearningScheme::kAlternating: return "alternating";
    case CoLearningScheme::kFrozen: return "frozen";
  }
  return "?";
}

std::optional<CoLearningScheme> parse_scheme(const std::string& name) {
  for (CoLearningScheme s : {CoLearningScheme::kSimultaneous, CoLearningScheme::kAlternating, CoLearningScheme::kFrozen}) {
    if (name == scheme_name(s)) return s;
  }
  return std::nullopt;
}

Turn turn_of(const CoLearningConfig& config, long long n) {
  switch (config.scheme) {
    case CoLearningScheme::kSimultaneous: return {true, true};
    case CoLearningScheme::kFrozen: return {false, true};
    case CoLearningScheme::kAlternating: {
      const bool keepers_turn = (n / config.block) % 2 == 0;  // the keeper first: it starts from nothing
      return {!keepers_turn, keepers_turn};
    }
  }
  throw std::logic_error("turn_of: unknown scheme");
}

namespace {

SimRobotConfig with_learned_keeper(SimRobotConfig rc) {
  rc.keeper = KeeperLevel{0.0};  // the scripted keeper's robot and place; the learning keeper drives it
  return rc;
}

AgentLinkConfig learning_link(const Learner& shooter) {
  AgentLinkConfig link;
  link.agent_id = "shooter";
  link.layout = shooter.config().states;
  return link;
}

// The shooter's two players on one field each (a learning agent and a greedy one), the keeper's player driving either's keeper.
class CoLearningField {
 public:
  CoLearningField(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const CoLearningConfig& config)
      : config_(config),
        keeper_(keeper, config.body, Mode::kLearn, config.repeat_cap),
        channel_(shooter),
        learning_(learning_link(shooter), with_learned_keeper(rc), channel_),
        greedy_(shooter, with_learned_keeper(rc)),
        rng_(config.seed) {
    greedy_.agent().robot().body().drive_keeper(driver());
  }

  // Co-learning episode n (from 0); whether it met the learning keeper, and how it ended.
  struct Played {
    bool met_keeper = true;  // false: a replay against a scripted level
    Outcome outcome = Outcome::kRunning;
  };
  Played play(long long n) {
    const Turn turn = turn_of(config_, n);
    keeper_.set_mode(turn.keeper ? Mode::kLearn : Mode::kEval);
    if (!turn.shooter) return {true, against_keeper(greedy_.agent().robot(), [&] { return greedy_.play(sample_start(unit_draw(rng_), rng_), int(n)); })};
    const std::optional<int> script = replayed_level();
    SimRobot& robot = learning_.robot();
    if (script) {
      robot.set_keeper(config_.replay_levels.at(std::size_t(*script)));
      robot.body().drive_keeper({});
      return {false, learning_episode(n)};
    }
    robot.set_keeper(KeeperLevel{0.0});
    robot.body().drive_keeper(driver());
    return {true, against_keeper(robot, [&] { return learning_episode(n); })};
  }

 private:
  SimBody::KeeperDriver driver() {
    return [this](SimWorld& world, int index) { keeper_.drive(world, index); };
  }

  // A scripted level's index for a learning shooter's episode, or none (the learning keeper).
  std::optional<int> replayed_level() {
    if (config_.replay <= 0 || config_.replay_levels.empty() || unit_draw(rng_) >= config_.replay) return std::nullopt;
    return index_draw(rng_, int(config_.replay_levels.size()));
  }

  // One episode of the shooter's robot `robot` against the learning keeper, which ends with it.
  template <typename Episode>
  Outcome against_keeper(const SimRobot& robot, Episode&& episode) {
    keeper_.begin(std::uint32_t(++keeper_episodes_));
    const Outcome outcome = episode();
    keeper_.finish(robot.world(), outcome);
    return outcome;
  }

  Outcome learning_episode(long long n) {
    if (!learning_.begin_mission(std::uint32_t(++shooter_episodes_), std::uint64_t(n + 1) * 7919 + config_.seed)) {
      throw std::runtime_error("co_learning: the shooter's learner refused episode " + std::to_string(shooter_episodes_) + "'s mission");
    }
    while (learning_.has_action()) {
      const ActionResult r = learning_.step();
      if (r.terminated || r.truncated) return r.outcome;
    }
    throw std::runtime_error("co_learning: the shooter's learner left a report unanswered");
  }

  const CoLearningConfig& config_;
  KeeperPlayer keeper_;
  InProcessChannel channel_;
  InProcessAgent learning_;
  GreedyPlayer greedy_;
  std::mt19937_64 rng_;
  long long keeper_episodes_ = 0, shooter_episodes_ = 0;
};

}  // namespace

std::vector<CoLearningRow> co_learn(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const CoLearningConfig& config) {
  if (config.scheme == CoLearningScheme::kAlternating && config.block <= 0) throw std::invalid_argument("co_learn: block must be positive");
  if (config.curve_every <= 0) throw std::invalid_argument("co_learn: curve_every must be positive");
  CoLearningField field(shooter, keeper, rc, config);
  std::vector<CoLearningRow> rows;
  CoLearningRow row;
  long long goals = 0;
  for (long long n = 0; n < config.episodes; ++n) {
    const Turn turn = turn_of(config, n);
    row.shooter_learned = row.shooter_learned || turn.shooter;
    row.keeper_learned = row.keeper_learned || turn.keeper;
    const auto played = field.play(n);
    if (played.met_keeper) ++row.counted, goals += played.outcome == Outcome::kGoal;
    if ((n + 1) % config.curve_every != 0 && n + 1 != config.episodes) continue;
    row.episodes = n + 1;
    row.shooter_success = row.counted ? double(goals) / double(row.counted) : 0.0;
    row.keeper_saves = row.counted ? 1.0 - row.shooter_success : 0.0;
    if (config.curve_starts > 0) {
      EvalTally tally;
      row.greedy_goals_d1 = 1.0 - evaluate_keeper(shooter, keeper, rc, config.body, 1.0, config.curve_starts, config.curve_seed, tally);
    }
    rows.push_back(row);
    row = {};
    goals = 0;
  }
  return rows;
}

std::string curve_csv(const std::vector<CoLearningRow>& rows) {
  std::ostringstream out;
  out << "episodes,shooter_learned,keeper_learned,counted,shooter_success,keeper_saves,greedy_goals_d1\n";
  for (const CoLearningRow& r : rows) {
    out << r.episodes << ',' << int(r.shooter_learned) << ',' << int(r.keeper_learned) << ',' << r.counted << ',' << r.shooter_success
        << ',' << r.keeper_saves << ',' << r.greedy_goals_d1 << '\n';
  }
  return out.str();
}

}  // namespace vbrl
