// spec_evaluation.cpp: the greedy evaluation loop, one action per state change.
#include "trainer/spec_evaluation.h"

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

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
      agent_(agent_link_config("eval", learner.config().states, AgentMode::kEval), robot, channel_) {}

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

namespace {

// How one evaluation episode ended, and whether it saw an aligned view on the way.
struct EpisodeEnd {
  Outcome outcome = Outcome::kRunning;
  bool seen_aligned = false;
};

// One thread's copy of the evaluated learner and the greedy player it answers. Held by
// pointer: the observer refers to the seat.
struct EvalSeat {
  EvalSeat(const Learner& evaluated, const SimRobotConfig& rc) : learner(evaluated), player(learner, rc) {
    const StateLayout* layout = &rc.discretiser.layout;
    player.agent().observe([this, layout](const vbrl_msg_StateReport& r) { seen_aligned = seen_aligned || aligned(*layout, r.state); });
  }
  EpisodeEnd play(const StartConfig& start, int j) {
    seen_aligned = false;
    playing = j;
    const Outcome outcome = player.play(start, j);
    return {outcome, seen_aligned};
  }

  Learner learner;
  GreedyPlayer player;
  bool seen_aligned = false;  // in the episode being played
  int playing = -1;           // that episode's start index j
};

}  // namespace

double evaluate(const Learner& learner, const SimRobotConfig& rc, double d, int starts, std::uint64_t seed, EvalTally& tally,
                const EvalTracer& tracer, int threads) {
  std::mt19937_64 rng(seed);
  std::vector<StartConfig> start_list;
  for (int j = 0; j < starts; ++j) start_list.push_back(sample_start(d, rng));
  const int workers = tracer ? 1 : std::max(threads, 1);
  std::vector<std::unique_ptr<EvalSeat>> seats;
  for (int w = 0; w < std::min(workers, starts); ++w) seats.push_back(std::make_unique<EvalSeat>(learner, rc));
  if (tracer && !seats.empty()) seats[0]->player.agent().robot().set_tracer([&, seat = seats[0].get()](const PrimitiveTrace& t) {
    tracer(seat->playing, t);
  });
  std::vector<EpisodeEnd> ends(std::size_t(std::max(starts, 0)));
  on_workers(workers, starts, [&](int w, int j) { ends[std::size_t(j)] = seats[std::size_t(w)]->play(start_list[std::size_t(j)], j); });
  int goals = 0;
  for (const EpisodeEnd& e : ends) {
    count(tally, e.outcome, e.seen_aligned);
    goals += e.outcome == Outcome::kGoal;
  }
  return double(goals) / starts;
}

nlohmann::json evaluate_every_d(const Learner& learner, const SimRobotConfig& rc, int starts, std::uint64_t seed, EvalTally* d1,
                                const EvalTracer& d1_tracer, int threads) {
  nlohmann::json success;
  for (const auto& [d, name] : kEvalDifficulties) {
    EvalTally tally;
    success[name] = evaluate(learner, rc, d, starts, seed, tally, d == 1.0 ? d1_tracer : EvalTracer{}, threads);
    if (d == 1.0 && d1) *d1 = tally;
  }
  return success;
}

}  // namespace vbrl
