// checkpointer.h: qserver's store (store.h) and the checkpoints written into it. A checkpoint
// is copied from the Learner under the learner's mutex (the answer path waits only for the
// copy) and written outside it; the store has a mutex of its own, always taken after the
// learner's, never before. Checkpoints are numbered in the order taken: the tick and REQ_SAVE
// may write theirs in either order, and an older one never replaces a newer one. Each carries
// the moment it was taken (counters 'checkpoint_unix_s', seconds since 1970): what a crash
// afterwards loses is the learning since then (tests/test_crash.cpp). The finished episodes
// are appended to the store's log here too. Each role (roles.h) has its section of the store:
// a checkpoint holds every role's, each written whole, and each role resumes from its own.
// Used by ServerNode and the control service.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/checkpoint.h"
#include "server/episode_record.h"
#include "server/roles.h"
#include "server/store.h"

namespace vbrl {

struct CheckpointerConfig {
  std::string store_path = "vbrl.sqlite";
  // A SIGKILL loses at most this much learning (plus one checkpoint's write, milliseconds).
  double period_s = 1.0;
  std::int64_t episode_log_rows = 2'000'000;  // the episode log keeps the newest this many (about 100 B each)
};

class Checkpointer {
 public:
  using Clock = std::chrono::steady_clock;
  // Opens (or creates) the store and restores each role's checkpoint, if it holds one, into
  // that role's Learner;
  // then writes `settings` (qserver's effective options, kept_settings.h) as the store's meta
  // 'settings' unless null. StoreError when the store is foreign or damaged, std::runtime_error
  // when its checkpoint does not fit the learner (Learner::restore).
  Checkpointer(const CheckpointerConfig& config, Roles& roles, const nlohmann::json& settings);

  struct Taken {
    std::vector<Checkpoint> roles;  // one per role, in the roles' order
    std::uint64_t number = 0;  // in the order taken, from 1
  };
  // Every role's checkpoint now; the learner's mutex must be held.
  Taken take_locked(const Roles& roles);
  // take_locked when the period has passed since the last one taken so (always when `final`),
  // timing the copy; the learner's mutex must be held.
  std::optional<Taken> take_if_due_locked(const Roles& roles, Clock::time_point now, bool final);
  // Writes `taken` unless a newer one is in the store already. Takes the store's mutex.
  void write(const Taken& taken);
  // Role i's finished episodes into its section; takes the store's mutex.
  void append_episodes(std::size_t role, const std::vector<EpisodeRecord>& finished);

  const std::string& store_path() const { return store_.path(); }
  double copy_ms() const { return copy_ms_; }    // the last periodic checkpoint's copy, milliseconds
  double write_ms() const { return write_ms_; }  // the last checkpoint's write, milliseconds

 private:
  CheckpointerConfig config_;
  std::vector<std::string> sections_;  // the store section of each role: "" for the first, else its name
  std::mutex store_mutex_;  // guards store_ and written_
  Store store_;
  std::uint64_t written_ = 0;  // number of the checkpoint in store_
  std::uint64_t taken_ = 0;    // checkpoints taken (guarded by the learner's mutex)
  Clock::time_point last_due_;  // when the last periodic one was taken (guarded by the learner's mutex)
  std::atomic<double> copy_ms_{0}, write_ms_{0};
};

}  // namespace vbrl
