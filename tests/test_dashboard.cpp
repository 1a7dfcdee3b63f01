// test_dashboard.cpp: vbrl_dashboard against a real qserver and real sim_agent processes (DDS
// domain 134, page on port 4401): it shows each agent's last action, yet holds none of the
// server's reply partitions once the agent process that named it has gone, so a server with
// a small --max-reply-partitions keeps serving agent processes that come and go while a
// dashboard runs (docs/DESIGN.md "The dashboard").
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "common/dds.h"
#include "common/topics.h"
#include "tests/process.h"

using namespace vbrl::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace dds = vbrl::dds;

namespace {

constexpr int kDomain = 134;
constexpr int kPort = 4401;
constexpr int kMaxReplyPartitions = 2;  // qserver --max-reply-partitions: fewer than the processes below
constexpr int kLaterProcesses = 4;      // short agent processes after the first, one after another

// The reply partitions the agents' state reports and batches name, as the dashboard learns them.
class PartitionWatch {
 public:
  PartitionWatch(const dds::Participant& p)
      : reader_(p, vbrl::topics::kState, vbrl::topics::control_loop_qos()), batches_(p, vbrl::topics::kStateBatch, vbrl::topics::batch_qos()) {}
  std::set<std::string> named() {
    reader_.take_each([&](const vbrl_msg_StateReport& r) { named_.insert(r.reply_partition); });
    batches_.take_each([&](const vbrl_msg_StateBatch& b) { named_.insert(b.reply_partition); });
    return named_;
  }

 private:
  dds::Reader<vbrl_msg_StateReport> reader_;
  dds::Reader<vbrl_msg_StateBatch> batches_;
  std::set<std::string> named_;
};

// A writer of vbrl/action in one reply partition that never writes: it matches the readers
// there, which are the agent process's own and any dashboard's.
using Probe = dds::Writer<vbrl_msg_ActionCommand>;

template <typename F>
bool eventually(F&& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

// The one reply partition named by reports since `before` was taken.
std::optional<std::string> new_partition(PartitionWatch& watch, const std::set<std::string>& before, std::chrono::milliseconds timeout) {
  std::optional<std::string> found;
  eventually(
      [&] {
        for (const std::string& p : watch.named()) {
          if (!before.contains(p)) found = p;
        }
        return found.has_value();
      },
      timeout);
  return found;
}

// The dashboard's row of some agent with an action shown ([id, body, mode, episode, state,
// action, ...]), read from its page's snapshot.
bool dashboard_shows_an_action() {
  httplib::Client page("127.0.0.1", kPort);
  const auto res = page.Get("/api/snapshot");
  if (!res || res->status != 200) return false;
  const nlohmann::json rows = nlohmann::json::parse(res->body, nullptr, false)["agents"]["rows"];
  for (const auto& row : rows) {
    if (row.is_array() && row.size() > 5 && row[5].is_string() && !row[5].get<std::string>().empty()) return true;
  }
  return false;
}

nlohmann::json server_status(const fs::path& out) {
  EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(kDomain), "status", "--json"}, out, 30s), 0) << read_file(out);
  return last_json_line(out);
}

}  // namespace

TEST(Dashboard, ShowsActionsAndHoldsNoReplyPartitionOfAGoneAgentProcess) {
  const fs::path dir = temp_dir("dashboard");
  Process server({bin("qserver"), "--domain", std::to_string(kDomain), "--store", (dir / "store.sqlite").string(),
                  "--max-reply-partitions", std::to_string(kMaxReplyPartitions), "--progress", "60"},
                 dir / "qserver.out");
  Process dashboard({bin("vbrl_dashboard"), "--domain", std::to_string(kDomain), "--port", std::to_string(kPort)}, dir / "dashboard.out");
  ASSERT_TRUE(server.started() && dashboard.started());
  const dds::Participant test(kDomain);
  PartitionWatch watch(test);

  // A long-running agent process: the dashboard shows its actions, read in its partition (the
  // probe there matches the agent's reader and the dashboard's); once it has gone, nothing.
  {
    Process agents({bin("sim_agent"), "--domain", std::to_string(kDomain), "--count", "2", "--episodes", "100000000"}, dir / "agents-0.out");
    const std::optional<std::string> partition = new_partition(watch, {}, 60s);
    ASSERT_TRUE(partition) << "no report from the first agent process: " << agents.output();
    const Probe probe(test, vbrl::topics::kAction, vbrl::topics::control_loop_qos(), *partition);
    EXPECT_TRUE(eventually([] { return dashboard_shows_an_action(); }, 30s)) << read_file(dir / "dashboard.out");
    EXPECT_TRUE(eventually([&] { return probe.matched() == 2; }, 30s)) << "readers in '" << *partition << "': " << probe.matched();
    ASSERT_EQ(agents.stop(), 0) << agents.output();
    EXPECT_TRUE(eventually([&] { return probe.matched() == 0; }, 20s))
        << probe.matched() << " reader(s) left in '" << *partition << "' after its process stopped";
  }

  // More agent processes than the server has reply partitions, one after another: each is
  // served, and the dashboard lets go of each one's partition once it has gone.
  for (int i = 1; i <= kLaterProcesses; ++i) {
    const std::set<std::string> before = watch.named();
    Process agents({bin("sim_agent"), "--domain", std::to_string(kDomain), "--count", "2", "--episodes", "4", "--seed", std::to_string(i),
                    "--json"},
                   dir / ("agents-" + std::to_string(i) + ".out"));
    const std::optional<std::string> partition = new_partition(watch, before, 60s);
    ASSERT_TRUE(partition) << "no report from agent process " << i << ": " << agents.output();
    const Probe probe(test, vbrl::topics::kAction, vbrl::topics::control_loop_qos(), *partition);
    ASSERT_EQ(agents.wait(120s), 0) << "agent process " << i << " (reply partition limit " << kMaxReplyPartitions << "): " << agents.output();
    EXPECT_TRUE(eventually([&] { return probe.matched() == 0; }, 20s))
        << probe.matched() << " reader(s) left in '" << *partition << "' after its process ended";
  }

  const nlohmann::json status = server_status(dir / "status.out");
  std::cout << "after " << 1 + kLaterProcesses << " agent processes: reply_partitions " << status.value("reply_partitions", -1)
            << ", learning episodes " << status.value("learn_episodes", -1) << ", rejected " << status["rejected"].dump() << "\n";
  EXPECT_EQ(status["rejected"].value("reply partition limit reached", 0), 0) << status.dump();
  EXPECT_LE(status.value("reply_partitions", 99), kMaxReplyPartitions) << status.dump();
  EXPECT_EQ(dashboard.stop(), 0) << read_file(dir / "dashboard.out");
  EXPECT_EQ(server.stop(), 0) << read_file(dir / "qserver.out");
}
