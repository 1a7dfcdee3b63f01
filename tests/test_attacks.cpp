// test_attacks.cpp: a hostile DDS participant (this test process) on the domain of a real
// qserver and real sim_agent processes: it reads the victims' reports and forges reports,
// actions, statuses, partitions and ids. Each attack is refused and counted, the table is
// unchanged, and the victim agent finishes its run as if the attacker were not there.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "common/dds.h"
#include "common/state_layout.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

nlohmann::json status(int domain, const fs::path& dir) {
  const fs::path out = dir / "status.out";
  EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}, out, 30s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

std::uint64_t rejected(const nlohmann::json& st, const char* reason) { return st["rejected"].value(reason, std::uint64_t{0}); }

long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// The attacker: a participant of its own, with a writer and a reader on each control topic.
struct Attacker {
  explicit Attacker(int domain)
      : participant(domain),
        states(participant, topics::kState, topics::control_loop_qos()),
        state_writer(participant, topics::kState, topics::control_loop_qos()) {}
  // Reports the victims sent, as the attacker sees them (any peer can read vbrl/state).
  std::vector<vbrl_msg_StateReport> overheard() {
    std::vector<vbrl_msg_StateReport> out;
    states.take_each([&](const vbrl_msg_StateReport& r) { out.push_back(r); });
    return out;
  }
  dds::Participant participant;
  dds::Reader<vbrl_msg_StateReport> states;
  dds::Writer<vbrl_msg_StateReport> state_writer;
};

std::vector<std::string> server_args(int domain, const fs::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string(), "--progress", "1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The victims report on vbrl/state (--single), the topic the attacker overhears; test_batch.cpp
// covers the batch topics' id binding.
std::vector<std::string> victim_args(int domain, std::vector<std::string> extra) {
  std::vector<std::string> a = {bin("sim_agent"), "--domain", std::to_string(domain), "--json", "--single", "--id-prefix", "victim"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The victim: two robots evaluating 200 episodes at d = 0.
const std::vector<std::string> kVictimEvaluation = {"--eval", "--difficulty", "0", "--count", "2", "--episodes", "200", "--seed", "5"};

// The server's counters after the victim's run: its 200 evaluation episodes, all counted, and
// nothing learned from anything the attacker sent.
void expect_victim_unaffected(const nlohmann::json& st, std::uint64_t table_before) {
  EXPECT_EQ(st["eval_episodes"], 200) << st.dump();
  EXPECT_EQ(st["updates"], 0);
  EXPECT_EQ(st["table_hash"], table_before);
}

TEST(Attacks, ReportsForgedUnderALiveAgentsIdAreRefusedAndTheAgentIsUnaffected) {
  const int domain = 200;
  const fs::path dir = temp_dir("attack_forged_reports");
  Process server(server_args(domain, dir), dir / "qserver.out");
  const std::uint64_t table_before = status(domain, dir)["table_hash"];
  Process victim(victim_args(domain, kVictimEvaluation),
                 dir / "victim.out");
  // The attack is on ids the server has bound already: before an id's first report reaches
  // the server, whoever uses it first gets it (without DDS Security a forged report can win
  // that race, and the victim then waits out --agent-idle; docs/DESIGN.md).
  for (int i = 0; i < 100 && status(domain, dir)["owned_agent_ids"] != 2; ++i) std::this_thread::sleep_for(50ms);
  Attacker attacker(domain);
  int forged = 0;
  const auto until = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < until) {
    for (vbrl_msg_StateReport r : attacker.overheard()) {
      r.seq = 0;  // restart (stall) the victim's episode
      attacker.state_writer.write(r);
      r.seq = 1;  // a forged goal, and a fabricated state
      r.reward = 1.0;
      r.terminated = true;
      attacker.state_writer.write(r);
      r.reward = 0.0;
      r.terminated = false;
      r.state = 7;
      r.seq = 2;
      attacker.state_writer.write(r);
      forged += 3;
    }
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_EQ(victim.wait(120s), 0) << victim.output();
  const nlohmann::json run = nlohmann::json::parse(last_line(dir / "victim.out"));
  EXPECT_EQ(run["episodes"], 200);
  const nlohmann::json st = status(domain, dir);
  std::cout << "forged reports: " << forged << ", refused as another participant's: " << rejected(st, "agent id owned by another participant") << "\n";
  EXPECT_GT(forged, 0);
  // Each forged report that reached the server was refused (keep-last 8 per id may drop some first).
  EXPECT_GT(rejected(st, "agent id owned by another participant"), 0u) << st.dump();
  EXPECT_LE(rejected(st, "agent id owned by another participant"), std::uint64_t(forged)) << st.dump();
  expect_victim_unaffected(st, table_before);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// Restarts under `ids` ids of the attacker's own ("<prefix>-<i>"), each a seq 0 of a new episode,
// the ids in turn, for 3 s at about 50 k reports a second (a pause each 64 keeps the victim's CPU).
// Returns the reports written.
long long flood_restarts(Attacker& attacker, const char* prefix, int ids) {
  std::vector<vbrl_msg_StateReport> mine(static_cast<std::size_t>(ids));
  for (int i = 0; i < ids; ++i) {
    mine[std::size_t(i)] = vbrl_msg_StateReport{};
    std::snprintf(mine[std::size_t(i)].agent_id, sizeof mine[std::size_t(i)].agent_id, "%s-%d", prefix, i);
    mine[std::size_t(i)].state_layout = StateLayout::paper().code();
    mine[std::size_t(i)].mode = vbrl_msg_MODE_EVAL;
  }
  long long flooded = 0;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < start + 3s) {
    vbrl_msg_StateReport& r = mine[std::size_t(flooded % ids)];
    ++r.episode;
    r.state = int(flooded % 319);
    attacker.state_writer.write(r);
    if (++flooded % 64 == 0) std::this_thread::sleep_for(1ms);
  }
  return flooded;
}

// A flood of restarts (seq 0 again and again, each a new episode) under the attacker's own
// ids: each would cost the server an answer, but restarts are off-protocol and draw on the
// id's bucket (qserver --off-protocol-rate / --off-protocol-burst, defaults 10/s and 20).
TEST(Attacks, AFloodOfRestartsIsRateLimitedPerIdAndTheVictimFinishes) {
  const int domain = 206;
  const fs::path dir = temp_dir("attack_restart_flood");
  Process server(server_args(domain, dir), dir / "qserver.out");
  const std::uint64_t table_before = status(domain, dir)["table_hash"];
  Process victim(victim_args(domain, kVictimEvaluation),
                 dir / "victim.out");
  Attacker attacker(domain);
  constexpr int kIds = 8;
  const auto start = std::chrono::steady_clock::now();
  const long long flooded = flood_restarts(attacker, "flooder", kIds);
  ASSERT_EQ(victim.wait(120s), 0) << victim.output();
  EXPECT_EQ(nlohmann::json::parse(last_line(dir / "victim.out"))["episodes"], 200);
  const nlohmann::json st = status(domain, dir);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::uint64_t limited = rejected(st, "off-protocol reports of the agent beyond its rate");
  std::cout << "restarts flooded: " << flooded << ", refused by the rate limit: " << limited << ", taken: " << st["abandoned_episodes"] << "\n";
  EXPECT_GT(limited, 0u) << st.dump();
  // Taken restarts: at most the burst plus the rate over the time since the flood began, per id.
  EXPECT_LE(st["abandoned_episodes"].get<double>(), kIds * (20.0 + 10.0 * elapsed_s)) << st.dump();
  expect_victim_unaffected(st, table_before);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// The same flood spread over 1024 ids of one participant, each restarting in turn: every id's
// own bucket stays full, so only the participant's (qserver --off-protocol-participant-rate /
// -burst, defaults 256/s and 512) bounds what the server takes and answers (issue 30: 4096 ids
// had 40,960 restarts a second taken before it).
TEST(Attacks, RestartsSpreadOverManyIdsAreBoundedPerParticipant) {
  const int domain = 199;
  const fs::path dir = temp_dir("attack_spread_restarts");
  Process server(server_args(domain, dir), dir / "qserver.out");
  const std::uint64_t table_before = status(domain, dir)["table_hash"];
  Process victim(victim_args(domain, kVictimEvaluation), dir / "victim.out");
  Attacker attacker(domain);
  constexpr int kIds = 1024;
  const auto start = std::chrono::steady_clock::now();
  const long long flooded = flood_restarts(attacker, "spread", kIds);
  ASSERT_EQ(victim.wait(120s), 0) << victim.output();
  EXPECT_EQ(nlohmann::json::parse(last_line(dir / "victim.out"))["episodes"], 200);
  const nlohmann::json st = status(domain, dir);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::uint64_t limited = rejected(st, "off-protocol reports of the participant beyond its rate");
  std::cout << "restarts flooded over " << kIds << " ids: " << flooded << ", refused by the participant's limit: " << limited
            << ", taken: " << st["abandoned_episodes"] << "\n";
  EXPECT_GT(limited, 0u) << st.dump();
  // The ids' own buckets are not what stops it (an id is let through about once in the 3 s).
  EXPECT_LT(rejected(st, "off-protocol reports of the agent beyond its rate"), limited / 100) << st.dump();
  // Taken restarts: at most the participant's burst plus its rate over the time since the flood began.
  EXPECT_LE(st["abandoned_episodes"].get<double>(), 512.0 + 256.0 * elapsed_s) << st.dump();
  expect_victim_unaffected(st, table_before);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Attacks, ActionsForgedByAnotherParticipantAreDroppedByTheAgent) {
  const int domain = 201;
  const fs::path dir = temp_dir("attack_forged_actions");
  Process server(server_args(domain, dir), dir / "qserver.out");
  Process victim(victim_args(domain, kVictimEvaluation),
                 dir / "victim.out");
  Attacker attacker(domain);
  std::map<std::string, std::unique_ptr<dds::Writer<vbrl_msg_ActionCommand>>> into;  // a writer per victim partition
  int forged = 0;
  const auto until = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < until) {
    for (const vbrl_msg_StateReport& r : attacker.overheard()) {
      auto& w = into[r.reply_partition];
      if (!w) w = std::make_unique<dds::Writer<vbrl_msg_ActionCommand>>(attacker.participant, topics::kAction, topics::control_loop_qos(), r.reply_partition);
      vbrl_msg_ActionCommand a{};
      std::memcpy(a.agent_id, r.agent_id, sizeof a.agent_id);
      a.episode = r.episode;
      a.seq = r.seq;
      a.action = forged % 2 ? 200 : 4;  // out of range, or a valid "stop-stop"
      w->write(a);
      ++forged;
    }
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_EQ(victim.wait(120s), 0) << victim.output();
  const nlohmann::json run = nlohmann::json::parse(last_line(dir / "victim.out"));
  std::cout << "forged actions: " << forged << ", dropped by the agent: " << run["foreign_messages"] << "\n";
  EXPECT_EQ(run["episodes"], 200);
  EXPECT_EQ(run["bad_actions"], 0);
  EXPECT_GT(run["foreign_messages"].get<long>(), 0);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Attacks, ARogueStatusMakesAgentsAskWhichServerAndTheNamedOneServesThem) {
  const int domain = 202;
  const fs::path dir = temp_dir("attack_rogue_status");
  Process server(server_args(domain, dir), dir / "qserver.out");
  const std::string real_id = status(domain, dir)["server_id"];
  dds::Participant rogue(domain);
  dds::Writer<vbrl_msg_ServerStatus> fake(rogue, topics::kStatus, topics::status_qos());
  vbrl_msg_ServerStatus st{};
  to_wire(st.server_id, std::string("rogue"));
  st.state_layout = StateLayout::parse("rich").code();
  fake.write(st);
  const fs::path unnamed = dir / "unnamed.out";
  EXPECT_NE(run(victim_args(domain, {"--eval", "--episodes", "10"}), unnamed, 60s), 0);
  EXPECT_NE(read_file(unnamed).find("several qservers"), std::string::npos) << read_file(unnamed);
  const fs::path named = dir / "named.out";
  ASSERT_EQ(run(victim_args(domain, {"--eval", "--episodes", "50", "--server", real_id}), named, 60s), 0) << read_file(named);
  const nlohmann::json r = nlohmann::json::parse(last_line(named));
  EXPECT_EQ(r["episodes"], 50);
  EXPECT_EQ(r["states"], "paper");
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// Reports in fresh ids, each naming its own reply partition, from one participant. Sent once
// the server's reader has matched the writer too (a volatile reader gets nothing sent before).
void flood(dds::Writer<vbrl_msg_StateReport>& w, int ids, bool own_partitions) {
  ASSERT_TRUE(dds::wait_for_match(w, 1, std::chrono::seconds(20)));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  for (int i = 0; i < ids; ++i) {
    vbrl_msg_StateReport r{};
    to_wire(r.agent_id, "flood-" + std::to_string(i));
    if (own_partitions) to_wire(r.reply_partition, "flood-partition-" + std::to_string(i));
    r.episode = 1;
    r.mode = vbrl_msg_MODE_EVAL;
    r.state_layout = StateLayout::paper().code();
    w.write_batched(r);
    if (i % 64 == 63) w.flush();
  }
  w.flush();
}

TEST(Attacks, OneParticipantCannotTakeEveryReplyPartition) {
  const int domain = 203;
  const fs::path dir = temp_dir("attack_partitions");
  Process server(server_args(domain, dir, {"--max-partitions-per-participant", "4"}), dir / "qserver.out");
  Attacker attacker(domain);
  flood(attacker.state_writer, 300, true);
  std::this_thread::sleep_for(1s);
  const fs::path out = dir / "agent.out";
  ASSERT_EQ(run(victim_args(domain, {"--eval", "--episodes", "50"}), out, 60s), 0) << read_file(out);
  EXPECT_EQ(nlohmann::json::parse(last_line(out))["episodes"], 50);
  const nlohmann::json st = status(domain, dir);
  EXPECT_GE(rejected(st, "reply partition limit reached"), 290u) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Attacks, TenThousandIdsAreCappedAndFreedWhenTheirParticipantLeaves) {
  const int domain = 204;
  const fs::path dir = temp_dir("attack_ids");
  Process server(server_args(domain, dir), dir / "qserver.out");
  status(domain, dir);
  const long rss_before = rss_kb(server.pid());
  {
    Attacker attacker(domain);
    flood(attacker.state_writer, 10000, false);
    std::this_thread::sleep_for(2s);
    const nlohmann::json st = status(domain, dir);
    std::cout << "agents held from one participant of 10000 ids: " << st["owned_agent_ids"] << ", qserver RSS " << rss_before << " kB -> "
              << rss_kb(server.pid()) << " kB\n";
    EXPECT_LE(st["owned_agent_ids"].get<int>(), 4096) << st.dump();
    EXPECT_GT(rejected(st, "agent limit of the participant reached"), 0u) << st.dump();
  }  // the attacker leaves: its writer's instances have no writers
  nlohmann::json st;
  for (int i = 0; i < 100; ++i) {
    st = status(domain, dir);
    if (st["owned_agent_ids"] == 0 && st["agents"] == 0) break;
    std::this_thread::sleep_for(200ms);
  }
  std::this_thread::sleep_for(1500ms);  // a tick returns the memory
  std::cout << "after the participant left: agents " << st["agents"] << ", qserver RSS " << rss_kb(server.pid()) << " kB\n";
  EXPECT_EQ(st["owned_agent_ids"], 0) << st.dump();
  EXPECT_EQ(st["agents"], 0) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Attacks, IdleIdsExpire) {
  const int domain = 205;
  const fs::path dir = temp_dir("attack_idle");
  Process server(server_args(domain, dir, {"--agent-idle", "2"}), dir / "qserver.out");
  Attacker attacker(domain);  // stays, silent
  flood(attacker.state_writer, 100, false);
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(status(domain, dir)["owned_agent_ids"], 100);
  nlohmann::json st;
  for (int i = 0; i < 50; ++i) {
    st = status(domain, dir);
    if (st["owned_agent_ids"] == 0) break;
    std::this_thread::sleep_for(200ms);
  }
  EXPECT_EQ(st["owned_agent_ids"], 0) << st.dump();
  EXPECT_EQ(st["agents"], 0) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl::test
