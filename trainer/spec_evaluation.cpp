// spec_evaluation.cpp: the greedy evaluation loop, one action per state change.
#include "trainer/spec_evaluation.h"

#include <random>
#include <stdexcept>

#include "common/start_sampler.h"

namespace vbrl {

StateMsg state_report(const std::string& id, std::uint32_t episode, std::uint32_t seq, int state,
                      const StateLayout& layout, Mode mode) {
  StateMsg m;
  m.agent_id = id;
  m.episode = episode;
  m.seq = seq;
  m.state = state;
  m.mode = mode;
  m.layout = layout.code();
  return m;
}

void fill(StateMsg& m, const ActionResult& r) {
  m.state = r.state;
  m.reward = r.reward;
  m.terminated = r.terminated;
  m.truncated = r.truncated;
  m.capped = r.capped;
  m.primitives = r.primitives;
}

bool aligned(const StateLayout& layout, int state) {
  const BinnedState s = layout.state(state);
  return s.ball_visible && s.goal_visible && s.ball_pos == s.goal_pos;
}

namespace {
void count(EvalTally& tally, Outcome outcome, bool seen_aligned) {
  const char* name = outcome_name(outcome);
  tally.outcomes[name] = tally.outcomes.value(name, 0) + 1;
  if (!seen_aligned) return;
  tally.aligned["episodes"] = tally.aligned.value("episodes", 0) + 1;
  tally.aligned["goals"] = tally.aligned.value("goals", 0) + int(outcome == Outcome::kGoal);
}
}  // namespace

Outcome play_greedy(Learner& learner, SimRobot& robot, const StartConfig& start, int j,
                    const std::function<void(const StateMsg& m)>& at) {
  const StateMsg first =
      state_report("eval", std::uint32_t(1000000 + j), 0, robot.begin_episode(start, std::uint64_t(j) + 1), learner.config().states, Mode::kEval);
  return finish_greedy(learner, robot, first, at);
}

Outcome finish_greedy(Learner& learner, SimRobot& robot, StateMsg m, const std::function<void(const StateMsg& m)>& at) {
  if (m.terminated || m.truncated) throw std::invalid_argument("finish_greedy: the report ends its episode; nothing is left to play");
  at(m);
  Answer a = learner.on_state(m);
  while (a.action) {
    const ActionResult result = robot.execute(*a.action);
    m.seq += 1;
    fill(m, result);
    at(m);
    a = learner.on_state(m);
    if (result.terminated || result.truncated) return result.outcome;
  }
  return Outcome::kRunning;  // the learner stopped answering (it never does for a valid report)
}

double evaluate(Learner& learner, const SimRobotConfig& rc, double d, int starts, std::uint64_t seed, EvalTally& tally) {
  const StateLayout& layout = rc.discretiser.layout;
  std::mt19937_64 rng(seed);
  SimRobot robot(rc);
  int goals = 0;
  for (int j = 0; j < starts; ++j) {
    bool seen_aligned = false;
    const Outcome outcome = play_greedy(learner, robot, sample_start(d, rng), j,
                                        [&](const StateMsg& m) { seen_aligned = seen_aligned || aligned(layout, int(m.state)); });
    count(tally, outcome, seen_aligned);
    goals += outcome == Outcome::kGoal;
  }
  return double(goals) / starts;
}

nlohmann::json evaluate_every_d(Learner& learner, const SimRobotConfig& rc, int starts, std::uint64_t seed, EvalTally* d1) {
  nlohmann::json success;
  for (const auto& [d, name] : kEvalDifficulties) {
    EvalTally tally;
    success[name] = evaluate(learner, rc, d, starts, seed, tally);
    if (d == 1.0 && d1) *d1 = tally;
  }
  return success;
}

}  // namespace vbrl
