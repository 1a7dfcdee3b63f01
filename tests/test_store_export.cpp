// test_store_export.cpp: qexport on a store made by a real, short qserver + sim_agent run over
// DDS (domain 128): curve.csv, episodes.csv and table.csv against what the store holds, read
// back through Store; and damaged, foreign or missing stores refused with a clear error and no
// file written.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/file.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "common/action_space.h"
#include "server/greedy.h"
#include "server/store.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Row = std::vector<std::string>;

// RFC 4180 records of a file: quoted fields with doubled quotes, no newlines inside fields.
std::vector<Row> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    Row row(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        row.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        row.emplace_back();
      } else {
        row.back() += c;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

// A store learned by a real server from one sim_agent process (2 robots, 300 learning
// episodes) and then evaluated for 24 episodes; made once per test process. ctest runs each
// test in a process of its own, in parallel: a lock file lets one at a time use domain 128.
// A failed step fails every test (a fatal failure in SetUpTestSuite would only skip them).
class ExportedStore : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::unsetenv("CYCLONEDDS_URI");  // the loopback-only default configuration
    dir_ = new fs::path(temp_dir("export"));
    failure_ = new std::string(make_store());
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete failure_;
  }
  void SetUp() override {
    if (!failure_->empty()) FAIL() << *failure_;
  }

  // Empty, or what went wrong.
  static std::string make_store() {
    const int lock = ::open("/tmp/vbrl-test-domain-128.lock", O_CREAT | O_RDWR, 0666);
    if (lock < 0 || ::flock(lock, LOCK_EX) != 0) return "cannot lock /tmp/vbrl-test-domain-128.lock";
    const std::string failure = learn_and_export();
    ::close(lock);  // releases the lock
    return failure;
  }
  static std::string learn_and_export() {
    const std::string domain = "128";
    Process server({bin("qserver"), "--domain", domain, "--store", store().string(), "--seed", "3", "--progress", "1"},
                   *dir_ / "qserver.out");
    if (run({bin("sim_agent"), "--domain", domain, "--count", "2", "--episodes", "300", "--seed", "5", "--json"},
            *dir_ / "learn.out", 300s) != 0) {
      return "sim_agent (learning) failed: " + read_file(*dir_ / "learn.out");
    }
    if (run({bin("sim_agent"), "--domain", domain, "--eval", "--count", "2", "--episodes", "24", "--seed", "2026", "--json"},
            *dir_ / "eval.out", 300s) != 0) {
      return "sim_agent (evaluation) failed: " + read_file(*dir_ / "eval.out");
    }
    if (server.stop() != 0) return "qserver did not stop cleanly: " + server.output();
    if (run({bin("qexport"), "--store", store().string(), "--out", (*dir_ / "csv").string(), "--window", "50"},
            *dir_ / "qexport.out", 60s) != 0) {
      return "qexport failed: " + read_file(*dir_ / "qexport.out");
    }
    return {};
  }
  static fs::path store() { return *dir_ / "vbrl.sqlite"; }
  static fs::path csv(const std::string& name) { return *dir_ / "csv" / name; }
  static fs::path* dir_;
  static std::string* failure_;
};
std::string* ExportedStore::failure_ = nullptr;
fs::path* ExportedStore::dir_ = nullptr;

TEST_F(ExportedStore, CurveHasOneRowPerLearningEpisodeWithTheRunningCounts) {
  const Store s(store().string(), Store::Mode::kReadOnly);
  const std::vector<EpisodeRecord> learning = s.episodes(false);
  ASSERT_EQ(learning.size(), 300u);
  const std::vector<Row> rows = read_csv(csv("curve.csv"));
  ASSERT_EQ(rows.size(), learning.size() + 1);
  EXPECT_EQ(rows[0], (Row{"episode", "stage", "mission_stage", "difficulty", "goal", "goals_total", "success_rate", "epsilon", "wall_s"}));
  long goals = 0;
  int stage = learning.front().stage;
  for (std::size_t k = 0; k < learning.size(); ++k) {
    const Row& r = rows[k + 1];
    ASSERT_EQ(r.size(), 9u) << k;
    goals += learning[k].goal;
    stage = std::max(stage, learning[k].stage);
    int in_window = 0;  // goals over the last 50 learning episodes, counted here from the store
    for (std::size_t j = k >= 49 ? k - 49 : 0; j <= k; ++j) in_window += learning[j].goal;
    EXPECT_EQ(std::stol(r[0]), long(k + 1));
    EXPECT_EQ(std::stoi(r[1]), stage);
    EXPECT_EQ(std::stoi(r[2]), learning[k].stage);
    EXPECT_EQ(std::stod(r[3]), learning[k].difficulty);
    EXPECT_EQ(std::stoi(r[4]), int(learning[k].goal));
    EXPECT_EQ(std::stol(r[5]), goals);
    EXPECT_DOUBLE_EQ(std::stod(r[6]), double(in_window) / double(std::min<std::size_t>(k + 1, 50)));
    EXPECT_EQ(std::stod(r[7]), learning[k].epsilon);
    EXPECT_EQ(std::stod(r[8]), learning[k].wall_s);
  }
  EXPECT_GT(goals, 0);  // something was learned and scored
}

TEST_F(ExportedStore, EpisodeLogHasEveryRowInArrivalOrder) {
  const Store s(store().string(), Store::Mode::kReadOnly);
  const std::vector<EpisodeRecord> all = s.all_episodes();
  ASSERT_EQ(all.size(), 324u);
  const std::vector<Row> rows = read_csv(csv("episodes.csv"));
  ASSERT_EQ(rows.size(), all.size() + 1);
  EXPECT_EQ(rows[0], (Row{"agent_id", "episode", "eval", "stage", "difficulty", "goal", "truncated", "actions", "primitives", "epsilon", "wall_s"}));
  int evals = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Row& r = rows[k + 1];
    ASSERT_EQ(r.size(), 11u) << k;
    EpisodeRecord e;
    e.agent_id = r[0];
    e.episode = std::stoul(r[1]);
    e.eval = r[2] == "1";
    e.stage = std::stoi(r[3]);
    e.difficulty = std::stod(r[4]);
    e.goal = r[5] == "1";
    e.truncated = r[6] == "1";
    e.actions = std::stoul(r[7]);
    e.primitives = std::stoul(r[8]);
    e.epsilon = std::stod(r[9]);
    e.wall_s = std::stod(r[10]);
    EXPECT_EQ(e, all[k]) << "row " << k + 1;
    evals += e.eval;
  }
  EXPECT_EQ(evals, 24);
  EXPECT_FALSE(all.back().agent_id.empty());
}

TEST_F(ExportedStore, TableHasEveryStateLabelledWithItsValuesAndGreedyAction) {
  const Checkpoint c = read_checkpoint_file(store().string());
  const std::vector<Row> rows = read_csv(csv("table.csv"));
  Row header = {"state", "label"};
  for (int a = 0; a < kNumActions; ++a) header.push_back(action_label(a));
  header.push_back("greedy");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], header);
  EXPECT_EQ(header[2], "FF");
  ASSERT_EQ(rows.size(), 319u + 1);  // the paper's layout (qserver's default preset)
  int nonzero = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Row& r = rows[k];
    ASSERT_EQ(r.size(), 12u) << k;
    const int state = std::stoi(r[0]);
    EXPECT_EQ(c.states.parse_label(r[1]), state) << r[1];
    for (int a = 0; a < kNumActions; ++a) {
      EXPECT_EQ(std::stod(r[2 + a]), c.q(state, a)) << r[1] << " " << action_label(a);  // read back bit for bit
      nonzero += c.q(state, a) != 0.0;
    }
    EXPECT_EQ(r[11], action_label(greedy_action(c.q.row(state).data(), state))) << r[1];
  }
  EXPECT_GT(nonzero, 0);
}

// qexport's exit status and stderr; `out` must stay empty.
std::pair<int, std::string> export_of(const fs::path& store, const fs::path& out, const fs::path& log) {
  const int rc = run({bin("qexport"), "--store", store.string(), "--out", out.string()}, log, 60s);
  return {rc, read_file(log)};
}

void sql(const fs::path& path, const char* statement) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, statement, nullptr, nullptr, &error);
  EXPECT_EQ(rc, SQLITE_OK) << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(db);
}

TEST_F(ExportedStore, DamagedForeignOrMissingStoreIsRefusedNamingItAndWritesNothing) {
  const fs::path dir = *dir_ / "bad";
  fs::create_directories(dir);
  {
    const fs::path garbage = dir / "garbage.sqlite";
    std::ofstream(garbage) << std::string(4096, 'x');
    const auto [rc, err] = export_of(garbage, dir / "out1", dir / "garbage.log");
    EXPECT_EQ(rc, 1);
    EXPECT_NE(err.find("qexport: store " + garbage.string() + ": cannot be read as a SQLite database"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "out1"));
  }
  {
    const fs::path flipped = dir / "flipped.sqlite";
    fs::copy_file(store(), flipped);
    sql(flipped, "UPDATE q_values SET value = value + 1 WHERE state = 7 AND action = 3");
    const auto [rc, err] = export_of(flipped, dir / "out2", dir / "flipped.log");
    EXPECT_EQ(rc, 1);
    EXPECT_NE(err.find("store " + flipped.string() + ": checksum mismatch"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "out2"));
  }
  {
    const fs::path foreign = dir / "foreign.sqlite";
    sql(foreign, "CREATE TABLE t(x)");
    const auto [rc, err] = export_of(foreign, dir / "out3", dir / "foreign.log");
    EXPECT_EQ(rc, 1);
    EXPECT_NE(err.find("not a vbrl store"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "out3"));
  }
  {
    const auto [rc, err] = export_of(dir / "missing.sqlite", dir / "out4", dir / "missing.log");
    EXPECT_EQ(rc, 1);
    EXPECT_NE(err.find("missing.sqlite: cannot open"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "out4"));
  }
}

}  // namespace
}  // namespace vbrl::test
