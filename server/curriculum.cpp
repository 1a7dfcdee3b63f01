// curriculum.cpp: the LEM stage walk and its persistence.
#include "server/curriculum.h"

#include <numeric>
#include <stdexcept>

#include "server/stored_json.h"

namespace vbrl {

const char* curriculum_name(CurriculumKind k) { return k == CurriculumKind::kLem ? "lem" : "uniform"; }

Curriculum::Curriculum(const CurriculumConfig& config) : config_(config) {
  if (config_.stages.empty()) throw std::invalid_argument("curriculum needs at least one stage");
  if (config_.window < 1) throw std::invalid_argument("curriculum window must be >= 1");
}

double Curriculum::stage_difficulty(int stage) const {
  return config_.kind == CurriculumKind::kLem ? config_.stages.at(std::size_t(stage)) : 1.0;
}

double Curriculum::window_success() const {
  if (recent_.empty()) return 0.0;
  return double(std::count(recent_.begin(), recent_.end(), true)) / double(recent_.size());
}

bool Curriculum::record(int mission_stage, bool goal) {
  if (mission_stage != stage_) return false;
  ++episodes_at_stage_;
  recent_.push_back(goal);
  if (int(recent_.size()) > config_.window) recent_.pop_front();
  const bool last_stage = stage_ + 1 >= stage_count();
  if (last_stage || int(recent_.size()) < config_.window || window_success() < config_.advance_success) return false;
  ++stage_;
  episodes_at_stage_ = 0;
  recent_.clear();
  return true;
}

nlohmann::json Curriculum::to_json() const {
  return {{"kind", curriculum_name(config_.kind)},
          {"stage", stage_},
          {"episodes_at_stage", episodes_at_stage_},
          {"recent", std::vector<bool>(recent_.begin(), recent_.end())}};
}

void Curriculum::restore(const nlohmann::json& saved) {
  try {
    const std::string kind = saved.at("kind").get<std::string>();
    if (kind != curriculum_name(config_.kind)) {
      throw std::runtime_error("store was trained with curriculum '" + kind + "', not '" +
                               curriculum_name(config_.kind) + "'");
    }
    const int stage = stored_integer_at<int>(saved, "stage");
    if (stage < 0 || stage >= stage_count()) throw std::runtime_error("stored stage " + std::to_string(stage) + " out of range");
    stage_ = stage;
    episodes_at_stage_ = stored_integer_at<long long>(saved, "episodes_at_stage");
    const auto recent = saved.at("recent").get<std::vector<bool>>();
    recent_.assign(recent.begin(), recent.end());
    while (int(recent_.size()) > config_.window) recent_.pop_front();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("bad curriculum document in store: ") + e.what());
  }
}

}  // namespace vbrl
