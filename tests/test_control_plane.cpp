// test_control_plane.cpp: what a control request may do to files and to the table
// (server/control_files.h, the bound of server/td_update.h), first on the classes, then as the
// issue's attacks against a running qserver from another DDS participant (qctl): every one
// refused and counted, the table unchanged, the server still answering. Domains 70-79.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cfloat>
#include <future>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "server/control_files.h"
#include "server/learner.h"
#include "server/preset.h"
#include "server/store.h"
#include "server/td_update.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

Checkpoint small_checkpoint(double value) {
  Checkpoint c;
  c.q.setConstant(value);
  c.curriculum = {{"stage", 0}};
  c.counters = {{"updates", 1}};
  c.config = {{"gamma", 0.8}};
  return c;
}

TEST(ControlFiles, OnlyPlainNamesAreAllowed) {
  for (const std::string& bad : std::vector<std::string>{"", ".", "..", "../x.sqlite", "/tmp/x.sqlite", "a/b.sqlite", ".hidden", "sp ace", "new\nline",
                                "vbrl.sqlite-wal", "vbrl.sqlite-shm", "vbrl.sqlite-journal", std::string(65, 'a')}) {
    EXPECT_FALSE(ControlFiles::valid_name(bad)) << bad;
  }
  for (const std::string& good : std::vector<std::string>{"copy.sqlite", "run_1-a.sqlite", "a..b", std::string(64, 'a')}) {
    EXPECT_TRUE(ControlFiles::valid_name(good)) << good;
  }
}

// A FIFO, a directory, a symbolic link, a missing file and a refused name all give one message
// (with the name in it), and the FIFO does not block: a peer learns nothing about the paths.
TEST(ControlFiles, LoadRefusalsAreAlikeAndNeverBlock) {
  const fs::path dir = temp_dir("control-files-load");
  Store(dir / "outside.sqlite").save_checkpoint(small_checkpoint(0.5));
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_directory(dir / "subdir");
  fs::create_symlink(dir / "outside.sqlite", dir / "link.sqlite");
  const ControlFiles files(dir, dir / "vbrl.sqlite");
  std::string first;
  for (const std::string& name : std::vector<std::string>{"fifo", "subdir", "link.sqlite", "missing.sqlite", "../outside.sqlite", "/etc/passwd"}) {
    auto attempt = std::async(std::launch::async, [&] {
      try {
        files.read(name);
      } catch (const ControlFileError& e) {
        std::string text = e.what();
        return text.replace(text.find(name), name.size(), "NAME");
      }
      return std::string("loaded");
    });
    if (attempt.wait_for(5s) != std::future_status::ready) {
      std::ofstream unblock(dir / "fifo");  // a writer releases the blocked open, then the test fails
      FAIL() << "loading '" << name << "' blocked";
    }
    const std::string text = attempt.get();
    if (first.empty()) first = text;
    EXPECT_EQ(text, first) << name;
  }
  EXPECT_NE(first.find("no regular store file"), std::string::npos) << first;
  EXPECT_EQ(files.read("outside.sqlite").q(0, 0), 0.5);  // a plain regular store loads
}

TEST(ControlFiles, SaveCreatesOnlyNewFilesNeverTheLiveStore) {
  const fs::path dir = temp_dir("control-files-save");
  const fs::path live = dir / "vbrl.sqlite";
  Store(live).save_checkpoint(small_checkpoint(0.25));
  Store(dir / "other.sqlite").save_checkpoint(small_checkpoint(0.75));
  fs::create_directory(dir / "elsewhere");
  fs::create_symlink(dir / "elsewhere" / "target.sqlite", dir / "dangling.sqlite");
  const ControlFiles files(dir, live);
  for (const std::string& name : std::vector<std::string>{"vbrl.sqlite", "other.sqlite", "dangling.sqlite", "vbrl.sqlite-wal", "../x.sqlite", ""}) {
    EXPECT_THROW(files.save(name, small_checkpoint(1.0)), ControlFileError) << name;
  }
  EXPECT_EQ(read_checkpoint_file(live.string()).q(0, 0), 0.25);
  EXPECT_EQ(read_checkpoint_file((dir / "other.sqlite").string()).q(0, 0), 0.75);
  EXPECT_FALSE(fs::exists(dir / "elsewhere" / "target.sqlite"));
  EXPECT_EQ(files.save("copy.sqlite", small_checkpoint(1.0)), dir / "copy.sqlite");
  EXPECT_EQ(files.read("copy.sqlite").q(0, 0), 1.0);
}

// |Q| <= 1 / (1 - gamma): a table beyond it is refused by the Learner, and a step whose
// trace credit would leave it changes nothing.
TEST(QBound, TableBeyondTheBoundIsRefused) {
  Learner learner(preset_config("beyond"));
  const double bound = q_bound(learner.config().gamma);
  const std::uint64_t before = learner.table().hash();
  for (double bad : {DBL_MAX, -DBL_MAX, bound * (1 + 1e-12)}) {
    QValues q = QValues::Zero(learner.table().states(), kNumActions);
    q(5, 3) = bad;
    EXPECT_THROW(learner.replace_table(q), std::invalid_argument) << bad;
  }
  EXPECT_EQ(learner.table().hash(), before);
  QValues at_bound = QValues::Constant(learner.table().states(), kNumActions, -bound);
  EXPECT_NO_THROW(learner.replace_table(at_bound));
}

TEST(QBound, StepThatWouldLeaveTheBoundChangesNothing) {
  LearnerConfig config = preset_config("beyond");
  config.lambda = 0.9;
  config.alpha_visits = 0.0;
  config.alpha = 0.5;
  TdUpdate td(config, config.states.count());
  const double bound = q_bound(config.gamma);
  QTable q(config.states.count());
  q.set(1, 0, 0.99 * bound);  // an earlier pair of the episode, near the bound
  q.set(3, 0, bound);         // s' at the bound: a large TD error for (2, 0)
  Trace trace = {{1, 0, 0.9}};
  const QValues before = q.values();
  EXPECT_FALSE(td.learn(q, trace, {2, 0, 1.0, 3, false}));
  EXPECT_TRUE(q.values() == before);
  ASSERT_EQ(trace.size(), 1u);
  EXPECT_EQ(trace[0].eligibility, 0.9);
  EXPECT_EQ(td.visits()(2, 0), 0u);
  EXPECT_TRUE(td.learn(q, trace, {2, 0, 0.0, 3, true}));  // an ordinary step still learns
}

// CLI11's ranges let NaN through; every floating-point option of qserver also takes
// cli::FiniteNumber, so a NaN or inf is refused at start, naming the option.
TEST(Options, NonFiniteNumbersAreRefusedAtStart) {
  const fs::path dir = temp_dir("options");
  for (const std::string option : {"--epsilon", "--advance-success", "--loop-decay", "--gamma", "--checkpoint-period"}) {
    for (const std::string value : {"nan", "inf"}) {
      const fs::path out = dir / "qserver.out";
      EXPECT_NE(run({bin("qserver"), "--domain", "71", "--store", (dir / "vbrl.sqlite").string(), option, value}, out, 30s), 0)
          << option << " " << value;
      EXPECT_NE(read_file(out).find("not a finite number"), std::string::npos) << read_file(out);
    }
  }
  EXPECT_FALSE(fs::exists(dir / "vbrl.sqlite"));  // refused before the store is opened
}

// ---- against a running qserver -------------------------------------------------------------

struct Qctl {
  int domain;
  fs::path dir;
  int runs = 0;
  // Exit code and output of one qctl run.
  std::pair<int, std::string> operator()(std::vector<std::string> args) {
    args.insert(args.begin(), {bin("qctl"), "--domain", std::to_string(domain)});
    const fs::path out = dir / ("qctl-" + std::to_string(runs++) + ".out");
    const int rc = run(args, out, 30s);
    return {rc, read_file(out)};
  }
  nlohmann::json status() {
    const auto [rc, out] = (*this)({"status", "--json"});
    EXPECT_EQ(rc, 0) << out;
    return nlohmann::json::parse(out.substr(0, out.find('\n')), nullptr, false);
  }
};

std::string with_name_replaced(std::string text, const std::string& name) {
  const std::size_t at = text.find("'" + name + "'");
  return at == std::string::npos ? text : text.replace(at, name.size() + 2, "'NAME'");
}

TEST(ControlPlane, EveryFileAttackIsRefusedCountedAndLeavesTheTable) {
  const int domain = 70;
  const fs::path dir = temp_dir("control-plane");
  const fs::path control = dir / "control";
  fs::create_directories(control);
  fs::create_directories(dir / "outside");
  Process server({bin("qserver"), "--domain", std::to_string(domain), "--store", (control / "vbrl.sqlite").string(), "--seed", "1",
                  "--progress", "1"},
                 dir / "qserver.out");
  ASSERT_EQ(run({bin("sim_agent"), "--domain", std::to_string(domain), "--count", "2", "--episodes", "150", "--json"}, dir / "learn.out",
                300s),
            0)
      << read_file(dir / "learn.out");
  Qctl qctl{domain, dir};
  const nlohmann::json before = qctl.status();
  ASSERT_TRUE(before.contains("table_hash")) << before.dump();

  // Files a peer prepares for the server to load: huge finite values, a flipped value, a FIFO.
  {
    Checkpoint huge = small_checkpoint(0.0);
    huge.q(10, 2) = DBL_MAX;
    huge.q(11, 2) = -DBL_MAX;
    Store(control / "huge.sqlite").save_checkpoint(huge);
  }
  Store(control / "other.sqlite").save_checkpoint(small_checkpoint(0.5));
  Store(dir / "outside" / "outside.sqlite").save_checkpoint(small_checkpoint(0.5));
  ASSERT_EQ(::mkfifo((control / "fifo.sqlite").c_str(), 0600), 0);

  int refused = 0;
  const auto expect_refused = [&](const std::vector<std::string>& args) {
    const auto [rc, out] = qctl(args);
    EXPECT_NE(rc, 0) << out;
    EXPECT_NE(out.find("qserver refused"), std::string::npos) << out;
    ++refused;
    return out;
  };
  for (const std::string& path : std::vector<std::string>{(dir / "outside" / "x.sqlite").string(), "../outside/y.sqlite", "sub/z.sqlite", "vbrl.sqlite",
                                 "other.sqlite", "vbrl.sqlite-wal", "/tmp/../tmp/vbrl-control-plane-attack.sqlite"}) {
    expect_refused({"save", "--path", path});
  }
  EXPECT_FALSE(fs::exists(dir / "outside" / "x.sqlite"));
  EXPECT_FALSE(fs::exists(dir / "outside" / "y.sqlite"));
  EXPECT_FALSE(fs::exists("/tmp/vbrl-control-plane-attack.sqlite"));
  EXPECT_EQ(read_checkpoint_file((control / "other.sqlite").string()).q(0, 0), 0.5);

  // Loads: one message for a FIFO, a missing file, a directory, a path outside.
  std::string first;
  for (const std::string& name : std::vector<std::string>{"fifo.sqlite", "missing.sqlite", "..", (dir / "outside" / "outside.sqlite").string(), "/etc/passwd"}) {
    const std::string out = with_name_replaced(expect_refused({"load", name}), name);
    if (first.empty()) first = out;
    EXPECT_EQ(out, first) << name;
  }
  const std::string huge = expect_refused({"load", "huge.sqlite"});
  EXPECT_NE(huge.find("bound"), std::string::npos) << huge;

  const nlohmann::json after = qctl.status();  // still answering
  EXPECT_EQ(after["table_hash"], before["table_hash"]);
  EXPECT_EQ(after["control_refused"].get<int>() - before["control_refused"].get<int>(), refused) << after.dump();

  // Learning goes on, and the server stops cleanly with a checkpoint.
  ASSERT_EQ(run({bin("sim_agent"), "--domain", std::to_string(domain), "--count", "2", "--episodes", "20", "--json"}, dir / "more.out", 300s),
            0)
      << read_file(dir / "more.out");
  EXPECT_EQ(qctl.status()["learn_episodes"].get<int>(), before["learn_episodes"].get<int>() + 20);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl::test
