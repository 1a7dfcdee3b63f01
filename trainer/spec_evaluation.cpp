// spec_evaluation.cpp: the greedy evaluation loop, one action per state change.
#include "trainer/spec_evaluation.h"

#include <random>
#include <stdexcept>

#include "common/start_sampler.h"

namespace vbrl {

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

GreedyPlayer::GreedyPlayer(Learner& learner, const SimRobotConfig& robot)
    : learner_(learner),
      channel_(learner),
      agent_({"eval", "", learner.config().states, AgentMode::kEval}, robot, channel_) {}

Outcome GreedyPlayer::play(const StartConfig& start, int j) {
  agent_.begin(std::uint32_t(1000000 + j), start, std::uint64_t(j) + 1);
  return play_on();
}

Outcome GreedyPlayer::finish(const InProcessAgent::Resume& point) {
  const vbrl_msg_StateReport& r = point.link.last_report();
  if (r.terminated || r.truncated) throw std::invalid_argument("GreedyPlayer::finish: the report ends its episode; nothing is left to play");
  agent_.resume(point);
  return play_on();
}

Outcome GreedyPlayer::play_on() {
  while (agent_.has_action()) {
    const ActionResult result = agent_.step();
    if (result.terminated || result.truncated) return result.outcome;
  }
  return Outcome::kRunning;  // the learner stopped answering (it never does for a valid report)
}

double evaluate(Learner& learner, const SimRobotConfig& rc, double d, int starts, std::uint64_t seed, EvalTally& tally,
                const EvalTracer& tracer) {
  const StateLayout& layout = rc.discretiser.layout;
  std::mt19937_64 rng(seed);
  GreedyPlayer player(learner, rc);
  bool seen_aligned = false;
  player.agent().observe([&](const vbrl_msg_StateReport& r) { seen_aligned = seen_aligned || aligned(layout, r.state); });
  int goals = 0;
  int j = 0;
  if (tracer) player.agent().robot().set_tracer([&](const PrimitiveTrace& t) { tracer(j, t); });
  for (; j < starts; ++j) {
    seen_aligned = false;
    const Outcome outcome = player.play(sample_start(d, rng), j);
    count(tally, outcome, seen_aligned);
    goals += outcome == Outcome::kGoal;
  }
  return double(goals) / starts;
}

nlohmann::json evaluate_every_d(Learner& learner, const SimRobotConfig& rc, int starts, std::uint64_t seed, EvalTally* d1,
                                const EvalTracer& d1_tracer) {
  nlohmann::json success;
  for (const auto& [d, name] : kEvalDifficulties) {
    EvalTally tally;
    success[name] = evaluate(learner, rc, d, starts, seed, tally, d == 1.0 ? d1_tracer : EvalTracer{});
    if (d == 1.0 && d1) *d1 = tally;
  }
  return success;
}

}  // namespace vbrl
