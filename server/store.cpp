// store.cpp: the SQLite store behind store.h, written against the SQLite C API. Three small
// RAII classes own the connection, the prepared statements and the transactions; every failed
// call throws StoreError naming the file, what was being done, and sqlite3_errmsg.
#include "server/store.h"

#include <sqlite3.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <string_view>
#include <utility>

#include "common/action_space.h"
#include "common/role_name.h"

namespace vbrl {
namespace {

constexpr const char* kSchemaVersionKey = "schema_version";
constexpr const char* kChecksumKey = "checksum";  // checkpoint_checksum() of the checkpoint
constexpr const char* kSettingsKey = "settings";  // qserver's effective options (kept_settings.h)

const char* const kCreateSchemaSql = R"sql(
  CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT);
  CREATE TABLE IF NOT EXISTS q_values(state INTEGER, action INTEGER, value REAL,
                                      PRIMARY KEY(state, action));
  CREATE TABLE IF NOT EXISTS episodes(id INTEGER PRIMARY KEY AUTOINCREMENT, agent_id TEXT,
                                      episode INTEGER, eval INTEGER, stage INTEGER,
                                      difficulty REAL, goal INTEGER, truncated INTEGER,
                                      actions INTEGER, primitives INTEGER, epsilon REAL,
                                      wall_s REAL);
)sql";

// The tables of one role's checkpoint and episode log (roles.h): the first role's are the
// store's own (meta, q_values, episodes: every store from before roles), any other role's
// are named role_<name>_meta, _q_values, _episodes and made by its first checkpoint. Role
// names are [a-z0-9_] (common/role_name.h), so they are safe in an SQL identifier.
struct Section {
  std::string meta = "meta", q_values = "q_values", episodes = "episodes";
  bool first = true;
};

Section section_of(std::string_view role) {
  if (role.empty()) return {};
  if (!valid_role_name(role)) throw StoreError("store: invalid role name '" + std::string(role) + "'");
  const std::string prefix = "role_" + std::string(role) + "_";
  return {prefix + "meta", prefix + "q_values", prefix + "episodes", false};
}

std::string section_schema_sql(const Section& t) {
  return "CREATE TABLE IF NOT EXISTS " + t.meta + "(key TEXT PRIMARY KEY, value TEXT);"
         "CREATE TABLE IF NOT EXISTS " + t.q_values + "(state INTEGER, action INTEGER, value REAL, PRIMARY KEY(state, action));"
         "CREATE TABLE IF NOT EXISTS " + t.episodes + "(id INTEGER PRIMARY KEY AUTOINCREMENT, agent_id TEXT, episode INTEGER,"
         " eval INTEGER, stage INTEGER, difficulty REAL, goal INTEGER, truncated INTEGER, actions INTEGER,"
         " primitives INTEGER, epsilon REAL, wall_s REAL);";
}

struct TableSchema {
  const char* name;
  std::vector<std::string> columns;
};

// What load and append rely on; checked on open so a damaged file fails early and clearly.
const std::vector<TableSchema>& required_tables() {
  static const std::vector<TableSchema> tables = {
      {"meta", {"key", "value"}},
      {"q_values", {"state", "action", "value"}},
      {"episodes",
       {"id", "agent_id", "episode", "eval", "stage", "difficulty", "goal", "truncated",
        "actions", "primitives", "epsilon", "wall_s"}},
  };
  return tables;
}

std::string store_message(const std::string& path, const std::string& what) {
  return "store " + path + ": " + what;
}

std::string sqlite_message(sqlite3* db, const std::string& path, const std::string& what) {
  return store_message(path, what + ": " + sqlite3_errmsg(db));
}

// One prepared statement. Bind by 1-based index, step until it returns false, reset to reuse.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& path, const char* sql) : db_(db), path_(path) {  // sql: copied by SQLite
    if (sqlite3_prepare_v2(db_, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      sqlite3_finalize(stmt_);
      throw StoreError(sqlite_message(db_, path_, std::string("cannot prepare \"") + sql + "\""));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind_int(int index, std::int64_t value) {
    return check_bind(sqlite3_bind_int64(stmt_, index, value));
  }
  Statement& bind_real(int index, double value) {
    return check_bind(sqlite3_bind_double(stmt_, index, value));
  }
  Statement& bind_text(int index, const std::string& value) {
    return check_bind(sqlite3_bind_text(stmt_, index, value.data(),
                                        static_cast<int>(value.size()), SQLITE_TRANSIENT));
  }

  // True when a row is ready to read, false when the statement has run to completion.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw StoreError(sqlite_message(db_, path_, "cannot run \"" + sql() + "\""));
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  int type(int column) const { return sqlite3_column_type(stmt_, column); }
  std::int64_t int64(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
  std::string text(int column) const {
    const auto* chars = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
    return chars ? std::string(chars, sqlite3_column_bytes(stmt_, column)) : std::string();
  }

 private:
  std::string sql() const { return sqlite3_sql(stmt_); }
  Statement& check_bind(int rc) {
    if (rc != SQLITE_OK) {
      throw StoreError(sqlite_message(db_, path_, "cannot bind a parameter of \"" + sql() + "\""));
    }
    return *this;
  }

  sqlite3* db_;
  const std::string& path_;
  sqlite3_stmt* stmt_ = nullptr;
};

// One open database file.
class Connection {
 public:
  Connection(const std::string& path, Store::Mode mode, std::chrono::milliseconds busy_timeout) : path_(path) {
    const int flags = mode == Store::Mode::kReadOnly
                          ? SQLITE_OPEN_READONLY
                          : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      const std::string message = sqlite_message(db_, path_, "cannot open");
      sqlite3_close_v2(db_);
      throw StoreError(message);
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, static_cast<int>(busy_timeout.count()));
  }
  ~Connection() { sqlite3_close_v2(db_); }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  const std::string& path() const { return path_; }
  Statement prepare(const char* sql) const { return Statement(db_, path_, sql); }
  Statement prepare(const std::string& sql) const { return Statement(db_, path_, sql.c_str()); }
  void exec(const char* sql, const std::string& what) const {
    if (sqlite3_exec(db_, sql, nullptr, nullptr, nullptr) != SQLITE_OK) {
      throw StoreError(sqlite_message(db_, path_, what));
    }
  }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

// BEGIN in the constructor, ROLLBACK in the destructor unless commit() ran: all or nothing.
// Writers take the write lock up front (IMMEDIATE) so a busy store fails before any work.
class Transaction {
 public:
  enum class Kind { kRead, kWrite };
  Transaction(const Connection& db, Kind kind) : db_(db) {
    db_.exec(kind == Kind::kWrite ? "BEGIN IMMEDIATE" : "BEGIN", "cannot begin a transaction");
  }
  ~Transaction() {
    if (open_) rollback();
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit() {
    db_.exec("COMMIT", "cannot commit");
    open_ = false;
  }

 private:
  void rollback() noexcept {
    try {
      db_.exec("ROLLBACK", "cannot roll back");
    } catch (const StoreError& e) {
      spdlog::error("{}", e.what());  // a destructor must not throw; SQLite rolls back on close
    }
  }

  const Connection& db_;
  bool open_ = true;
};

// The first read of the file: it fails on a file that is not SQLite, before any write.
std::int64_t object_count(const Connection& db) {
  try {
    Statement count = db.prepare("SELECT count(*) FROM sqlite_master");
    count.step();
    return count.int64(0);
  } catch (const StoreError& e) {
    throw StoreError(store_message(db.path(), "cannot be read as a SQLite database (" +
                                                  std::string(e.what()) + ")"));
  }
}

void create_schema(const Connection& db) {
  Transaction tx(db, Transaction::Kind::kWrite);
  db.exec(kCreateSchemaSql, "cannot create the schema");
  db.prepare("INSERT OR IGNORE INTO meta(key, value) VALUES (?1, ?2)")
      .bind_text(1, kSchemaVersionKey)
      .bind_text(2, std::to_string(kStoreSchemaVersion))
      .step();
  tx.commit();
}

std::set<std::string> table_columns(const Connection& db, const char* table) {
  Statement info = db.prepare("SELECT name FROM pragma_table_info(?1)");
  info.bind_text(1, table);
  std::set<std::string> columns;
  while (info.step()) columns.insert(info.text(0));
  return columns;
}

void check_table(const Connection& db, const TableSchema& table) {
  const std::set<std::string> columns = table_columns(db, table.name);
  if (columns.empty()) {
    throw StoreError(store_message(db.path(), std::string("missing table '") + table.name + "'"));
  }
  for (const std::string& column : table.columns) {
    if (!columns.contains(column)) {
      throw StoreError(store_message(
          db.path(), std::string("table '") + table.name + "' has no column '" + column + "'"));
    }
  }
}

std::optional<std::string> meta_value(const Connection& db, const std::string& key, const std::string& table = "meta") {
  Statement select = db.prepare("SELECT value FROM " + table + " WHERE key = ?1");
  select.bind_text(1, key);
  if (!select.step()) return std::nullopt;
  return select.text(0);
}

// The schema version in meta, checked to be one this build reads.
int schema_version(const Connection& db) {
  const std::optional<std::string> version = meta_value(db, kSchemaVersionKey);
  if (!version) throw StoreError(store_message(db.path(), "meta has no schema_version"));
  for (int readable = kOldestReadableSchemaVersion; readable <= kStoreSchemaVersion; ++readable) {
    if (*version == std::to_string(readable)) return readable;
  }
  throw StoreError(store_message(db.path(), "schema version '" + *version + "', this build reads only versions " +
                                                std::to_string(kOldestReadableSchemaVersion) + " to " +
                                                std::to_string(kStoreSchemaVersion)));
}

// meta first: without it the file is someone else's database, not a damaged store.
void check_schema(const Connection& db) {
  if (table_columns(db, "meta").empty()) {
    throw StoreError(store_message(db.path(), "not a vbrl store (no 'meta' table)"));
  }
  schema_version(db);
  for (const TableSchema& table : required_tables()) check_table(db, table);
}

// WAL lets learning_curve and qctl read while the server writes; NORMAL is durable across a
// process crash (a power cut may lose the last commits, never corrupt the file).
void configure_for_writing(const Connection& db) {
  Statement wal = db.prepare("PRAGMA journal_mode=WAL");
  wal.step();
  if (wal.text(0) != "wal") {
    spdlog::warn("store {}: journal mode is '{}', not WAL; readers may block the server",
                 db.path(), wal.text(0));
  }
  db.exec("PRAGMA synchronous=NORMAL", "cannot set synchronous=NORMAL");
}

std::string q_entry(const StateLayout& layout, int state, int action) {
  const std::string name = layout.valid(state) ? layout.label(state) : "state " + std::to_string(state);
  return "Q(" + name + ", " + action_label(action) + ")";
}

// The checkpoint's text documents exactly as they are stored in meta.
struct CheckpointTexts {
  std::string layout, curriculum, counters, config;
};

std::string stored_text(const nlohmann::json& doc) { return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

CheckpointTexts texts_of(const Checkpoint& c) {
  return {stored_text({{"code", c.states.code()}, {"name", c.states.name()}}), stored_text(c.curriculum), stored_text(c.counters),
          stored_text(c.config)};
}

// FNV-1a (64 bit) over the table's values in (state, action) order and the four documents,
// each prefixed by its length: any flipped bit of a stored value or document changes it (but
// for a chance of 2^-64). It guards against damage, not against someone who rewrites the
// file: that one can rewrite the checksum too. -0.0 is hashed as +0.0, as SQLite gives it back.
std::string checkpoint_checksum(const QValues& q, const CheckpointTexts& t) {
  std::uint64_t h = 1469598103934665603ull;
  const auto add = [&h](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  };
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double value = q.data()[i] + 0.0;  // -0.0 + 0.0 is +0.0
    add(&value, sizeof value);
  }
  for (const std::string* text : {&t.layout, &t.curriculum, &t.counters, &t.config}) {
    const std::uint64_t size = text->size();
    add(&size, sizeof size);
    add(text->data(), text->size());
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// Version 2 stores always write a checksum with their checkpoint, so one without it was edited
// behind the store's back (the row deleted to slip an edit through): refused. Only a version-1
// store may be from before checksums; what it learned is kept, unverified, and its next
// checkpoint adds the checksum (docs/DESIGN.md "What a damaged store cannot do").
void require_checksum(const Connection& db, const Section& sec, const QValues& q, const CheckpointTexts& t) {
  const std::optional<std::string> stored = meta_value(db, kChecksumKey, sec.meta);
  if (!stored) {
    if (const int version = schema_version(db); version >= 2) {
      throw StoreError(store_message(db.path(), "checkpoint has no checksum, but schema version " + std::to_string(version) +
                                                    " always writes one: refusing a checkpoint edited behind the store's back"));
    }
    spdlog::warn("{}", store_message(db.path(), "schema version 1 checkpoint written before checksums: opened unverified, the next checkpoint adds one"));
    return;
  }
  const std::string computed = checkpoint_checksum(q, t);
  if (*stored != computed) {
    throw StoreError(store_message(db.path(), "checksum mismatch, the stored checkpoint is damaged (stored " + *stored +
                                                  ", computed " + computed + ")"));
  }
}

void require_finite(const Checkpoint& c, const std::string& path) {
  const QValues& q = c.q;
  if (q.rows() != c.states.count()) {
    throw StoreError(store_message(path, "refusing to save a table of " + std::to_string(q.rows()) +
                                             " states in layout '" + c.states.name() + "' of " +
                                             std::to_string(c.states.count())));
  }
  for (int s = 0; s < q.rows(); ++s) {
    for (int a = 0; a < kNumActions; ++a) {
      if (!std::isfinite(q(s, a))) {
        throw StoreError(store_message(path, "refusing to save a table with " + q_entry(c.states, s, a) +
                                                 " = " + std::to_string(q(s, a))));
      }
    }
  }
}

// One row of q_values, checked: integer state and action in range and a finite number.
// SQLite stores a NaN as NULL, which fails the number check.
void read_q_row(const Statement& row, const std::string& path, const std::string& table, const StateLayout& layout, QValues& q) {
  if (row.type(0) != SQLITE_INTEGER || row.type(1) != SQLITE_INTEGER) {
    throw StoreError(store_message(path, table + " has a row whose state or action is not an "
                                         "integer: '" + row.text(0) + "', '" + row.text(1) + "'"));
  }
  const std::int64_t state64 = row.int64(0);
  const std::int64_t action64 = row.int64(1);
  if (!(state64 >= 0 && state64 < q.rows()) || !valid_action_index(action64)) {
    throw StoreError(store_message(path, table + " has a row for state " +
                                             std::to_string(state64) + " action " +
                                             std::to_string(action64) + ", out of range"));
  }
  const int state = static_cast<int>(state64);
  const int action = static_cast<int>(action64);
  const int type = row.type(2);
  if (type != SQLITE_FLOAT && type != SQLITE_INTEGER) {
    throw StoreError(store_message(path, q_entry(layout, state, action) + " is not a number"));
  }
  q(state, action) = row.real(2);
  if (!std::isfinite(q(state, action))) {
    throw StoreError(store_message(path, q_entry(layout, state, action) + " is not finite"));
  }
}

QValues read_q_values(const Connection& db, const Section& sec, const StateLayout& layout) {
  QValues q = QValues::Zero(layout.count(), kNumActions);
  const std::int64_t expected = std::int64_t(layout.count()) * kNumActions;
  std::int64_t rows = 0;
  Statement select = db.prepare("SELECT state, action, value FROM " + sec.q_values);
  while (select.step()) {
    read_q_row(select, db.path(), sec.q_values, layout, q);
    ++rows;
  }
  // (state, action) is the primary key, so with every row an in-range integer pair the count
  // alone tells whether every entry of the table is there.
  if (rows != expected) {
    throw StoreError(store_message(db.path(), sec.q_values + " has " + std::to_string(rows) + " of " +
                                                  std::to_string(expected) + " rows (layout '" +
                                                  layout.name() + "')"));
  }
  return q;
}

std::string read_meta_text(const Connection& db, const Section& sec, const std::string& key) {
  std::optional<std::string> text = meta_value(db, key, sec.meta);
  if (!text) throw StoreError(store_message(db.path(), "checkpoint lacks " + sec.meta + " '" + key + "'"));
  return std::move(*text);
}

nlohmann::json parse_meta(const Connection& db, const std::string& key, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw StoreError(store_message(db.path(), "meta '" + key + "' is not JSON: " + e.what()));
  }
}

void write_meta(const Connection& db, const std::string& key, const std::string& text, const std::string& table = "meta") {
  db.prepare("INSERT OR REPLACE INTO " + table + "(key, value) VALUES (?1, ?2)")
      .bind_text(1, key)
      .bind_text(2, text)
      .step();
}

// The layout the table was saved in (its meta text in *text).
StateLayout read_layout(const Connection& db, const Section& sec, std::string* text) {
  *text = read_meta_text(db, sec, "state_layout");
  const nlohmann::json doc = parse_meta(db, "state_layout", *text);
  const std::optional<StateLayout> layout =
      doc.contains("code") && doc["code"].is_number_unsigned() ? StateLayout::from_code(doc["code"].get<std::uint32_t>())
                                                                : std::nullopt;
  if (!layout) throw StoreError(store_message(db.path(), "meta 'state_layout' names no layout: " + doc.dump()));
  return *layout;
}

// A store that never saw save_checkpoint has neither table rows nor checkpoint documents;
// anything in between is a damaged checkpoint, reported by the readers.
bool has_checkpoint(const Connection& db, const Section& sec) {
  if (!sec.first && table_columns(db, sec.meta.c_str()).empty()) return false;  // the role never saved one
  Statement any = db.prepare("SELECT EXISTS(SELECT 1 FROM " + sec.q_values + ") OR EXISTS(SELECT 1 FROM " + sec.meta +
                             " WHERE key IN ('curriculum', 'counters', 'config'))");
  any.step();
  return any.int64(0) != 0;
}

void write_all_values(const Connection& db, const Section& sec, const QValues& q) {
  db.prepare("DELETE FROM " + sec.q_values).step();  // a table of another layout leaves no rows behind
  Statement insert = db.prepare("INSERT INTO " + sec.q_values + "(state, action, value) VALUES (?1, ?2, ?3)");
  for (int s = 0; s < q.rows(); ++s) {
    for (int a = 0; a < kNumActions; ++a) {
      insert.bind_int(1, s).bind_int(2, a).bind_real(3, q(s, a)).step();
      insert.reset();
    }
  }
}

// Only the rows whose value differs (bit for bit) from the table this Store wrote last: a
// checkpoint a second after the last one changes hundreds of the 2871 (paper) or 23760 (rich)
// values, so it costs a fraction of a full rewrite.
void write_changed_values(const Connection& db, const Section& sec, const QValues& before, const QValues& q) {
  Statement update = db.prepare("UPDATE " + sec.q_values + " SET value = ?3 WHERE state = ?1 AND action = ?2");
  for (int s = 0; s < q.rows(); ++s) {
    for (int a = 0; a < kNumActions; ++a) {
      if (std::memcmp(&before(s, a), &q(s, a), sizeof(double)) == 0) continue;
      update.bind_int(1, s).bind_int(2, a).bind_real(3, q(s, a)).step();
      update.reset();
    }
  }
}

void bind_episode(Statement& insert, const EpisodeRecord& r) {
  insert.bind_text(1, r.agent_id)
      .bind_int(2, r.episode)
      .bind_int(3, r.eval)
      .bind_int(4, r.stage)
      .bind_real(5, r.difficulty)
      .bind_int(6, r.goal)
      .bind_int(7, r.truncated)
      .bind_int(8, r.actions)
      .bind_int(9, r.primitives)
      .bind_real(10, r.epsilon)
      .bind_real(11, r.wall_s);
}

EpisodeRecord read_episode(const Statement& row) {
  EpisodeRecord r;
  r.agent_id = row.text(0);
  r.episode = static_cast<std::uint32_t>(row.int64(1));
  r.eval = row.int64(2) != 0;
  r.stage = static_cast<int>(row.int64(3));
  r.difficulty = row.real(4);
  r.goal = row.int64(5) != 0;
  r.truncated = row.int64(6) != 0;
  r.actions = static_cast<std::uint32_t>(row.int64(7));
  r.primitives = static_cast<std::uint32_t>(row.int64(8));
  r.epsilon = row.real(9);
  r.wall_s = row.real(10);
  return r;
}

}  // namespace

// The header's name for the connection, which keeps sqlite3.h out of store.h.
class Store::Database : public Connection {
 public:
  using Connection::Connection;
};

Store::Store(const std::string& path, Mode mode, std::chrono::milliseconds busy_timeout)
    : path_(path), db_(std::make_unique<Database>(path, mode, busy_timeout)) {
  const std::int64_t objects = object_count(*db_);  // read-only too: a file that is not SQLite says so
  if (mode == Mode::kReadWrite && objects == 0) create_schema(*db_);
  check_schema(*db_);
  if (mode == Mode::kReadWrite) configure_for_writing(*db_);
}

Store::~Store() = default;

std::optional<Checkpoint> Store::load_checkpoint(std::string_view role) const {
  const Section sec = section_of(role);
  Transaction snapshot(*db_, Transaction::Kind::kRead);  // table and documents from one commit
  if (!has_checkpoint(*db_, sec)) return std::nullopt;
  Checkpoint checkpoint;
  CheckpointTexts texts;
  checkpoint.states = read_layout(*db_, sec, &texts.layout);
  checkpoint.q = read_q_values(*db_, sec, checkpoint.states);
  texts.curriculum = read_meta_text(*db_, sec, "curriculum");
  texts.counters = read_meta_text(*db_, sec, "counters");
  texts.config = read_meta_text(*db_, sec, "config");
  checkpoint.curriculum = parse_meta(*db_, "curriculum", texts.curriculum);
  checkpoint.counters = parse_meta(*db_, "counters", texts.counters);
  checkpoint.config = parse_meta(*db_, "config", texts.config);
  require_checksum(*db_, sec, checkpoint.q, texts);
  snapshot.commit();
  return checkpoint;
}

void Store::save_checkpoint(const Checkpoint& checkpoint, std::string_view role) {
  const Section sec = section_of(role);
  require_finite(checkpoint, path_);
  QValues stored = checkpoint.q.array() + 0.0;  // as SQLite keeps it: -0.0 is +0.0
  Transaction tx(*db_, Transaction::Kind::kWrite);
  if (!sec.first) db_->exec(section_schema_sql(sec).c_str(), "cannot create the tables of role '" + std::string(role) + "'");
  const auto saved = saved_q_.find(std::string(role));
  if (saved != saved_q_.end() && saved->second.rows() == stored.rows()) {
    write_changed_values(*db_, sec, saved->second, stored);
  } else {
    write_all_values(*db_, sec, stored);
  }
  const CheckpointTexts texts = texts_of(checkpoint);
  write_meta(*db_, "state_layout", texts.layout, sec.meta);
  write_meta(*db_, "curriculum", texts.curriculum, sec.meta);
  write_meta(*db_, "counters", texts.counters, sec.meta);
  write_meta(*db_, "config", texts.config, sec.meta);
  write_meta(*db_, kChecksumKey, checkpoint_checksum(checkpoint.q, texts), sec.meta);
  write_meta(*db_, kSchemaVersionKey, std::to_string(kStoreSchemaVersion));  // a version-1 store now has its checksum
  tx.commit();
  saved_q_[std::string(role)] = std::move(stored);
}

void Store::append_episodes(const std::vector<EpisodeRecord>& records, std::int64_t keep_latest, std::string_view role) {
  const Section sec = section_of(role);
  Transaction tx(*db_, Transaction::Kind::kWrite);
  if (!sec.first) db_->exec(section_schema_sql(sec).c_str(), "cannot create the tables of role '" + std::string(role) + "'");
  Statement insert = db_->prepare(
      "INSERT INTO " + sec.episodes + "(agent_id, episode, eval, stage, difficulty, goal, truncated, "
      "actions, primitives, epsilon, wall_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, "
      "?11)");
  for (const EpisodeRecord& record : records) {
    bind_episode(insert, record);
    insert.step();
    insert.reset();
  }
  if (keep_latest > 0) {  // ids only grow (AUTOINCREMENT): the newest keep_latest rows are the top ids
    Statement drop = db_->prepare("DELETE FROM " + sec.episodes + " WHERE id <= (SELECT max(id) FROM " + sec.episodes + ") - ?1");
    drop.bind_int(1, keep_latest);
    drop.step();
  }
  tx.commit();
}

std::optional<nlohmann::json> Store::settings() const {
  const std::optional<std::string> text = meta_value(*db_, kSettingsKey);
  if (!text) return std::nullopt;
  nlohmann::json doc = parse_meta(*db_, kSettingsKey, *text);
  if (!doc.is_object()) throw StoreError(store_message(path_, "meta 'settings' is not a JSON object"));
  return doc;
}

void Store::save_settings(const nlohmann::json& settings) {
  Transaction tx(*db_, Transaction::Kind::kWrite);
  write_meta(*db_, kSettingsKey, stored_text(settings));
  tx.commit();
}

std::vector<EpisodeRecord> Store::episodes(bool eval, std::string_view role) const {
  const Section sec = section_of(role);
  if (!sec.first && table_columns(*db_, sec.episodes.c_str()).empty()) return {};  // the role never finished one
  Statement select = db_->prepare(
      "SELECT agent_id, episode, eval, stage, difficulty, goal, truncated, actions, "
      "primitives, epsilon, wall_s FROM " + sec.episodes + " WHERE eval = ?1 ORDER BY id");
  select.bind_int(1, eval);
  std::vector<EpisodeRecord> records;
  while (select.step()) records.push_back(read_episode(select));
  return records;
}

std::vector<EpisodeRecord> Store::all_episodes() const {
  Statement select = db_->prepare(
      "SELECT agent_id, episode, eval, stage, difficulty, goal, truncated, actions, "
      "primitives, epsilon, wall_s FROM episodes ORDER BY id");
  std::vector<EpisodeRecord> records;
  while (select.step()) records.push_back(read_episode(select));
  return records;
}

std::int64_t Store::episode_count(bool eval) const {
  Statement count = db_->prepare("SELECT count(*) FROM episodes WHERE eval = ?1");
  count.bind_int(1, eval);
  count.step();
  return count.int64(0);
}

Checkpoint read_checkpoint_file(const std::string& path, std::chrono::milliseconds busy_timeout) {
  const Store store(path, Store::Mode::kReadOnly, busy_timeout);
  std::optional<Checkpoint> checkpoint = store.load_checkpoint();
  if (!checkpoint) throw StoreError(store_message(path, "holds no checkpoint"));
  return std::move(*checkpoint);
}

}  // namespace vbrl
