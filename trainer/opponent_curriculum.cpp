// opponent_curriculum.cpp: the keeper axis's draws and advances (see the header).
#include "trainer/opponent_curriculum.h"

#include <algorithm>
#include <stdexcept>

namespace vbrl {

std::vector<std::optional<KeeperLevel>> parse_keeper_levels(const std::string& list) {
  std::vector<std::optional<KeeperLevel>> levels;
  std::size_t from = 0;
  while (from <= list.size()) {
    const std::size_t comma = std::min(list.find(',', from), list.size());
    const std::string item = list.substr(from, comma - from);
    if (item == "none") {
      levels.emplace_back(std::nullopt);
    } else if (const auto level = parse_keeper_level(item)) {
      levels.emplace_back(level);
    } else {
      throw std::invalid_argument("keeper levels: '" + item + "' is not none, still or a fraction in (0, 1]");
    }
    from = comma + 1;
  }
  return levels;
}

std::string keeper_level_name(const std::optional<KeeperLevel>& level) { return level ? level->name() : "none"; }

OpponentCurriculum::OpponentCurriculum(const OpponentCurriculumConfig& config) : config_(config), rng_(config.seed) {
  if (config_.levels.empty()) throw std::invalid_argument("OpponentCurriculum: no keeper levels");
  if (config_.window < 1) throw std::invalid_argument("OpponentCurriculum: window must be at least 1");
}

int OpponentCurriculum::draw() {
  if (stage_ == 0) return 0;
  if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) >= config_.replay) return stage_;
  return std::uniform_int_distribution<int>(0, stage_ - 1)(rng_);
}

bool OpponentCurriculum::record(int level, bool goal, bool last_start_stage) {
  ++recorded_;
  if (level != stage_ || !last_start_stage) return false;
  recent_.push_back(goal);
  if (int(recent_.size()) > config_.window) recent_.pop_front();
  const bool last_level = stage_ + 1 >= int(config_.levels.size());
  const double success = double(std::count(recent_.begin(), recent_.end(), true)) / config_.window;
  if (last_level || int(recent_.size()) < config_.window || success < config_.advance_success) return false;
  ++stage_;
  recent_.clear();
  advanced_at_.push_back(recorded_);
  return true;
}

nlohmann::json OpponentCurriculum::to_json() const {
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& l : config_.levels) levels.push_back(keeper_level_name(l));
  const double success = recent_.empty() ? 0.0 : double(std::count(recent_.begin(), recent_.end(), true)) / double(recent_.size());
  return {{"levels", levels}, {"stage", stage_}, {"advanced_at", advanced_at_}, {"window_success", success},
          {"advance_success", config_.advance_success}, {"window", config_.window}, {"replay", config_.replay}};
}

}  // namespace vbrl
