// test_batch.cpp: the batch topics (vbrl/state_batch, vbrl/action_batch; docs/PROTOCOL.md
// "Batches") against a real qserver, with a client of this process writing StateBatch samples
// by hand and real sim_agent processes (batched by default, --single for one sample a report).
// Each entry obeys the single report's rules: a bad entry is refused alone and counted with its
// reason, an id bound to another participant is refused, single and batch agents learn into one
// table, a killed batch process's ids are freed, one robot learns the same table on either path,
// and on a secured domain the batch topics carry the roles' grants. DDS domains 42-47.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <thread>
#include <vector>

#include "common/dds.h"
#include "common/state_batch.h"
#include "common/state_layout.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "tests/process.h"
#include "tests/wait_until.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::vector<std::string> server_args(int domain, const fs::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {bin("qserver"), "--domain",  std::to_string(domain), "--store", (dir / "vbrl.sqlite").string(),
                                "--preset",     "paper",     "--progress",           "1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

nlohmann::json status(int domain, const fs::path& dir) {
  const fs::path out = dir / "status.out";
  EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}, out, 30s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

std::uint64_t rejected(const nlohmann::json& st, const char* reason) { return st["rejected"].value(reason, std::uint64_t{0}); }

// An opening report (seq 0) of `agent_id` in the paper layout, in `partition`.
vbrl_msg_StateReport opening(const std::string& agent_id, const std::string& partition, int state = 10) {
  vbrl_msg_StateReport m{};
  to_wire(m.agent_id, agent_id);
  to_wire(m.reply_partition, partition);
  m.episode = 1;
  m.state = state;
  m.mode = vbrl_msg_MODE_LEARN;
  m.state_layout = StateLayout::paper().code();
  return m;
}

// A batch client: one participant, a StateBatch writer and the ActionBatch reader of its reply
// partition, and a single report writer for the cases that mix both.
struct BatchClient {
  BatchClient(int domain, const std::string& reply_partition)
      : partition(reply_partition),
        participant(domain),
        batches(participant, topics::kStateBatch, topics::batch_qos()),
        answers(participant, topics::kActionBatch, topics::batch_qos(), {}, reply_partition),
        single(participant, topics::kState, topics::control_loop_qos()),
        single_answers(participant, topics::kAction, topics::control_loop_qos(), {}, reply_partition) {}

  void send(const std::vector<vbrl_msg_StateReport>& entries) {
    std::vector<vbrl_msg_StateReport> copy = entries;
    batches.write(borrowed_state_batch(partition, ++seq, copy));
  }
  // Sends a batch of one opening report under `agent_id` until it is answered: the server opens
  // the reply partition's writer on the first batch naming it, and what it writes before that
  // writer matches our reader is lost (an agent would resend it). A repeated opening report is
  // a duplicate, answered again and not refused.
  bool open_route(const std::string& agent_id) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      send({opening(agent_id, partition)});
      if (!answered(500ms).empty()) return true;
    }
    return false;
  }
  // The agent ids of the next ActionBatch answering this client, in order; empty on timeout.
  std::vector<std::string> answered(std::chrono::milliseconds timeout = 10s) {
    std::vector<std::string> ids;
    wait_until(
        [&] {
          answers.take_each([&](const vbrl_msg_ActionBatch& a) {
            if (a.batch_seq != seq) return;  // an earlier batch's, answered late
            for (std::uint32_t i = 0; i < a.actions._length; ++i) ids.push_back(from_wire(a.actions._buffer[i].agent_id));
          });
          return !ids.empty();
        },
        timeout);
    return ids;
  }

  std::string partition;
  std::uint64_t seq = 0;
  dds::Participant participant;
  dds::Writer<vbrl_msg_StateBatch> batches;
  dds::Reader<vbrl_msg_ActionBatch> answers;
  dds::Writer<vbrl_msg_StateReport> single;
  dds::Reader<vbrl_msg_ActionCommand> single_answers;
};

TEST(Batch, OnlyTheBadEntriesAreRefusedEachCountedWithItsReason) {
  const int domain = 42;
  const fs::path dir = temp_dir("batch-bad-entries");
  Process server(server_args(domain, dir), dir / "qserver.out");
  BatchClient client(domain, "batch-test-a");
  ASSERT_TRUE(dds::wait_for_match(client.batches, 1, 20s)) << server.output();
  ASSERT_TRUE(client.open_route("warm-up"));
  std::vector<vbrl_msg_StateReport> entries = {opening("good-0", client.partition), opening("good-1", client.partition, 11)};
  entries.push_back(opening("bad-state", client.partition, 100000));
  entries.push_back(opening("bad-start", client.partition));
  entries.back().reward = 1.0;
  entries.back().terminated = true;
  entries.push_back(opening("bad-mode", client.partition));
  entries.back().mode = 7;
  entries.push_back(opening("bad-partition", client.partition));
  to_wire(entries.back().reply_partition, "somewhere-else");
  client.send(entries);
  EXPECT_EQ(client.answered(), (std::vector<std::string>{"good-0", "good-1"}));

  // The next round: good-0 follows with seq 1 and is answered and learned from; good-1 jumps
  // to seq 5, out of order, refused alone.
  vbrl_msg_StateReport next = opening("good-0", client.partition, 12);
  next.seq = 1;
  vbrl_msg_StateReport jump = opening("good-1", client.partition, 12);
  jump.seq = 5;
  client.send({jump, next});
  EXPECT_EQ(client.answered(), (std::vector<std::string>{"good-0"}));

  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(rejected(st, "state out of range"), 1u) << st.dump();
  EXPECT_EQ(rejected(st, "episode start with an outcome"), 1u) << st.dump();
  EXPECT_EQ(rejected(st, "unknown mode"), 1u) << st.dump();
  EXPECT_EQ(rejected(st, "bad reply partition"), 1u) << st.dump();
  EXPECT_EQ(rejected(st, "out-of-order seq"), 1u) << st.dump();
  EXPECT_EQ(st["rejected_total"], 5) << st.dump();
  EXPECT_EQ(st["updates"], 1) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Batch, AnEntryUnderAnIdBoundToAnotherParticipantIsRefusedAlone) {
  const int domain = 43;
  const fs::path dir = temp_dir("batch-owned-id");
  Process server(server_args(domain, dir), dir / "qserver.out");
  BatchClient owner(domain, "batch-test-owner"), other(domain, "batch-test-other");
  ASSERT_TRUE(dds::wait_for_match(owner.batches, 1, 20s)) << server.output();
  ASSERT_TRUE(dds::wait_for_match(other.batches, 1, 20s)) << server.output();
  // One id bound by a single report, one by a batch: both are the owner's.
  ASSERT_TRUE(wait_until(
      [&] {
        owner.single.write(opening("by-single", owner.partition));
        return wait_until([&] { return owner.single_answers.take_each([](const auto&) {}) > 0; }, 500ms);
      },
      10s));
  ASSERT_TRUE(owner.open_route("by-batch"));
  ASSERT_TRUE(other.open_route("others-own"));

  other.send({opening("by-single", other.partition), opening("others-new", other.partition), opening("by-batch", other.partition)});
  EXPECT_EQ(other.answered(), (std::vector<std::string>{"others-new"}));
  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(rejected(st, "agent id owned by another participant"), 2u) << st.dump();
  EXPECT_EQ(st["owned_agent_ids"], 4) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

std::vector<std::string> agent_args(int domain, std::vector<std::string> extra) {
  std::vector<std::string> a = {bin("sim_agent"), "--domain", std::to_string(domain), "--json"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

TEST(Batch, BatchAndSingleAgentsLearnIntoOneTable) {
  const int domain = 44;
  const fs::path dir = temp_dir("batch-mixed");
  Process server(server_args(domain, dir), dir / "qserver.out");
  Process batched(agent_args(domain, {"--count", "8", "--episodes", "300", "--id-prefix", "batched"}), dir / "batched.out");
  Process single(agent_args(domain, {"--single", "--count", "8", "--episodes", "300", "--id-prefix", "single"}), dir / "single.out");
  Process split(agent_args(domain, {"--batch-split", "2", "--count", "8", "--episodes", "300", "--id-prefix", "split"}),
                dir / "split.out");
  for (Process* agent : {&batched, &single, &split}) ASSERT_EQ(agent->wait(180s), 0) << agent->output();
  for (const char* out : {"batched.out", "single.out", "split.out"}) {
    const nlohmann::json run = last_json_line(dir / out);
    EXPECT_EQ(run["episodes"], 300) << out << ": " << run.dump();
    EXPECT_EQ(run["bad_actions"], 0) << out;
    EXPECT_GT(run["exchanges"].get<long>(), 1000) << out;
  }
  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(st["learn_episodes"], 900) << st.dump();
  EXPECT_EQ(st["rejected_total"], 0) << st.dump();
  EXPECT_EQ(st["owned_agent_ids"], 0) << "every batch's ids are freed when its agent process leaves: " << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// A batch process killed (SIGKILL: nothing disposed) loses its writers once its DDS lease runs
// out (10 s on the loopback config), and every id its batches carried is freed then.
TEST(Batch, TheIdsOfAKilledBatchProcessAreFreedWhenItsWriterIsGone) {
  const int domain = 47;
  const fs::path dir = temp_dir("batch-killed");
  Process server(server_args(domain, dir), dir / "qserver.out");
  Process agent(agent_args(domain, {"--count", "6", "--episodes", "100000000"}), dir / "agent.out");
  ASSERT_TRUE(wait_until([&] { return status(domain, dir)["owned_agent_ids"] == 6; }, 30s)) << agent.output();
  ::kill(agent.pid(), SIGKILL);
  agent.wait(5s);
  EXPECT_TRUE(wait_until([&] { return status(domain, dir)["owned_agent_ids"] == 0; }, 30s)) << status(domain, dir).dump();
  EXPECT_EQ(status(domain, dir)["agents_freed"], 6);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// One robot is answered in one order whichever path it takes, so the same seeds learn the same
// table on either; a fresh server each time.
std::uint64_t table_after_one_robot(int domain, const std::string& name, const std::vector<std::string>& path_flags) {
  const fs::path dir = temp_dir("batch-determinism-" + name);
  Process server(server_args(domain, dir, {"--seed", "3"}), dir / "qserver.out");
  std::vector<std::string> args = {"--count", "1", "--episodes", "60", "--seed", "3"};
  args.insert(args.end(), path_flags.begin(), path_flags.end());
  EXPECT_EQ(run(agent_args(domain, args), dir / "agent.out", 180s), 0) << read_file(dir / "agent.out");
  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(st["learn_episodes"], 60) << st.dump();
  EXPECT_GT(st["updates"].get<long>(), 200) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
  return st["table_hash"].get<std::uint64_t>();
}

TEST(Batch, OneRobotLearnsTheSameTableBatchedOrNot) {
  const std::uint64_t batched = table_after_one_robot(45, "batched", {});
  EXPECT_EQ(table_after_one_robot(45, "batched-again", {}), batched) << "the batched path is not deterministic";
  EXPECT_EQ(table_after_one_robot(45, "single", {"--single"}), batched) << "the single path learned another table";
}

// Secured: deploy/security.sh's roles on the batch topics.
const fs::path& security_dir() {
  static const fs::path dir = [] {
    const fs::path root = temp_dir("batch-security");
    const int rc = run({std::string(VBRL_SOURCE_DIR) + "/deploy/security.sh", (root / "ca").string(), "robot7"}, root / "ca.out", 60s);
    EXPECT_EQ(rc, 0) << read_file(root / "ca.out");
    return root / "ca";
  }();
  return dir;
}

std::vector<std::string> secured(const std::string& role, std::vector<std::string> argv) {
  argv.insert(argv.begin(), {"/usr/bin/env", "VBRL_SECURITY=" + security_dir().string() + ":" + role});
  return argv;
}

template <typename Make>
void expect_refused(Make&& make, const char* what) {
  EXPECT_THROW(make(), dds::DdsError) << what << " was created";
}

TEST(Batch, SecuredBatchTopicsCarryTheRolesGrants) {
  const int domain = 46;
  const fs::path dir = temp_dir("batch-secured");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  {
    dds::Participant observer(domain, dds::SecurityIdentity{security_dir().string(), "observer"});
    expect_refused([&] { dds::Writer<vbrl_msg_StateBatch>(observer, topics::kStateBatch, topics::batch_qos()); }, "observer's batch writer");
    expect_refused([&] { dds::Reader<vbrl_msg_ActionBatch>(observer, topics::kActionBatch, topics::batch_qos(), {}, "*"); },
                   "observer's answer reader");
  }
  {
    dds::Participant robot7(domain, dds::SecurityIdentity{security_dir().string(), "robot7"});
    expect_refused([&] { dds::Writer<vbrl_msg_ActionBatch>(robot7, topics::kActionBatch, topics::batch_qos(), "*"); },
                   "an agent's answer writer");
    expect_refused([&] { dds::Reader<vbrl_msg_ActionBatch>(robot7, topics::kActionBatch, topics::batch_qos(), {}, "vbrl-reply-agent-*"); },
                   "robot7's answer reader in another identity's partitions");
    dds::Writer<vbrl_msg_StateBatch> own(robot7, topics::kStateBatch, topics::batch_qos());
    EXPECT_TRUE(dds::wait_for_match(own, 1, 20s)) << "robot7's batch writer must match the secured server";
  }
  const fs::path out = dir / "agent.out";
  ASSERT_EQ(run(secured("robot7", agent_args(domain, {"--count", "4", "--episodes", "100"})), out, 120s), 0) << read_file(out);
  const nlohmann::json agent = last_json_line(out);
  EXPECT_EQ(agent["episodes"], 100) << agent.dump();
  EXPECT_GT(agent["exchanges"].get<long>(), 300) << agent.dump();
  const fs::path st_out = dir / "status.out";
  ASSERT_EQ(run(secured("control", {bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}), st_out, 30s), 0);
  const nlohmann::json st = last_json_line(st_out);
  EXPECT_EQ(st["learn_episodes"], 100) << st.dump();
  EXPECT_EQ(st["rejected_total"], 0) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl::test
