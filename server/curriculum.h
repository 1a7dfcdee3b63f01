// curriculum.h: "learning from easy missions" (LEM, section 5.1), or uniform random starts.
//
// LEM walks a fixed list of stages, each a start difficulty d (docs/EVALUATION.md), from d = 0 (ball in
// front of the goal, robot behind it facing it) to d = 1 (anywhere on the field). The
// server measures the success of the learning episodes whose missions were drawn at the
// current stage; when the last `window` of them reach `advance_success`, the next mission
// is drawn from the next stage. A stage is never skipped, and the curriculum never goes
// back. `uniform` is the paper's failed baseline: every start at d = 1.
#pragma once

#include <deque>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vbrl {

enum class CurriculumKind { kLem, kUniform };

struct CurriculumConfig {
  CurriculumKind kind = CurriculumKind::kLem;
  std::vector<double> stages = {0.0, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8, 1.0};  // difficulty d
  int window = 60;               // learning episodes judged at a stage before it can advance
  double advance_success = 0.6;  // success over that window (exploration included) to advance
};

class Curriculum {
 public:
  explicit Curriculum(const CurriculumConfig& config);

  int stage() const { return stage_; }
  int stage_count() const { return int(config_.kind == CurriculumKind::kLem ? config_.stages.size() : 1); }
  double difficulty() const { return stage_difficulty(stage_); }  // d of the current stage
  double stage_difficulty(int stage) const;  // d of any stage (1 for uniform)
  long long episodes_at_stage() const { return episodes_at_stage_; }
  double window_success() const;  // success over the recent window at this stage, 0 if none

  // Records a learning episode whose mission was drawn at `mission_stage`. Results from an
  // earlier stage (missions handed out before an advance) are ignored. Returns true when
  // this result advanced the curriculum.
  bool record(int mission_stage, bool goal);

  nlohmann::json to_json() const;
  void restore(const nlohmann::json& saved);  // throws std::runtime_error on a bad document

 private:
  CurriculumConfig config_;
  int stage_ = 0;
  long long episodes_at_stage_ = 0;
  std::deque<bool> recent_;  // results at this stage, newest last, at most `window`
};

const char* curriculum_name(CurriculumKind k);

}  // namespace vbrl
