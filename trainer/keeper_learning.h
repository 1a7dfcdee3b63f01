// keeper_learning.h: the learning goalkeeper of issue 29 in one process: its own Learner and
// table (server/learner.h) in the keeper's layout (common/keeper_layout.h), its body on the
// shooter's field (robot_agent/sim/keeper_body.h), learning against the shooter's greedy
// policy (a frozen table: the shooter's Learner answers evaluation episodes, which change
// nothing it learned). Used by learn_keeper and the tests.
//
// One episode is one shooter episode. The keeper acts as the shooter does (section 4.1b): it
// holds an action until its own state changes or repeat_cap primitives pass (a capped
// action is the transition s -> s), then reports to its Learner and takes the answer; the
// shooter's repeater runs on its own states, so the two decide at their own moments, both
// primitive by primitive on one world. Before each primitive the keeper looks (robot 0 is
// the shooter) and slides; when the shooter's episode ends the keeper's ends with it,
// terminated, rewarded by keeper_reward (keeper_body.h). Its reports go straight to its
// Learner (trainer/player_reports.h).
// In learning, each episode first asks the keeper's Learner for a mission: its curriculum is
// uniform (one stage), so the mission only counts the episode for the exploration schedule
// (epsilon decays with the episodes finished); the start is the trainer's, shared with the
// shooter. Single-threaded and seeded: a run is a function of its options.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "robot_agent/sim/keeper_body.h"
#include "server/learner.h"
#include "trainer/player_reports.h"
#include "trainer/spec_evaluation.h"

namespace vbrl {

// The keeper's learning: the paper's rules but where said (the defaults are the values run).
LearnerConfig keeper_learner_config();

// The keeper's side of its episodes, answered by its Learner.
class KeeperPlayer {
 public:
  KeeperPlayer(Learner& learner, const KeeperBodyConfig& body, Mode mode, int repeat_cap = 30);

  // The next drive() opens episode `episode` (from 1), after a mission request in learning.
  void begin(std::uint32_t episode);
  // Before a primitive: look, report when the action is done, slide (SimBody's keeper driver).
  void drive(SimWorld& world, int keeper_index);
  // The shooter's episode ended in `outcome`: the keeper's last report.
  void finish(const SimWorld& world, Outcome outcome);
  // Learning or greedy from the next begin() on (co-learning freezes and thaws it, co_learning.h).
  void set_mode(Mode mode) { mode_ = mode; }
  Mode mode() const { return mode_; }

  const KeeperBody& body() const { return body_; }
  int action() const { return reports_.action(); }  // the action in hand, -1 before the episode opens
  int state() const { return reports_.state(); }    // the state it was answered in

 private:
  KeeperBody body_;
  Mode mode_;
  PlayerReports reports_;
  int keeper_index_ = 1;  // its robot index in the world, from the driver's calls
};

// A shooter played greedily by its Learner and a keeper on one field.
class KeeperMatch {
 public:
  // rc: the shooter's robot; its keeper is replaced by the learning one (placed as the scripted keeper).
  KeeperMatch(Learner& shooter, Learner& keeper, SimRobotConfig rc, const KeeperBodyConfig& body, Mode keeper_mode);
  KeeperMatch(const KeeperMatch&) = delete;
  KeeperMatch& operator=(const KeeperMatch&) = delete;

  // Shooter episode j (GreedyPlayer's numbering) from `start`, the keeper's episode j + 1.
  Outcome play(const StartConfig& start, int j);
  // Sees the world after the keeper's every decision, before the primitive (traces): the
  // episode's j, the world, the keeper's robot index and the keeper.
  using Observer = std::function<void(int j, const SimWorld& world, int keeper_index, const KeeperPlayer& keeper)>;
  void observe(Observer observer) { observer_ = std::move(observer); }
  KeeperPlayer& keeper() { return keeper_; }
  GreedyPlayer& shooter() { return shooter_; }

 private:
  static SimRobotConfig with_keeper(SimRobotConfig rc);
  KeeperPlayer keeper_;
  GreedyPlayer shooter_;
  Observer observer_;
  int j_ = 0;  // the episode in play
};

// A scripted shooter's episode against the keeper from a start, to its end: it calls
// keeper.begin(episode), drives the keeper before each primitive and finishes it (for example
// research/expert_against_keeper.h).
using ScriptedShooter = std::function<Outcome(const StartConfig& start, std::uint32_t episode, KeeperPlayer& keeper)>;

struct KeeperLearningConfig {
  long long episodes = 20000;  // keeper learning episodes
  std::uint64_t seed = 1;      // the starts: d uniform in [0, 1], then sample_start(d)
  KeeperBodyConfig body;
  int repeat_cap = 30;         // primitives, as the shooter's
  // The share of learning episodes played against `scripted` instead of the frozen shooter
  // (drawn per episode from the starts' stream); 0: the frozen shooter only.
  double scripted_share = 0.0;
  ScriptedShooter scripted;
};

// Learns the keeper against the shooter's greedy policy.
void learn_keeper(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const KeeperLearningConfig& config);

// The keeper greedy (its evaluation rules) against the shooter greedy from `starts` starts of
// difficulty d drawn from `seed` as evaluate() draws them (spec_evaluation.h: the same starts
// and shooter episode numbers); returns the save rate, shots not scored / starts.
double evaluate_keeper(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const KeeperBodyConfig& body, double d,
                       int starts, std::uint64_t seed, EvalTally& tally, const KeeperMatch::Observer& observer = {});

// At every d of kEvalDifficulties: {"0": save rate, ...}; outcomes, when given, gets the
// outcome counts per d ({"0": {"goal": n, ...}, ...}); d1_tracer sees the d = 1 evaluation.
nlohmann::json evaluate_keeper_every_d(Learner& shooter, Learner& keeper, const SimRobotConfig& rc, const KeeperBodyConfig& body,
                                       int starts, std::uint64_t seed, nlohmann::json* outcomes = nullptr,
                                       const KeeperMatch::Observer& d1_tracer = {});

}  // namespace vbrl
