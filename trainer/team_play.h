// team_play.h: issue 29 item 6, two shooters of one team on one field, one table: both are
// agents of the shooter's Learner (one role), against a scripted keeper (keeper_script.h) or
// none, in one process without DDS. Used by the tool team_play and the tests.
//
// The field is the first shooter's world (its SimRobot, robot 0, on the in-process agent
// link); the teammate is a FieldRobot of the same build driving on PWS wheels, with a camera,
// discretiser and action repeat of its own (TeammatePlayer): before each primitive it looks
// at the world as the last primitive left it, reports to the Learner when its state changed
// or its action reached the repetition cap (as ActionRepeater does), and sets its wheels. So
// both decide at their own moments, primitive by primitive on one world, and the keeper, a
// script, slides before them. Each robot's camera sees the other as a yellow robot (in
// keeper=1 layouts, a teammate between the ball and the goal reads as a keeper would).
//
// One episode ends for both when the world's rules end it: a goal (reward 1 to both: the
// team scored, whoever pushed), the ball out, either shooter out (FieldRobot::
// out_ends_episode), or 60 s. Starts: the first shooter's from its mission (learning) or
// the evaluation's seeded starts; the teammate's robot pose anywhere on the field (d = 1's
// robot, sample_start), drawn from the team's own generator until it is clear of the first
// robot, the ball and the keeper (centres at least 30, 16 and 30 field units apart). With one shooter the
// teammate is absent and nothing else changes, so one and two shooters meet the same keeper
// from the same first starts. Deterministic under its seed.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/discretiser.h"
#include "robot_agent/sim/keeper_script.h"
#include "robot_agent/sim/sim_body.h"
#include "server/learner.h"
#include "trainer/player_reports.h"

namespace vbrl {

// The second shooter: a robot of the world driven through the Learner primitive by primitive.
class TeammatePlayer {
 public:
  TeammatePlayer(Learner& learner, const SimRobotConfig& rc, std::string agent_id = "mate");

  // The next drive() opens episode `episode` in `mode`, after a mission request in learning.
  void begin(std::uint32_t episode, Mode mode);
  // Before a primitive: see what the last one left, report when the action is done, set the wheels.
  void drive(SimWorld& world, int index);
  // The episode ended in `outcome`: the last report (reward 1 for the team's goal).
  void finish(const SimWorld& world, int index, Outcome outcome);

 private:
  int look(const SimWorld& world, int index);

  CameraConfig camera_;
  Discretiser discretiser_;
  PlayerReports reports_;
};

struct TeamConfig {
  int shooters = 2;                  // 1 or 2
  std::optional<KeeperLevel> keeper; // the scripted keeper, none: the empty field
  std::uint64_t seed = 1;            // teammate poses, noise seeds
};

// What a run of team episodes counted.
struct TeamTally {
  long long episodes = 0, goals = 0;
  long long primitives = 0;          // field time: primitives of 1/30 s
  long long contact_substeps = 0;    // substeps the two shooters touched (1/120 s each)
  long long contact_episodes = 0;    // episodes in which they touched at all
  double goals_per_minute() const { return primitives ? goals / (primitives / 1800.0) : 0.0; }
  double contact_seconds_per_minute() const { return primitives ? contact_substeps / 120.0 / (primitives / 1800.0) : 0.0; }
};

// Both shooters of one table on one field, learning (kLearn) or greedy (kEval).
class TeamField {
 public:
  TeamField(Learner& learner, const SimRobotConfig& rc, const TeamConfig& config, Mode mode);
  ~TeamField();
  TeamField(const TeamField&) = delete;
  TeamField& operator=(const TeamField&) = delete;

  // Learning: episode n (from 1), the first shooter's start from its mission; both learn.
  void learn(std::uint32_t n, TeamTally& tally);
  // Greedy: evaluation start j (episode 1000000 + j) from `start`.
  void evaluate(const StartConfig& start, int j, TeamTally& tally);

 private:
  struct Parts;
  void place_teammate(const StartConfig& start);
  void play(std::uint32_t episode, const StartConfig& start, std::uint64_t noise_seed, TeamTally& tally);
  std::unique_ptr<Parts> parts_;
};

// Learning episodes of the team, then nothing else; returns their tally.
TeamTally learn_team(Learner& learner, const SimRobotConfig& rc, const TeamConfig& config, long long episodes);
// Greedy episodes from `starts` seeded starts at d (spec_evaluation.h's draws): their tally.
TeamTally evaluate_team(Learner& learner, const SimRobotConfig& rc, const TeamConfig& config, double d, int starts, std::uint64_t seed);

}  // namespace vbrl
