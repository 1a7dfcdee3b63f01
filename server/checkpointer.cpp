// checkpointer.cpp: checkpoints taken, numbered, timed and written (checkpointer.h).
#include "server/checkpointer.h"

#include <spdlog/spdlog.h>

namespace vbrl {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Checkpointer::Checkpointer(const CheckpointerConfig& config, Roles& roles, const nlohmann::json& settings)
    : config_(config), store_(config.store_path), last_due_(Clock::now()) {
  for (std::size_t i = 0; i < roles.size(); ++i) {
    sections_.push_back(i == 0 ? std::string() : roles.name(i));
    Learner& learner = roles.learner(i);
    if (const std::optional<Checkpoint> saved = store_.load_checkpoint(sections_[i])) {
      learner.restore(*saved);
      spdlog::info("role {} resumed from {}: {} learning episodes, stage {} of 0..{}, table hash {:016x}", roles.name(i),
                   store_.path(), learner.learn_episodes(), learner.curriculum().stage(), learner.curriculum().stage_count() - 1,
                   learner.table().hash());
    } else {
      spdlog::info("role {}: nothing learned in {} yet", roles.name(i), store_.path());
    }
  }
  if (!settings.is_null()) store_.save_settings(settings);
}

Checkpointer::Taken Checkpointer::take_locked(const Roles& roles) {
  const double now_unix_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  Taken taken{{}, ++taken_};
  for (std::size_t i = 0; i < roles.size(); ++i) {
    taken.roles.push_back(roles.learner(i).checkpoint());
    taken.roles.back().counters["checkpoint_unix_s"] = now_unix_s;
  }
  return taken;
}

std::optional<Checkpointer::Taken> Checkpointer::take_if_due_locked(const Roles& roles, Clock::time_point now, bool final) {
  if (!final && std::chrono::duration<double>(now - last_due_).count() < config_.period_s) return std::nullopt;
  const auto start = Clock::now();
  Taken taken = take_locked(roles);
  last_due_ = now;
  copy_ms_ = ms_since(start);
  return taken;
}

void Checkpointer::write(const Taken& taken) {
  const auto start = Clock::now();
  std::lock_guard lock(store_mutex_);
  if (taken.number < written_) return;  // a newer one is there already
  for (std::size_t i = 0; i < taken.roles.size() && i < sections_.size(); ++i) store_.save_checkpoint(taken.roles[i], sections_[i]);
  written_ = taken.number;
  write_ms_ = ms_since(start);
}

void Checkpointer::append_episodes(std::size_t role, const std::vector<EpisodeRecord>& finished) {
  if (finished.empty()) return;
  std::lock_guard lock(store_mutex_);
  store_.append_episodes(finished, config_.episode_log_rows, sections_.at(role));
}

}  // namespace vbrl
