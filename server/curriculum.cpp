// curriculum.cpp: the LEM stage walk and its persistence.
#include "server/curriculum.h"

#include <algorithm>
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

double Curriculum::success(const Window& w) {
  if (w.recent.empty()) return 0.0;
  return double(std::count(w.recent.begin(), w.recent.end(), true)) / double(w.recent.size());
}

double Curriculum::window_success() const {
  if (windows_.empty()) return 0.0;
  double lowest = 1.0;
  for (const auto& [who, w] : windows_) lowest = std::min(lowest, success(w));
  return lowest;
}

void Curriculum::forget_idle(double now_s) {
  std::erase_if(windows_, [&](const auto& entry) { return now_s - entry.second.last_s > config_.contributor_idle_s; });
  while (windows_.size() > kMaxContributors) {
    const auto oldest = std::min_element(windows_.begin(), windows_.end(),
                                         [](const auto& a, const auto& b) { return a.second.last_s < b.second.last_s; });
    windows_.erase(oldest);
  }
}

// Every live contributor has judged `window` episodes at this stage, each at advance_success.
bool Curriculum::ready_to_advance() const {
  if (windows_.empty()) return false;
  return std::all_of(windows_.begin(), windows_.end(), [&](const auto& entry) {
    return int(entry.second.recent.size()) >= config_.window && success(entry.second) >= config_.advance_success;
  });
}

bool Curriculum::record(int mission_stage, bool goal, const std::string& contributor, double now_s) {
  if (mission_stage != stage_) return false;
  ++episodes_at_stage_;
  Window& w = windows_[contributor];
  w.recent.push_back(goal);
  w.last_s = now_s;
  if (int(w.recent.size()) > config_.window) w.recent.pop_front();
  forget_idle(now_s);
  const bool last_stage = stage_ + 1 >= stage_count();
  if (last_stage || !ready_to_advance()) return false;
  ++stage_;
  episodes_at_stage_ = 0;
  windows_.clear();
  return true;
}

nlohmann::json Curriculum::to_json() const {
  return {{"kind", curriculum_name(config_.kind)},
          {"stage", stage_},
          {"episodes_at_stage", episodes_at_stage_},
          {"windows", windows_json()}};
}

nlohmann::json Curriculum::windows_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [who, w] : windows_) {
    out.push_back({{"contributor", who}, {"recent", std::vector<bool>(w.recent.begin(), w.recent.end())}, {"last_s", w.last_s}});
  }
  return out;
}

// A document from before contributors kept one window ("recent"): it is the window of the
// unnamed contributor.
void Curriculum::restore_windows(const nlohmann::json& saved) {
  windows_.clear();
  if (!saved.contains("windows")) {
    const auto recent = saved.at("recent").get<std::vector<bool>>();
    windows_[""].recent.assign(recent.begin(), recent.end());
  } else {
    for (const nlohmann::json& w : saved.at("windows")) {
      const auto recent = w.at("recent").get<std::vector<bool>>();
      Window& kept = windows_[w.at("contributor").get<std::string>()];
      kept.recent.assign(recent.begin(), recent.end());
      kept.last_s = w.at("last_s").get<double>();
    }
  }
  for (auto& [who, w] : windows_) {
    while (int(w.recent.size()) > config_.window) w.recent.pop_front();
  }
  while (windows_.size() > kMaxContributors) windows_.erase(windows_.begin());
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
    restore_windows(saved);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("bad curriculum document in store: ") + e.what());
  }
}

}  // namespace vbrl
