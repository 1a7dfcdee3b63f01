// spec_evaluation.h: SPEC section 2's evaluation of a table in one process, without DDS: the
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
#include "robot_agent/sim_robot.h"

namespace vbrl {

// The difficulties every report gives, with their JSON keys.
inline constexpr std::pair<double, const char*> kEvalDifficulties[] = {{0.0, "0"}, {0.3, "0.3"}, {0.6, "0.6"}, {1.0, "1"}};

// A robot's report as the server decodes it, and its action's result.
StateMsg state_report(const std::string& id, std::uint32_t episode, std::uint32_t seq, int state,
                      const StateLayout& layout, Mode mode);
void fill(StateMsg& m, const ActionResult& r);

// An aligned view: the ball and the goal both in view, the ball in the goal's image
// position bin (the robot behind the ball as seen from the goal, give or take a bin).
bool aligned(const StateLayout& layout, int state);

// What an evaluation counted besides its success rate: episodes per outcome, and the
// episodes that saw an aligned view at least once and the goals among them.
struct EvalTally {
  nlohmann::json outcomes = nlohmann::json::object();
  nlohmann::json aligned = {{"episodes", 0}, {"goals", 0}};
};

// One greedy episode (the learner's evaluation rules apply) from `start`, as evaluation
// episode number j (vision noise seed j + 1); at(m) is called with every report m the robot
// sends, the first one included, before the learner answers it. Returns how the episode ended.
Outcome play_greedy(Learner& learner, SimRobot& robot, const StartConfig& start, int j,
                    const std::function<void(const StateMsg& m)>& at);

// The rest of a greedy episode from report m, which the learner has not yet answered; at is
// called as in play_greedy, from m on. play_greedy is this from the first report; a replay
// calls it on a restored robot and learner record (policy_search.cpp). Throws
// std::invalid_argument for a report that ends its episode (its outcome is not in it).
Outcome finish_greedy(Learner& learner, SimRobot& robot, StateMsg m, const std::function<void(const StateMsg& m)>& at);

// Greedy evaluation (the learner's evaluation rules apply) from `starts` starts drawn from
// `seed` at difficulty d; returns goals / starts.
double evaluate(Learner& learner, const SimRobotConfig& rc, double d, int starts, std::uint64_t seed, EvalTally& tally);

// evaluate() at every d of kEvalDifficulties: {"0": rate, "0.3": rate, ...}. d1, when given,
// receives the d = 1 evaluation's tally.
nlohmann::json evaluate_every_d(Learner& learner, const SimRobotConfig& rc, int starts, std::uint64_t seed,
                                EvalTally* d1 = nullptr);

}  // namespace vbrl
