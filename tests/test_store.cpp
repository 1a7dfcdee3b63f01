// test_store.cpp: the SQLite store (server/store.h): checkpoints survive a round trip and a
// reopen bit for bit, the episode log keeps order and fields, and damaged or foreign files are
// refused without being touched; a checkpoint whose checksum does not match (a flipped bit) is
// refused naming the store, and so is one of this schema version whose checksum row was
// deleted (only a version-1 store, from before checksums, loads without one).
#include <gtest/gtest.h>

#include <algorithm>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

#include "server/store.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vbrl_test_store_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

// Values no default or accident would produce: irrational scales, signs, tiny and huge
// magnitudes, a denormal, integers (which SQLite may store as integers on disk).
Checkpoint distinctive_checkpoint() {
  Checkpoint c;
  for (int s = 0; s < StateLayout::paper().count(); ++s) {
    for (int a = 0; a < kNumActions; ++a) {
      c.q(s, a) = std::sin(1.0 + s * kNumActions + a) * std::pow(10.0, (s % 13) - 6);
    }
  }
  c.q(0, 0) = std::numeric_limits<double>::denorm_min();
  c.q(1, 1) = std::numeric_limits<double>::max();
  c.q(2, 2) = -std::numeric_limits<double>::lowest() / 3;
  c.q(3, 3) = 7.0;
  c.q(318, 8) = 0.1 + 0.2;
  c.curriculum = {{"kind", "lem"}, {"stage", 4}, {"difficulty", 0.35}};
  c.counters = {{"updates", 123456789012LL}, {"episodes", 4321}};
  c.config = {{"gamma", 0.8}, {"alpha", 0.25}, {"seed", 7}};
  return c;
}

bool bit_identical(const QValues& a, const QValues& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

void expect_same_checkpoint(const Checkpoint& expected, const Checkpoint& actual) {
  EXPECT_TRUE(bit_identical(expected.q, actual.q));
  EXPECT_EQ(QTable(expected.q).hash(), QTable(actual.q).hash());
  EXPECT_EQ(expected.curriculum, actual.curriculum);
  EXPECT_EQ(expected.counters, actual.counters);
  EXPECT_EQ(expected.config, actual.config);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs SQL on a store file behind the Store's back, as a user with the sqlite3 CLI would.
void run_sql(const std::string& path, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

std::vector<EpisodeRecord> sample_episodes() {
  std::vector<EpisodeRecord> records;
  for (std::uint32_t i = 0; i < 50; ++i) {
    EpisodeRecord r;
    r.agent_id = "sim-" + std::to_string(i % 3);
    r.episode = 1000 + i;
    r.eval = i % 4 == 0;
    r.stage = r.eval ? -1 : static_cast<int>(i / 10);
    r.difficulty = i / 49.0;
    r.goal = i % 3 == 1;
    r.truncated = i % 7 == 0;
    r.actions = 3 * i + 1;
    r.primitives = 4000000000u - i;  // above INT32_MAX: checks the full uint32 range
    r.epsilon = 0.5 / (i + 1);
    r.wall_s = 12.5 + i * 0.125;
    records.push_back(r);
  }
  return records;
}

std::vector<EpisodeRecord> only(const std::vector<EpisodeRecord>& records, bool eval) {
  std::vector<EpisodeRecord> selected;
  for (const EpisodeRecord& r : records) {
    if (r.eval == eval) selected.push_back(r);
  }
  return selected;
}

TEST_F(StoreTest, FreshStoreHasNoCheckpointAndNoEpisodes) {
  Store store(file("fresh.sqlite"));
  EXPECT_FALSE(store.load_checkpoint().has_value());
  EXPECT_EQ(store.episode_count(false), 0);
  EXPECT_EQ(store.episode_count(true), 0);
}

TEST_F(StoreTest, CheckpointRoundTripIsBitIdentical) {
  const Checkpoint saved = distinctive_checkpoint();
  Store store(file("round_trip.sqlite"));
  store.save_checkpoint(saved);
  const std::optional<Checkpoint> loaded = store.load_checkpoint();
  ASSERT_TRUE(loaded.has_value());
  expect_same_checkpoint(saved, *loaded);
}

TEST_F(StoreTest, RichLayoutTableRoundTripsWithItsLayout) {
  Checkpoint saved = distinctive_checkpoint();
  saved.states = StateLayout::rich();
  saved.q = QValues::Zero(saved.states.count(), kNumActions);
  for (int s = 0; s < saved.q.rows(); ++s) saved.q(s, s % kNumActions) = std::sin(double(s));
  Store store(file("rich.sqlite"));
  store.save_checkpoint(distinctive_checkpoint());  // a paper table first: its rows must go
  store.save_checkpoint(saved);
  const std::optional<Checkpoint> loaded = Store(file("rich.sqlite")).load_checkpoint();
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->states, StateLayout::rich());
  expect_same_checkpoint(saved, *loaded);
  Checkpoint wrong = saved;
  wrong.states = StateLayout::paper();  // 5082 rows claimed to be the paper's 319
  EXPECT_THROW(store.save_checkpoint(wrong), StoreError);
}

TEST_F(StoreTest, ReopenResumesTheLastCheckpoint) {
  Checkpoint last = distinctive_checkpoint();
  {
    Store store(file("reopen.sqlite"));
    store.save_checkpoint(distinctive_checkpoint());
    last.q.array() += 0.25;
    last.counters["episodes"] = 9999;
    store.save_checkpoint(last);
  }
  Store reopened(file("reopen.sqlite"));
  const std::optional<Checkpoint> loaded = reopened.load_checkpoint();
  ASSERT_TRUE(loaded.has_value());
  expect_same_checkpoint(last, *loaded);
  expect_same_checkpoint(last, read_checkpoint_file(file("reopen.sqlite")));
}

// After a Store's first save only changed rows are written: a few changed values, a value set
// back, and -0.0 against a stored 0 all read back as a full rewrite would.
TEST_F(StoreTest, SavesAfterTheFirstWriteOnlyChangedRowsAndReadBackTheSame) {
  Checkpoint c = distinctive_checkpoint();
  Store store(file("changed_rows.sqlite"));
  store.save_checkpoint(c);
  const double original = c.q(7, 7);
  c.q(7, 7) = 0.5;
  c.q(300, 0) = -0.0;
  c.q(301, 1) = 0.0;
  store.save_checkpoint(c);
  c.q(7, 7) = original;
  c.q(12, 3) += 1.0;
  store.save_checkpoint(c);
  c.q(300, 0) = 0.0;  // as SQLite gives -0.0 back
  expect_same_checkpoint(c, read_checkpoint_file(file("changed_rows.sqlite")));
}

// SQLite's REAL affinity stores an integral double as an integer, which has no sign of zero;
// store.h documents this. The value compares equal, so the policy is unchanged.
TEST_F(StoreTest, NegativeZeroComesBackAsPositiveZero) {
  Checkpoint saved = distinctive_checkpoint();
  saved.q(5, 5) = -0.0;
  Store store(file("negative_zero.sqlite"));
  store.save_checkpoint(saved);
  const double loaded = store.load_checkpoint()->q(5, 5);
  EXPECT_EQ(loaded, 0.0);
  EXPECT_FALSE(std::signbit(loaded));
}

TEST_F(StoreTest, EpisodesReadBackInOrderWithAllFields) {
  const std::vector<EpisodeRecord> records = sample_episodes();
  {
    Store store(file("episodes.sqlite"));
    store.append_episodes({records.begin(), records.begin() + 20});
    store.append_episodes({records.begin() + 20, records.end()});
  }
  Store store(file("episodes.sqlite"));
  EXPECT_EQ(store.episodes(false), only(records, false));
  EXPECT_EQ(store.episodes(true), only(records, true));
  EXPECT_EQ(store.episode_count(false), static_cast<std::int64_t>(only(records, false).size()));
  EXPECT_EQ(store.episode_count(true), static_cast<std::int64_t>(only(records, true).size()));
}

// qserver passes --episode-log-rows: a stream of episodes (a flood of one-step episodes from
// a hostile peer, or a long run) keeps the newest rows and never grows the file without end.
TEST_F(StoreTest, EpisodeLogKeepsOnlyTheNewestRows) {
  const std::vector<EpisodeRecord> records = sample_episodes();
  ASSERT_GT(records.size(), 10u);
  Store store(file("episode_log.sqlite"));
  for (std::size_t i = 0; i < records.size(); i += 3)
    store.append_episodes({records.begin() + long(i), records.begin() + long(std::min(i + 3, records.size()))}, 10);
  std::vector<EpisodeRecord> kept = store.episodes(false);
  const std::vector<EpisodeRecord> eval = store.episodes(true);
  kept.insert(kept.end(), eval.begin(), eval.end());
  EXPECT_EQ(store.episode_count(false) + store.episode_count(true), 10);
  const std::vector<EpisodeRecord> newest(records.end() - 10, records.end());
  EXPECT_EQ(kept.size(), 10u);
  for (const EpisodeRecord& r : newest) EXPECT_NE(std::find(kept.begin(), kept.end(), r), kept.end());
}

TEST_F(StoreTest, GarbageFileIsRefusedAndLeftUntouched) {
  const std::string path = file("garbage.sqlite");
  std::mt19937 rng(42);
  std::string garbage(8192, '\0');
  for (char& byte : garbage) byte = static_cast<char>(rng());
  std::ofstream(path, std::ios::binary) << garbage;

  try {
    Store store(path);
    FAIL() << "a file of random bytes was opened as a store";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_checkpoint_file(path), StoreError);
  EXPECT_EQ(file_bytes(path), garbage);
}

TEST_F(StoreTest, ForeignDatabaseIsRefusedAndLeftUntouched) {
  const std::string path = file("foreign.sqlite");
  run_sql(path, "CREATE TABLE photos(id INTEGER PRIMARY KEY, name TEXT)");
  const std::string before = file_bytes(path);
  EXPECT_THROW(Store store(path), StoreError);
  EXPECT_EQ(file_bytes(path), before);
}

TEST_F(StoreTest, NewerSchemaVersionIsRefused) {
  const std::string path = file("newer.sqlite");
  { Store store(path); }
  const std::string newer = std::to_string(kStoreSchemaVersion + 1);
  run_sql(path, ("UPDATE meta SET value = '" + newer + "' WHERE key = 'schema_version'").c_str());
  EXPECT_THROW(Store store(path), StoreError);
}

TEST_F(StoreTest, MissingTableIsRefused) {
  const std::string path = file("missing_table.sqlite");
  { Store store(path); }
  run_sql(path, "DROP TABLE episodes");
  EXPECT_THROW(Store store(path), StoreError);
}

TEST_F(StoreTest, MissingQRowFailsTheLoad) {
  const std::string path = file("lost_row.sqlite");
  {
    Store store(path);
    store.save_checkpoint(distinctive_checkpoint());
  }
  run_sql(path, "DELETE FROM q_values WHERE state = 200 AND action = 4");
  Store store(path);
  EXPECT_THROW(store.load_checkpoint(), StoreError);
  EXPECT_THROW(read_checkpoint_file(path), StoreError);
}

TEST_F(StoreTest, NullQValueFailsTheLoad) {
  const std::string path = file("null_value.sqlite");
  {
    Store store(path);
    store.save_checkpoint(distinctive_checkpoint());
  }
  run_sql(path, "UPDATE q_values SET value = NULL WHERE state = 17 AND action = 2");
  Store store(path);
  EXPECT_THROW(store.load_checkpoint(), StoreError);
}

TEST_F(StoreTest, DamagedJsonFailsTheLoad) {
  const std::string path = file("bad_json.sqlite");
  {
    Store store(path);
    store.save_checkpoint(distinctive_checkpoint());
  }
  run_sql(path, "UPDATE meta SET value = '{\"stage\": ' WHERE key = 'curriculum'");
  Store store(path);
  EXPECT_THROW(store.load_checkpoint(), StoreError);
}

TEST_F(StoreTest, NonFiniteTableIsRefusedAndThePreviousCheckpointKept) {
  const std::string path = file("nan.sqlite");
  const Checkpoint good = distinctive_checkpoint();
  Store store(path);
  store.save_checkpoint(good);

  for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    Checkpoint poisoned = good;
    poisoned.q.array() += 1.0;
    poisoned.q(100, 5) = bad;
    poisoned.counters["episodes"] = 1;
    EXPECT_THROW(store.save_checkpoint(poisoned), StoreError);
  }
  const std::optional<Checkpoint> loaded = Store(path).load_checkpoint();
  ASSERT_TRUE(loaded.has_value());
  expect_same_checkpoint(good, *loaded);
}

// The attack: one flipped bit in a stored value, in the file's own bytes (SQLite keeps
// a REAL as 8 big-endian bytes), must not open silently.
TEST_F(StoreTest, FlippedBitInAStoredValueIsRefusedNamingTheStore) {
  const std::string path = file("flipped.sqlite");
  Checkpoint c = distinctive_checkpoint();
  const double marker = 0.123456789012345;  // found once in the file
  c.q(150, 4) = marker;
  {
    Store store(path);
    store.save_checkpoint(c);
  }
  std::string bytes = file_bytes(path);
  std::uint64_t bits = 0;
  std::memcpy(&bits, &marker, sizeof bits);
  std::string big_endian(8, '\0');
  for (int i = 0; i < 8; ++i) big_endian[i] = static_cast<char>(bits >> (56 - 8 * i));
  const std::size_t at = bytes.find(big_endian);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes.find(big_endian, at + 1), std::string::npos);
  bytes[at + 7] ^= 0x01;  // the lowest mantissa bit: a value as plausible as the original
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  try {
    read_checkpoint_file(path);
    FAIL() << "a store with a flipped bit was loaded";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("checksum mismatch"), std::string::npos) << e.what();
  }
}

TEST_F(StoreTest, ChangedValueOrDocumentFailsTheLoad) {
  const std::string path = file("changed.sqlite");
  for (const char* sql : {"UPDATE q_values SET value = value * 2 WHERE state = 17 AND action = 2",
                          "UPDATE meta SET value = '{\"stage\": 9}' WHERE key = 'curriculum'",
                          "UPDATE meta SET value = replace(value, '4321', '4322') WHERE key = 'counters'"}) {
    fs::remove(path);
    {
      Store store(path);
      store.save_checkpoint(distinctive_checkpoint());
    }
    run_sql(path, sql);
    EXPECT_THROW(read_checkpoint_file(path), StoreError) << sql;
  }
}

// A store written before checkpoints had checksums (schema version 1, no checksum row) keeps
// what it learned: it opens, and its next checkpoint is checksummed and marks it version 2.
TEST_F(StoreTest, AVersionOneStoreFromBeforeChecksumsOpensAndGainsOne) {
  const std::string path = file("legacy.sqlite");
  {
    Store store(path);
    store.save_checkpoint(distinctive_checkpoint());
  }
  run_sql(path, "DELETE FROM meta WHERE key = 'checksum'; UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  const Checkpoint legacy = read_checkpoint_file(path);
  EXPECT_EQ(QTable(legacy.q).hash(), QTable(distinctive_checkpoint().q).hash());
  {
    Store store(path);
    store.save_checkpoint(legacy);
  }
  run_sql(path, "UPDATE q_values SET value = value * 2 WHERE state = 17 AND action = 2");
  EXPECT_THROW(read_checkpoint_file(path), StoreError);
}

// Checks that loading `path` fails with a StoreError naming the file and saying there is no
// checksum, through both ways a store is loaded, and that the file is left as it was.
void expect_refused_without_checksum(const std::string& path) {
  const std::string before = file_bytes(path);
  try {
    read_checkpoint_file(path);
    FAIL() << "a version-2 checkpoint without its checksum was loaded";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no checksum"), std::string::npos) << e.what();
  }
  {
    const Store store(path);
    EXPECT_THROW(store.load_checkpoint(), StoreError);
  }
  EXPECT_EQ(file_bytes(path), before);
}

// The attack of issue 30: the checksum row deleted so that an edit of the table loads
// unverified. A store of this version always writes its checksum, so the edit is refused.
TEST_F(StoreTest, ThisVersionsStoreWithItsChecksumDeletedAndAValueEditedIsRefusedUntouched) {
  const std::string path = file("edited.sqlite");
  {
    Store store(path);
    store.save_checkpoint(distinctive_checkpoint());
  }
  run_sql(path, "DELETE FROM meta WHERE key = 'checksum'; UPDATE q_values SET value = 0.9 WHERE state = 17 AND action = 2");
  expect_refused_without_checksum(path);
}

// Deleting the row alone (no edit) is refused as well: the load cannot tell it from one.
TEST_F(StoreTest, ThisVersionsStoreWithOnlyItsChecksumDeletedIsRefusedUntouched) {
  const std::string path = file("deleted.sqlite");
  {
    Store store(path);
    store.save_checkpoint(distinctive_checkpoint());
  }
  run_sql(path, "DELETE FROM meta WHERE key = 'checksum'");
  expect_refused_without_checksum(path);
}

// A version-1 store upgraded by its first checksummed checkpoint is a version-2 store from then
// on: deleting its checksum afterwards is refused too.
TEST_F(StoreTest, AnUpgradedVersionOneStoreWithItsChecksumDeletedIsRefused) {
  const std::string path = file("upgraded.sqlite");
  {
    Store store(path);
    store.save_checkpoint(distinctive_checkpoint());
  }
  run_sql(path, "DELETE FROM meta WHERE key = 'checksum'; UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  {
    Store store(path);
    store.save_checkpoint(*store.load_checkpoint());
  }
  run_sql(path, "DELETE FROM meta WHERE key = 'checksum'");
  expect_refused_without_checksum(path);
}

TEST_F(StoreTest, ReadCheckpointFileNeedsAnExistingStoreWithACheckpoint) {
  EXPECT_THROW(read_checkpoint_file(file("does_not_exist.sqlite")), StoreError);
  EXPECT_FALSE(fs::exists(file("does_not_exist.sqlite")));
  { Store empty(file("empty.sqlite")); }
  EXPECT_THROW(read_checkpoint_file(file("empty.sqlite")), StoreError);
}

}  // namespace
}  // namespace vbrl
