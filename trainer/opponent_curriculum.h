// opponent_curriculum.h: LEM's second axis (issue 29, item 5): the opponent a learning shooter
// meets. The in-process trainer's robots first learn on the empty field; once the start
// curriculum (server/curriculum.h) has reached its last stage, they meet scripted keepers of
// growing speed (keeper_script.h), each as soon as they succeed against the one before.
//
// Rule: the levels are walked in the order given (e.g. none, still, 0.25, 0.5, 1). An episode
// meets the current level, or with probability `replay` one drawn uniformly from the levels
// before it (as LEM replays easy missions: what was learned against a slower keeper, or none,
// is kept). The stage advances when the start curriculum is at its last stage and the last
// `window` learning episodes that met the current level (exploration included) reach
// `advance_success`; replayed episodes and those begun before the last start stage do not
// count. It never goes back. Every draw comes from one generator seeded with `seed`, in the
// order of the calls, so a run is reproducible.
#pragma once

#include <cstdint>
#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "robot_agent/sim/keeper_script.h"

namespace vbrl {

struct OpponentCurriculumConfig {
  std::vector<std::optional<KeeperLevel>> levels;  // nullopt: no keeper; at least one level
  double advance_success = 0.5;  // success over the window at the current level to move on
  int window = 300;              // learning episodes judged at the current level
  double replay = 0.25;          // probability that an episode meets an earlier level instead
  std::uint64_t seed = 1;
};

// "none,still,0.25" -> the levels; throws std::invalid_argument naming a bad item.
std::vector<std::optional<KeeperLevel>> parse_keeper_levels(const std::string& list);
std::string keeper_level_name(const std::optional<KeeperLevel>& level);  // "none" or KeeperLevel::name()

class OpponentCurriculum {
 public:
  explicit OpponentCurriculum(const OpponentCurriculumConfig& config);

  // The level (an index into config.levels) the next learning episode meets.
  int draw();
  // One finished learning episode that met `level`; `last_start_stage`: whether the start
  // curriculum was at its last stage when it began. Returns true when it advanced the stage.
  bool record(int level, bool goal, bool last_start_stage);

  int stage() const { return stage_; }
  const std::optional<KeeperLevel>& level(int index) const { return config_.levels.at(std::size_t(index)); }
  // {"levels": [...], "stage": s, "advanced_at": [learning episodes recorded when each stage
  // after the first began], "window_success": w}
  nlohmann::json to_json() const;

 private:
  OpponentCurriculumConfig config_;
  std::mt19937_64 rng_;
  int stage_ = 0;
  long long recorded_ = 0;            // episodes recorded
  std::deque<bool> recent_;           // goals of the current level's counted episodes, newest last
  std::vector<long long> advanced_at_;
};

}  // namespace vbrl
