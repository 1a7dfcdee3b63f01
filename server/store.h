// store.h: the server's persistent state in one SQLite file: the Q table, the curriculum,
// counters and config (opaque JSON documents), and the episode log. qserver saves checkpoints
// and appends episodes so a restart resumes where it left off; qctl load reads another store's
// checkpoint; learning_curve reads the episode log.
//
// Schema (version kStoreSchemaVersion, kept in meta as key "schema_version"):
//   meta(key TEXT PRIMARY KEY, value TEXT)      schema_version, state_layout, curriculum, counters,
//                                                config, checksum, settings
//   q_values(state, action, value REAL)          one row per (s, a), 319 x 9 = 2871 rows
//   episodes(id AUTOINCREMENT, agent_id, ...)    one row per EpisodeRecord, in arrival order
// meta 'settings' (a JSON object: qserver's effective options of its latest start, by option name
// without dashes, kept_settings.h) came later in schema version 1: a store without it reads as
// before, and gets it at its next qserver start, so no migration is needed.
// Roles (roles.h): the tables above are the server's first role's (the shooter's); every other
// role's checkpoint and episodes are in a section of its own, tables role_<name>_meta,
// role_<name>_q_values and role_<name>_episodes of the same columns, made by its first
// checkpoint; a store without them (every store from before roles) reads as before.
// The tables are plain so a user can read them with the sqlite3 command-line tool.
//
// A file that is not SQLite, not a vbrl store, or of a schema version this build does not read
// is never written: opening it throws StoreError. Every checkpoint carries a checksum over its
// table and documents (meta 'checksum', FNV-1a 64): one that does not match (a flipped bit) is
// refused on load, naming the store. Versions: 1 is the schema before and while checksums came
// in, so a version-1 checkpoint may lack one (a store from before checksums: loaded unverified
// with a warning, as documented since checksums came); version 2 (kStoreSchemaVersion) means
// "every checkpoint carries its checksum", so a version-2 checkpoint without one was edited
// behind the store's back and is refused, the file untouched. The first checkpoint saved into
// a version-1 store writes its checksum and version 2 in one transaction. Caveat of SQLite's REAL affinity: a Q value of -0.0 is stored as
// the integer 0 and comes back as +0.0 (equal as a value; every other double is bit-identical).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "server/checkpoint.h"
#include "server/episode_record.h"
#include "server/q_table.h"
#include "common/state_layout.h"

namespace vbrl {

inline constexpr int kStoreSchemaVersion = 2;       // written by this build: checksums required
inline constexpr int kOldestReadableSchemaVersion = 1;  // read, and upgraded by the next checkpoint

// The outside world went wrong: unreadable, foreign, damaged or newer file, or a failed write.
// The message names the file and what is wrong.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Store {
 public:
  // A second process (qctl, learning_curve) may hold a lock for a moment.
  static constexpr std::chrono::milliseconds kDefaultBusyTimeout{5000};
  enum class Mode {
    kReadWrite,  // creates the file if missing; WAL journal, synchronous=NORMAL
    kReadOnly,   // the file must exist and be a vbrl store; nothing is ever written
  };

  // busy_timeout: how long a statement waits for another process's lock before it fails.
  explicit Store(const std::string& path, Mode mode = Mode::kReadWrite,
                 std::chrono::milliseconds busy_timeout = kDefaultBusyTimeout);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  const std::string& path() const { return path_; }

  // nullopt for a store that never saw a checkpoint. Throws StoreError when a checkpoint is
  // there but incomplete or damaged (missing rows, non-finite values, unparsable JSON, a
  // mismatched checksum, or none in a version-2 store).
  // role: the section of a role other than the server's first (roles.h); empty: the first's.
  std::optional<Checkpoint> load_checkpoint(std::string_view role = {}) const;

  // Replaces the checkpoint in one transaction: all of it or none. A table with a non-finite
  // value is refused (StoreError) before anything is written. This process is assumed to be
  // the file's only writer: after the first save only changed rows are written (a row
  // changed behind its back then fails the next load's checksum). A version-1 store becomes
  // version 2 in the same transaction.
  void save_checkpoint(const Checkpoint& checkpoint, std::string_view role = {});

  // Appends in one transaction, in the given order; with keep_latest > 0 the log then holds
  // at most that many rows, the oldest dropped (so no stream of episodes fills the disk).
  void append_episodes(const std::vector<EpisodeRecord>& records, std::int64_t keep_latest = 0, std::string_view role = {});

  // meta 'settings': nullopt when absent (a new store, or one written before settings were
  // kept); StoreError when it is not a JSON object.
  std::optional<nlohmann::json> settings() const;
  void save_settings(const nlohmann::json& settings);  // replaces them, in one transaction

  std::vector<EpisodeRecord> episodes(bool eval, std::string_view role = {}) const;  // in arrival order
  std::vector<EpisodeRecord> all_episodes() const;       // learning and evaluation, in arrival order
  std::int64_t episode_count(bool eval) const;

 private:
  class Database;  // RAII sqlite3 connection, defined in store.cpp
  std::string path_;
  std::unique_ptr<Database> db_;
  // The table as this Store last saved it (-0.0 as +0.0): the next save writes only the rows
  // that changed. Empty until the first save, which rewrites every row.
  std::map<std::string, QValues, std::less<>> saved_q_;  // by role section ("" the first)
};

// The checkpoint of another store, opened read-only (qctl load FILE). Throws StoreError when the
// file cannot be read, is not a vbrl store, or holds no checkpoint.
Checkpoint read_checkpoint_file(const std::string& path,
                                std::chrono::milliseconds busy_timeout = Store::kDefaultBusyTimeout);

}  // namespace vbrl
