// spec_evaluation.h: docs/EVALUATION.md's evaluation of a table in one process, without DDS: the
// server's Learner answering one simulated robot greedily from seeded starts at difficulty d.
// Shared by learn_in_process (learned tables) and expert_copy (tables copied from the
// true-geometry expert), with the report a simulated robot sends after each action.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "server/learner.h"
#include "robot_agent/sim/sim_robot.h"
#include "trainer/in_process_agent.h"
#include "trainer/in_process_channel.h"
#include "trainer/worker_threads.h"

namespace vbrl {

// The difficulties every report gives, with their JSON keys.
inline constexpr std::pair<double, const char*> kEvalDifficulties[] = {{0.0, "0"}, {0.3, "0.3"}, {0.6, "0.6"}, {1.0, "1"}};

// An aligned view: the ball and the goal both in view, the ball in the goal's image
// position bin (the robot behind the ball as seen from the goal, give or take a bin).
bool aligned(const StateLayout& layout, int state);

// What an evaluation counted besides its success rate: episodes per outcome, and the
// episodes that saw an aligned view at least once and the goals among them.
struct EvalTally {
  nlohmann::json outcomes = nlohmann::json::object();
  nlohmann::json aligned = {{"episodes", 0}, {"goals", 0}};
};

// One simulated robot played greedily by a Learner in the same process (the learner's
// evaluation rules apply), over the same agent link sim_agent --eval runs over DDS. Its agent
// id is "eval"; evaluation episode j is episode 1000000 + j with vision noise seed j + 1.
class GreedyPlayer {
 public:
  GreedyPlayer(Learner& learner, const SimRobotConfig& robot);

  // Episode j from `start`, to its end; returns how it ended.
  Outcome play(const StartConfig& start, int j);
  // The rest of an episode from a resume point (the report there not yet answered): a replay
  // of the policy search on a restored robot and learner record (policy_search.cpp). Throws
  // std::invalid_argument for a point whose report ends its episode (nothing is left to play).
  Outcome finish(const InProcessAgent::Resume& point);

  // The agent: its observer sees every report before the learner answers it.
  InProcessAgent& agent() { return agent_; }
  Learner& learner() { return learner_; }

 private:
  Outcome play_on();

  Learner& learner_;
  InProcessChannel channel_;
  InProcessAgent agent_;
};

// Sees every primitive of an evaluation: the start's index j and the primitive (traces).
using EvalTracer = std::function<void(int j, const PrimitiveTrace&)>;

// Greedy evaluation (the learner's evaluation rules apply) from `starts` starts drawn from
// `seed` at difficulty d; returns goals / starts. tracer, when set, sees every primitive.
// On `threads` threads (worker_threads.h): the starts are drawn first, in order; each thread
// plays the episodes it takes with its own copy of `learner` (which is only read), and the
// episodes' ends are counted in start order afterwards. An evaluation episode depends on the
// table, the rules and its start alone, so the rate and the tally are the same on any
// number of threads. With a tracer it runs on one thread: the tracer sees the episodes in order.
double evaluate(const Learner& learner, const SimRobotConfig& rc, double d, int starts, std::uint64_t seed, EvalTally& tally,
                const EvalTracer& tracer = {}, int threads = every_core());

// evaluate() at every d of kEvalDifficulties: {"0": rate, "0.3": rate, ...}. d1, when given,
// receives the d = 1 evaluation's tally; d1_tracer sees the d = 1 evaluation's primitives.
nlohmann::json evaluate_every_d(const Learner& learner, const SimRobotConfig& rc, int starts, std::uint64_t seed,
                                EvalTally* d1 = nullptr, const EvalTracer& d1_tracer = {}, int threads = every_core());

}  // namespace vbrl
