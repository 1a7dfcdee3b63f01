// checkpointer.cpp: checkpoints taken, numbered, timed and written (checkpointer.h).
#include "server/checkpointer.h"

#include <spdlog/spdlog.h>

namespace vbrl {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Checkpointer::Checkpointer(const CheckpointerConfig& config, Learner& learner, const nlohmann::json& settings)
    : config_(config), store_(config.store_path), last_due_(Clock::now()) {
  if (const std::optional<Checkpoint> saved = store_.load_checkpoint()) {
    learner.restore(*saved);
    spdlog::info("resumed from {}: {} learning episodes, stage {} of 0..{}, table hash {:016x}", store_.path(),
                 learner.learn_episodes(), learner.curriculum().stage(), learner.curriculum().stage_count() - 1,
                 learner.table().hash());
  } else {
    spdlog::info("new store {}", store_.path());
  }
  if (!settings.is_null()) store_.save_settings(settings);
}

Checkpointer::Taken Checkpointer::take_locked(const Learner& learner) {
  Checkpoint c = learner.checkpoint();
  c.counters["checkpoint_unix_s"] = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return {std::move(c), ++taken_};
}

std::optional<Checkpointer::Taken> Checkpointer::take_if_due_locked(const Learner& learner, Clock::time_point now, bool final) {
  if (!final && std::chrono::duration<double>(now - last_due_).count() < config_.period_s) return std::nullopt;
  const auto start = Clock::now();
  Taken taken = take_locked(learner);
  last_due_ = now;
  copy_ms_ = ms_since(start);
  return taken;
}

void Checkpointer::write(const Taken& taken) {
  const auto start = Clock::now();
  std::lock_guard lock(store_mutex_);
  if (taken.number < written_) return;  // a newer one is there already
  store_.save_checkpoint(taken.checkpoint);
  written_ = taken.number;
  write_ms_ = ms_since(start);
}

void Checkpointer::append_episodes(const std::vector<EpisodeRecord>& finished) {
  if (finished.empty()) return;
  std::lock_guard lock(store_mutex_);
  store_.append_episodes(finished, config_.episode_log_rows);
}

}  // namespace vbrl
