// curriculum.h: "learning from easy missions" (LEM, section 5.1), or uniform random starts.
//
// LEM walks a fixed list of stages, each a start difficulty d (docs/EVALUATION.md), from d = 0 (ball in
// front of the goal, robot behind it facing it) to d = 1 (anywhere on the field). The
// server measures the success of the learning episodes whose missions were drawn at the
// current stage; when the last `window` of them reach `advance_success`, the next mission
// is drawn from the next stage. A stage is never skipped, and the curriculum never goes
// back. `uniform` is the paper's failed baseline: every start at d = 1.
//
// The window counts contributors, not reports: each contributor (the DDS participant that
// reported the episode; the in-process trainer is one) has a window of its own, and a stage
// advances only when every live contributor's window is full and reaches advance_success. A
// participant that invents goals cannot move anyone's starts while an honest one is still
// failing at the stage; with a single contributor this is the one-window rule. A contributor
// with no result for contributor_idle_s (the learner's wall clock) no longer counts, and its
// window is dropped, as it is at once when the contributor leaves (forget()); at most
// kMaxContributors windows are kept (the oldest dropped first).
#pragma once

#include <deque>
#include <map>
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
  double contributor_idle_s = 60.0;  // a contributor silent this long (wall clock, s) no longer counts
};

class Curriculum {
 public:
  explicit Curriculum(const CurriculumConfig& config);

  int stage() const { return stage_; }
  int stage_count() const { return int(config_.kind == CurriculumKind::kLem ? config_.stages.size() : 1); }
  double difficulty() const { return stage_difficulty(stage_); }  // d of the current stage
  double stage_difficulty(int stage) const;  // d of any stage (1 for uniform)
  long long episodes_at_stage() const { return episodes_at_stage_; }
  // The success the advance is judged on: the lowest of the contributors' windows at this
  // stage (a single contributor's window success), 0 if none.
  double window_success() const;
  std::size_t contributors() const { return windows_.size(); }
  static constexpr std::size_t kMaxContributors = 256;

  // Records a learning episode whose mission was drawn at `mission_stage`, reported by
  // `contributor` at wall-clock time now_s (s). Results from an earlier stage (missions handed
  // out before an advance) are ignored. Returns true when this result advanced the curriculum.
  bool record(int mission_stage, bool goal, const std::string& contributor = {}, double now_s = 0.0);
  // The contributor is gone (its DDS participant has no agent left on the server): its window
  // no longer holds the stage back. An agent process that exits mid-stage with a part-filled
  // window used to hold every other one back for contributor_idle_s.
  void forget(const std::string& contributor) { windows_.erase(contributor); }

  nlohmann::json to_json() const;
  void restore(const nlohmann::json& saved);  // throws std::runtime_error on a bad document

 private:
  CurriculumConfig config_;
  int stage_ = 0;
  long long episodes_at_stage_ = 0;
  struct Window {
    std::deque<bool> recent;  // the contributor's results at this stage, newest last, at most `window`
    double last_s = 0;        // wall clock of its newest result (s)
  };
  void forget_idle(double now_s);
  bool ready_to_advance() const;
  static double success(const Window& w);
  nlohmann::json windows_json() const;
  void restore_windows(const nlohmann::json& saved);

  std::map<std::string, Window> windows_;  // by contributor
};

const char* curriculum_name(CurriculumKind k);

}  // namespace vbrl
