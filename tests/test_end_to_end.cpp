// test_end_to_end.cpp: real qserver, sim_agent and qctl processes over Cyclone DDS, each
// test on its own domain id with the loopback-only default configuration.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/dds.h"
#include "common/wire_string.h"
#include "tests/process.h"
#include "common/state_layout.h"
#include "common/topics.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::vector<std::string> server_args(int domain, const fs::path& store, int seed = 1) {
  return {bin("qserver"), "--domain", std::to_string(domain), "--store", store.string(), "--seed", std::to_string(seed), "--progress", "1"};
}

nlohmann::json agent(int domain, const fs::path& dir, const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> args = {bin("sim_agent"), "--domain", std::to_string(domain), "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const fs::path out = dir / (name + ".out");
  const int rc = run(args, out, 400s);
  EXPECT_EQ(rc, 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

nlohmann::json status(int domain, const fs::path& dir) {
  const fs::path out = dir / "status.out";
  EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}, out, 30s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

// One robot, so the table does not depend on how reports from several robots interleave
// (that depends on timing, and so on the machine's load): the figure is the same every run.
TEST(EndToEnd, LearnsToShootFromScratchOverDds) {
  const int domain = 101;
  const fs::path dir = temp_dir("learn");
  Process server(server_args(domain, dir / "vbrl.sqlite"), dir / "qserver.out");
  const nlohmann::json learn = agent(domain, dir, "learn", {"--count", "1", "--episodes", "1500", "--seed", "1"});
  EXPECT_EQ(learn["episodes"], 1500);
  const nlohmann::json eval = agent(domain, dir, "eval", {"--eval", "--difficulty", "0", "--count", "8", "--episodes", "500", "--seed", "2026"});
  std::cout << "greedy success at d = 0 after 1500 learning episodes: " << eval["success_rate"] << "\n";
  EXPECT_EQ(eval["episodes"], 500);
  EXPECT_GE(eval["success_rate"].get<double>(), 0.70);
  // Fewer episodes than robots: each asked-for episode still runs (it once ran none).
  const nlohmann::json few = agent(domain, dir, "few", {"--eval", "--count", "8", "--episodes", "3", "--seed", "2026"});
  EXPECT_EQ(few["episodes"], 3);
  const nlohmann::json few_learn = agent(domain, dir, "few-learn", {"--count", "8", "--episodes", "2", "--seed", "3"});
  EXPECT_EQ(few_learn["episodes"], 2);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(EndToEnd, RichLayoutLearnsAndItsStoreIsRefusedByAPaperServer) {
  const int domain = 110;
  const fs::path dir = temp_dir("rich");
  const fs::path store = dir / "vbrl.sqlite";
  {
    std::vector<std::string> args = server_args(domain, store);
    args.insert(args.end(), {"--states", "rich"});
    Process server(args, dir / "qserver1.out");
    const nlohmann::json learn = agent(domain, dir, "learn", {"--count", "2", "--episodes", "300"});  // --states auto
    EXPECT_EQ(learn["states"], "rich");
    const nlohmann::json st = status(domain, dir);
    EXPECT_EQ(st["learn_episodes"], 300);
    EXPECT_EQ(st["rejected_total"], 0) << st.dump();  // every report in the server's layout
    EXPECT_EQ(st["config"]["states"], "rich");
    const fs::path policy = dir / "policy.out";
    EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "policy", "--json", "--state", "ball(C,T) goal(C,F,Fo) rel(in)"}, policy, 30s), 0)
        << read_file(policy);
    EXPECT_EQ(nlohmann::json::parse(last_line(policy), nullptr, false)["label"], "ball(C,T) goal(C,F,Fo) rel(in)");
    const fs::path table = dir / "table.out";
    EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "table", "--json"}, table, 30s), 0) << read_file(table);
    const nlohmann::json t = nlohmann::json::parse(last_line(table), nullptr, false);
    EXPECT_EQ(t["layout"], "rich");
    EXPECT_EQ(t["states"].size(), 4694u);
    ASSERT_EQ(server.stop(), 0) << server.output();
  }
  // Without flags the store keeps its layout; a server told the paper's 319 states is refused,
  // and when that is marked as an override the store's table is refused by its layout.
  const fs::path resumed = dir / "qserver-resumed.out";
  EXPECT_EQ(run({bin("qserver"), "--store", store.string(), "--print-config"}, resumed, 30s), 0) << read_file(resumed);
  EXPECT_NE(read_file(resumed).find("\"states\": \"rich\""), std::string::npos) << read_file(resumed);
  std::vector<std::string> paper_args = server_args(domain, store);
  paper_args.insert(paper_args.end(), {"--states", "paper"});
  Process paper(paper_args, dir / "qserver2.out");
  EXPECT_EQ(paper.wait(30s), 2);
  EXPECT_NE(paper.output().find("learned with states = \"rich\"; states = \"paper\" from the command line differs"), std::string::npos)
      << paper.output();
  paper_args.insert(paper_args.end(), {"--override", "states"});
  Process forced(paper_args, dir / "qserver3.out");
  EXPECT_EQ(forced.wait(30s), 1);
  EXPECT_NE(forced.output().find("state layout 'rich'"), std::string::npos) << forced.output();
}

// --preset rich: SARSA(lambda) on the bearing=6,walls=1 states, with agents that follow the
// server's layout (their trackers dead-reckon the bearings and the posts) and no report refused.
TEST(EndToEnd, PresetRichLearnsBySarsaOnBearingStates) {
  const int domain = 112;
  const fs::path dir = temp_dir("preset-rich");
  std::vector<std::string> args = server_args(domain, dir / "vbrl.sqlite");
  args.insert(args.end(), {"--preset", "rich"});
  Process server(args, dir / "qserver.out");
  const nlohmann::json learn = agent(domain, dir, "learn", {"--count", "2", "--episodes", "300"});
  EXPECT_EQ(learn["states"], "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1");
  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(st["learn_episodes"], 300);
  EXPECT_EQ(st["rejected_total"], 0) << st.dump();
  EXPECT_EQ(st["config"]["sarsa"], true);
  EXPECT_EQ(st["config"]["lambda"], 0.95);
  EXPECT_EQ(st["config"]["state_count"], 2640);
  EXPECT_GT(st["stage"].get<int>(), 0) << "300 episodes should pass the first LEM stage";
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(EndToEnd, RestartedServerResumesTableAndCurriculum) {
  const int domain = 102;
  const fs::path dir = temp_dir("resume");
  const fs::path store = dir / "vbrl.sqlite";
  nlohmann::json before;
  {
    Process server(server_args(domain, store), dir / "qserver1.out");
    agent(domain, dir, "learn", {"--count", "2", "--episodes", "400"});
    before = status(domain, dir);
    ASSERT_EQ(server.stop(), 0) << server.output();
  }
  Process server(server_args(domain, store), dir / "qserver2.out");
  const nlohmann::json after = status(domain, dir);
  EXPECT_EQ(after["table_hash"], before["table_hash"]);
  EXPECT_EQ(after["stage"], before["stage"]);
  EXPECT_EQ(after["learn_episodes"], 400);
  EXPECT_GT(before["stage"].get<int>(), 0) << "400 episodes should pass the first LEM stage";
  EXPECT_EQ(server.stop(), 0);
}

TEST(EndToEnd, FixedSeedGivesABitIdenticalTable) {
  const int domain = 103;
  auto train = [&](int seed, const std::string& name) {
    const fs::path dir = temp_dir("determinism-" + name);
    Process server(server_args(domain, dir / "vbrl.sqlite", seed), dir / "qserver.out");
    agent(domain, dir, "learn", {"--count", "1", "--episodes", "150", "--seed", "3"});
    const auto hash = status(domain, dir)["table_hash"].get<std::uint64_t>();
    EXPECT_EQ(server.stop(), 0);
    return hash;
  };
  const std::uint64_t first = train(7, "a");
  EXPECT_EQ(train(7, "b"), first);
  EXPECT_NE(train(8, "c"), first);  // the hash does tell tables apart
}

TEST(EndToEnd, MalformedMessagesAreCountedAndNeverTouchTheTable) {
  const int domain = 104;
  const fs::path dir = temp_dir("malformed");
  Process server(server_args(domain, dir / "vbrl.sqlite"), dir / "qserver.out");
  agent(domain, dir, "learn", {"--count", "1", "--episodes", "30"});
  const nlohmann::json before = status(domain, dir);

  dds::Participant p(domain);
  dds::Writer<vbrl_msg_StateReport> w(p, topics::kState, topics::control_loop_qos());
  ASSERT_TRUE(dds::wait_for_match(w, 1, 10s));
  auto send = [&](const char* id, std::uint32_t seq, int state, double reward,
                  std::uint32_t layout = StateLayout::paper().code()) {
    vbrl_msg_StateReport m{};
    to_wire(m.agent_id, id);
    m.episode = 1;
    m.seq = seq;
    m.state = state;
    m.reward = reward;
    m.state_layout = layout;
    w.write(m);
  };
  send("intruder", 0, 999, 0.0);                         // state out of range
  send("intruder", 0, -3, 0.0);                          // negative state
  send("intruder", 0, 10, std::nan(""));                 // NaN reward
  send("intruder", 0, 10, 1e300);                        // reward out of range
  send("stranger", 9, 10, 0.0);                          // unknown agent mid-episode
  send(std::string(63, 'x').c_str(), 0, 5000, 0.0);     // longest id, state out of range
  send("rich-robot", 0, 10, 0.0, StateLayout::rich().code());  // discretised in another layout
  // An id with no NUL at all breaks the type's bound: Cyclone itself drops such a sample
  // on receipt, so it is not counted here, but it must not hurt the server either.
  vbrl_msg_StateReport unterminated{};
  std::memset(unterminated.agent_id, 'x', sizeof unterminated.agent_id);
  w.write(unterminated);
  std::this_thread::sleep_for(500ms);

  const nlohmann::json after = status(domain, dir);
  EXPECT_GE(after["rejected_total"].get<int>() - before["rejected_total"].get<int>(), 7);
  EXPECT_GE(after["rejected"]["state layout mismatch"].get<int>(), 1) << after.dump();
  EXPECT_EQ(after["table_hash"], before["table_hash"]);
  EXPECT_EQ(after["learn_episodes"], before["learn_episodes"]);
  const fs::path bad_policy = dir / "bad_policy.out";
  EXPECT_NE(run({bin("qctl"), "--domain", std::to_string(domain), "policy", "--state", "ball(Q,Q)"}, bad_policy, 30s), 0);
  EXPECT_NE(read_file(bad_policy).find("unknown state"), std::string::npos);
  EXPECT_NE(run({bin("qctl"), "--domain", std::to_string(domain), "load", (dir / "missing.sqlite").string()}, dir / "bad_load.out", 30s), 0);
  EXPECT_EQ(status(domain, dir)["table_hash"], before["table_hash"]);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// Each agent process names a reply partition in its reports; the server answers in that
// partition only, so a reader in another partition (or in the default one) sees nothing of
// it. --max-reply-partitions bounds the writers; a report past the bound is refused,
// counted, and not learned from.
TEST(EndToEnd, ActionsGoOnlyToTheReportsReplyPartition) {
  const int domain = 109;
  const fs::path dir = temp_dir("partitions");
  auto args = server_args(domain, dir / "vbrl.sqlite");
  args.insert(args.end(), {"--max-reply-partitions", "1"});
  Process server(args, dir / "qserver.out");

  dds::Participant p(domain);
  std::mutex mutex;
  std::vector<std::string> got_a, got_b, got_default;
  auto collect = [&](std::vector<std::string>& into) {
    return [&mutex, &into](const vbrl_msg_ActionCommand& a) {
      std::lock_guard lock(mutex);
      into.emplace_back(a.agent_id);
    };
  };
  dds::Reader<vbrl_msg_ActionCommand> in_a(p, topics::kAction, topics::control_loop_qos(), collect(got_a), "test-part-a");
  dds::Reader<vbrl_msg_ActionCommand> in_b(p, topics::kAction, topics::control_loop_qos(), collect(got_b), "test-part-b");
  dds::Reader<vbrl_msg_ActionCommand> in_default(p, topics::kAction, topics::control_loop_qos(), collect(got_default));
  dds::Writer<vbrl_msg_StateReport> w(p, topics::kState, topics::control_loop_qos());
  ASSERT_TRUE(dds::wait_for_match(w, 1, 10s));
  auto send = [&](const char* id, const char* partition) {
    vbrl_msg_StateReport m{};
    to_wire(m.agent_id, id);
    to_wire(m.reply_partition, partition);
    m.episode = 1;
    m.state = 10;
    m.state_layout = StateLayout::paper().code();
    m.mode = vbrl_msg_MODE_EVAL;
    w.write(m);
  };
  auto count = [&](const std::vector<std::string>& v) {
    std::lock_guard lock(mutex);
    return v.size();
  };
  // The partition's writer is created on this first report and may write the answer before
  // our reader has matched it, and then that answer is lost: resend, as sim_agent does, until
  // one arrives (the server answers a resend with the same action).
  for (int i = 0; i < 50 && count(got_a) == 0; ++i) {
    send("agent-a", "test-part-a");
    std::this_thread::sleep_for(100ms);
  }
  send("agent-d", "");           // the default partition still works
  send("agent-b", "test-part-b");  // a second partition: over the limit of 1
  send("agent-w", "test-*");       // a wildcard is no partition name
  for (int i = 0; i < 100 && count(got_default) == 0; ++i) std::this_thread::sleep_for(50ms);
  std::this_thread::sleep_for(300ms);

  {
    std::lock_guard lock(mutex);
    ASSERT_FALSE(got_a.empty());
    for (const std::string& id : got_a) EXPECT_EQ(id, "agent-a");  // resends may be answered twice
    EXPECT_EQ(got_default, std::vector<std::string>{"agent-d"});
    EXPECT_TRUE(got_b.empty());
  }
  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(st["rejected"]["reply partition limit reached"], 1) << st.dump();
  EXPECT_EQ(st["rejected"]["bad reply partition"], 1) << st.dump();
  EXPECT_EQ(st["agents"], 2) << st.dump();  // agent-b and agent-w never reached the learner
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// An agent process that exits leaves its reply partition's writer unmatched; the server
// deletes it 10 s later, while other agents keep asking for missions. The deletion once ran
// under the lock the mission listener waits for, and dds_delete waited on Cyclone's receive
// thread, which sat in that listener: the server froze (seen under deploy/reproduce.sh, gdb
// showed the two stacks). Many short-lived processes give many deletions while a busy fleet
// keeps the mission listener running; the server must keep answering. The freeze needs a
// mission to arrive during the deletion, so this does not catch it every time (it did not in
// two runs against the old code); it guards the path.
TEST(EndToEnd, AgentsKeepBeingServedWhileGoneProcessesWritersAreDeleted) {
  const int domain = 111;
  const fs::path dir = temp_dir("prune");
  Process server(server_args(domain, dir / "vbrl.sqlite"), dir / "qserver.out");
  const fs::path busy_out = dir / "busy.out";
  Process busy({bin("sim_agent"), "--domain", std::to_string(domain), "--count", "16", "--episodes", "200000", "--json"}, busy_out);
  int gone = 0;
  for (const auto began = std::chrono::steady_clock::now(); std::chrono::steady_clock::now() - began < 8s; ++gone) {
    agent(domain, dir, "gone", {"--count", "1", "--episodes", "1"});
  }
  std::this_thread::sleep_for(12s);  // every gone process's writer passes its 10 s
  const nlohmann::json st = status(domain, dir);
  EXPECT_GE(st["learn_episodes"].get<long long>(), gone) << st.dump();
  EXPECT_EQ(busy.stop(), 0) << read_file(busy_out);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(EndToEnd, CorruptStoreIsRefusedAndLeftAsItWas) {
  const fs::path dir = temp_dir("corrupt");
  const fs::path store = dir / "vbrl.sqlite";
  {
    std::ofstream out(store, std::ios::binary);
    out << "this is not a sqlite database, but someone's learned table might be in it";
  }
  const std::string bytes = read_file(store);
  Process server(server_args(105, store), dir / "qserver.out");
  EXPECT_EQ(server.wait(30s), 1);
  EXPECT_NE(server.output().find(store.string()), std::string::npos) << server.output();
  EXPECT_EQ(read_file(store), bytes);
}

TEST(EndToEnd, QctlShowsPolicyTableAndSavesALoadableStore) {
  const int domain = 106;
  const fs::path dir = temp_dir("qctl");
  Process server(server_args(domain, dir / "vbrl.sqlite"), dir / "qserver.out");
  agent(domain, dir, "learn", {"--count", "2", "--episodes", "200"});
  const fs::path policy = dir / "policy.out";
  ASSERT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "policy", "--state", "ball(C,N) goal(C,N,Fo)", "--json"}, policy, 30s), 0);
  const auto p = nlohmann::json::parse(last_line(policy));
  EXPECT_EQ(p["label"], "ball(C,N) goal(C,N,Fo)");
  EXPECT_EQ(p["q"].size(), 9u);
  const fs::path table = dir / "table.out";
  ASSERT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "table", "--json"}, table, 30s), 0);
  EXPECT_EQ(nlohmann::json::parse(last_line(table))["states"].size(), 319u);
  ASSERT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "save", "--path", "copy.sqlite"}, dir / "save.out", 30s), 0);
  EXPECT_TRUE(fs::is_regular_file(dir / "copy.sqlite"));  // the control directory: the store's own
  ASSERT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "load", "copy.sqlite"}, dir / "load.out", 30s), 0);
  EXPECT_EQ(server.stop(), 0);
}

}  // namespace
}  // namespace vbrl::test
