// solo_shooter.h: the shooter that the tools of several robots on one field (learn_keeper,
// co_learn, team_play) first train alone: its command-line options, its LearnerConfig (a preset,
// optionally another layout) and its solo learning in process, optionally against a curriculum
// of scripted keepers (opponent_curriculum.h). One place, so the three tools train the same
// shooter from the same options.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "robot_agent/sim/sim_robot.h"
#include "server/learner.h"
#include "server/preset.h"
#include "trainer/opponent_curriculum.h"

namespace vbrl {

struct SoloShooterOptions {
  std::string preset = "rich-far";
  std::string states;             // the state layout; empty: the preset's
  long long episodes = 45000;     // learning episodes alone on the field
  std::uint64_t seed = 1;         // its learning seed; also seeds the keeper curriculum's draws
  int threads = 1;                // threads simulating its robots (the same result for any)
  std::string keeper_curriculum;  // scripted keepers of its solo learning, e.g. "none,still,0.25"; empty: none
};

// --shooter-preset, --shooter-states, --shooter-episodes, --shooter-threads, --keeper-curriculum
// and the seed under `seed_flag` (team_play's one --seed seeds the shooter and the teammate).
inline void add_solo_shooter_options(CLI::App& app, SoloShooterOptions& o, const std::string& seed_flag = "--shooter-seed") {
  app.add_option("--shooter-preset", o.preset, "the shooter's learning preset")->check(CLI::IsMember(preset_names()));
  app.add_option("--shooter-states", o.states, "the shooter's state layout (empty: the preset's)");
  app.add_option("--shooter-episodes", o.episodes, "the shooter's learning episodes alone on the field")->check(CLI::PositiveNumber);
  app.add_option(seed_flag, o.seed, "the shooter's learning seed");
  app.add_option("--shooter-threads", o.threads, "threads simulating the shooter's solo learning (the same result for any)")
      ->check(CLI::Range(1, 64));
  app.add_option("--keeper-curriculum", o.keeper_curriculum, "the scripted keepers of the shooter's solo learning (empty: none)");
}

class SoloShooter {
 public:
  // Throws std::invalid_argument naming what is wrong with the layout or the keeper curriculum.
  explicit SoloShooter(const SoloShooterOptions& o);

  // Learns o.episodes episodes; returns the wall time it took, in seconds.
  double learn();

  const LearnerConfig& config() const { return config_; }
  Learner& learner() { return *learner_; }
  // Its robot: SimRobot's defaults with the shooter's layout.
  const SimRobotConfig& robot() const { return robot_; }
  // The keeper curriculum of its solo learning, if the options named one.
  const std::optional<OpponentCurriculum>& opponents() const { return opponents_; }

 private:
  SoloShooterOptions options_;
  LearnerConfig config_;
  SimRobotConfig robot_;
  std::optional<OpponentCurriculum> opponents_;
  std::unique_ptr<Learner> learner_;
};

}  // namespace vbrl
