// test_security.cpp: DDS Security end to end (docs/DESIGN.md "DDS Security"). Identities
// come from deploy/security.sh, run twice: vbrl's CA (with agent identities robot7, and robot8
// added later) and a foreign one. Real qserver, sim_agent and qctl processes run secured
// through VBRL_SECURITY; the attacker is a participant of this process, with no identity, with
// a foreign CA's, or with vbrl's own agent, robot7, observer and dashboard identities (one
// identity per process and domain: Cyclone's access control holds one). Each test on its own
// DDS domain (80-99, 153; 207-208 for the wire).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <utility>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include "common/dds.h"
#include "common/state_layout.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "robot_agent/referee/referee_call.h"
#include "robot_agent/referee/referee_listener.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// vbrl's CA and a foreign one, made once for the whole test program.
const fs::path& security_dir(const std::string& name) {
  static const fs::path root = temp_dir("security");
  static const bool made = [] {
    for (const char* ca : {"vbrl", "foreign"}) {
      const fs::path out = root / (std::string(ca) + ".out");
      // vbrl's CA also makes the agent identity robot7 (AnAgentIdentityReadsOnlyItsOwnActions).
      std::vector<std::string> argv = {std::string(VBRL_SOURCE_DIR) + "/deploy/security.sh", (root / ca).string()};
      if (std::string(ca) == "vbrl") argv.push_back("robot7");
      const int rc = run(argv, out, 60s);
      EXPECT_EQ(rc, 0) << read_file(out);
    }
    return true;
  }();
  static const fs::path vbrl = root / "vbrl", foreign = root / "foreign";
  (void)made;
  return name == "vbrl" ? vbrl : foreign;
}

dds::SecurityIdentity identity(const std::string& ca, const std::string& role) { return {security_dir(ca).string(), role}; }

// The strongest outsider: the foreign CA's server identity with permissions, signed by that
// CA, to publish and subscribe every topic in every partition.
dds::SecurityIdentity foreign_allowed_everything() {
  const fs::path dir = security_dir("foreign");
  static const bool granted = [&dir] {
    std::string xml = read_file(dir / "server" / "permissions.xml");
    const auto rule = [](const char* kind) {
      return std::string("<") + kind + "><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></" +
             kind + ">";
    };
    const std::size_t begin = xml.find("<publish>"), end = xml.find("</allow_rule>");
    xml.replace(begin, end - begin, rule("publish") + rule("subscribe"));
    std::ofstream(dir / "everything.xml") << xml;
    const std::string sign = "openssl smime -sign -text -in " + (dir / "everything.xml").string() + " -out " +
                             (dir / "server" / "permissions.p7s").string() + " -signer " + (dir / "ca.pem").string() +
                             " -inkey " + (dir / "ca.key").string();
    return std::system(sign.c_str()) == 0;
  }();
  EXPECT_TRUE(granted);
  return identity("foreign", "server");
}

// argv run with VBRL_SECURITY naming vbrl's identity for role, through env(1).
std::vector<std::string> secured(const std::string& role, std::vector<std::string> argv) {
  argv.insert(argv.begin(), {"/usr/bin/env", "VBRL_SECURITY=" + security_dir("vbrl").string() + ":" + role});
  return argv;
}

std::vector<std::string> server_args(int domain, const fs::path& dir) {
  return {bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string(), "--seed", "1",
          "--progress", "1"};
}
std::vector<std::string> agent_args(int domain, int episodes) {
  return {bin("sim_agent"), "--domain", std::to_string(domain), "--json", "--count", "2", "--episodes", std::to_string(episodes)};
}

nlohmann::json run_json(const std::vector<std::string>& argv, const fs::path& out) {
  const int rc = run(argv, out, 120s);
  EXPECT_EQ(rc, 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

// The server's status, asked by the control role.
nlohmann::json status(int domain, const fs::path& dir) {
  return run_json(secured("control", {bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}), dir / "status.out");
}

nlohmann::json unsecured_status(int domain, const fs::path& dir) {
  return run_json({bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}, dir / "status.out");
}

// What an attacker got from the domain: samples read on any topic, and answers to its own
// forged episodes and control requests (the server answers the report opening an episode
// it accepted, and a request it carried out), each counted once however many readers see it.
struct AttackResult {
  int episodes_forged = 0;
  int requests_sent = 0;
  int samples_read = 0;
  int episodes_answered = 0;
  int requests_answered = 0;
  std::uint32_t writers_matched = 0;
};

dds::Qos remote_only(dds::Qos q) {
  dds_qset_ignorelocal(q.get(), DDS_IGNORELOCAL_PROCESS);
  return q;
}

// One participant on `domain` (no identity, or the given one) reads every vbrl topic in
// every partition and, every 100 ms for `duration`, forges what issue 19 found effective:
// 20 episodes (a report opening each, one ending it with a goal), control requests (status,
// save), an out-of-range action in every partition and a status with another layout.
AttackResult attack(int domain, const std::optional<dds::SecurityIdentity>& who, std::chrono::milliseconds duration) {
  dds::Participant p(domain, who);
  // The attacker's readers must not count its own forgeries: every entity ignores this process.
  const auto loop = remote_only(topics::control_loop_qos()), control = remote_only(topics::control_qos()),
             status = remote_only(topics::status_qos());
  std::atomic<int> read{0};
  std::mutex mutex;
  std::set<std::pair<std::string, std::uint32_t>> answered;  // (agent id, episode)
  std::set<std::uint64_t> replies;                           // request ids
  const auto count = [&read](const auto&) { ++read; };
  const auto on_action = [&](const vbrl_msg_ActionCommand& a) {
    ++read;
    std::lock_guard lock(mutex);
    if (std::string(a.agent_id).rfind("forged-", 0) == 0) answered.emplace(a.agent_id, a.episode);
  };
  dds::Reader<vbrl_msg_ActionCommand> actions(p, topics::kAction, loop, on_action, "*");
  dds::Reader<vbrl_msg_ActionCommand> default_actions(p, topics::kAction, loop, on_action);
  dds::Reader<vbrl_msg_Mission> missions(p, topics::kMission, loop, count, "*");
  dds::Reader<vbrl_msg_StateReport> reports(p, topics::kState, loop, count);
  dds::Reader<vbrl_msg_MissionRequest> mission_requests(p, topics::kMissionRequest, loop, count);
  dds::Reader<vbrl_msg_ServerStatus> statuses(p, topics::kStatus, status, count);
  dds::Reader<vbrl_msg_ControlRequest> requests(p, topics::kControlRequest, control, count);
  dds::Reader<vbrl_msg_ControlReply> control_replies(p, topics::kControlReply, control,
                                                     [&](const vbrl_msg_ControlReply& r) {
                                                       ++read;
                                                       std::lock_guard lock(mutex);
                                                       if (std::string(r.client_id) == "forged-client") replies.insert(r.request_id);
                                                     });
  dds::Writer<vbrl_msg_StateReport> report_writer(p, topics::kState, loop);
  dds::Writer<vbrl_msg_ControlRequest> request_writer(p, topics::kControlRequest, control);
  dds::Writer<vbrl_msg_ActionCommand> action_writer(p, topics::kAction, loop, "*");
  dds::Writer<vbrl_msg_ServerStatus> status_writer(p, topics::kStatus, status);
  const auto deadline = std::chrono::steady_clock::now() + duration;
  std::uint32_t round = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    ++round;
    for (int i = 0; i < 20; ++i) {
      vbrl_msg_StateReport m{};
      to_wire(m.agent_id, "forged-" + std::to_string(i));
      m.episode = round;
      m.state = 10;
      m.state_layout = StateLayout::paper().code();
      m.mode = vbrl_msg_MODE_LEARN;
      report_writer.write(m);
      m.seq = 1;
      m.reward = 1.0;
      m.terminated = true;
      report_writer.write(m);
    }
    for (const std::uint8_t kind : {vbrl_msg_REQ_STATUS, vbrl_msg_REQ_SAVE}) {
      vbrl_msg_ControlRequest r{};
      to_wire(r.client_id, "forged-client");
      r.request_id = 2 * round + kind;
      r.kind = kind;
      request_writer.write(r);
    }
    vbrl_msg_ActionCommand a{};
    to_wire(a.agent_id, "forged-0");
    a.episode = round;
    a.action = 200;
    action_writer.write(a);
    vbrl_msg_ServerStatus s{};
    to_wire(s.server_id, "rogue");
    s.state_layout = StateLayout::rich().code();
    s.state_count = StateLayout::rich().count();
    status_writer.write(s);
    std::this_thread::sleep_for(100ms);
  }
  std::lock_guard lock(mutex);
  AttackResult result{int(round) * 20, int(round) * 2, read, int(answered.size()), int(replies.size()), 0};
  result.writers_matched = report_writer.matched() + request_writer.matched() + action_writer.matched() + status_writer.matched();
  return result;
}

// What a secured server counted, before and after an attack.
void expect_unchanged(const nlohmann::json& before, const nlohmann::json& after) {
  for (const char* field : {"learn_episodes", "updates", "rejected_total", "table_hash", "duplicates", "abandoned_episodes"}) {
    EXPECT_EQ(after[field], before[field]) << field << " changed: " << after.dump();
  }
}

TEST(Security, SecuredServerAndAgentsLearn) {
  const int domain = 80;
  const fs::path dir = temp_dir("secure-learn");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  const nlohmann::json learn = run_json(secured("agent", agent_args(domain, 200)), dir / "learn.out");
  EXPECT_EQ(learn["episodes"], 200);
  EXPECT_GT(learn["exchanges"].get<int>(), 1000);
  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(st["learn_episodes"], 200) << st.dump();
  EXPECT_EQ(st["rejected_total"], 0) << st.dump();
  EXPECT_GT(st["updates"].get<int>(), 1000) << st.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
  EXPECT_NE(server.output().find("listening on DDS domain"), std::string::npos) << server.output();
}

// The same attack against an unsecured server: the figure the secured tests compare with.
TEST(Security, WithoutSecurityTheAttackIsAccepted) {
  const int domain = 81;
  const fs::path dir = temp_dir("unsecured-attack");
  Process server(server_args(domain, dir), dir / "qserver.out");
  run_json(agent_args(domain, 20), dir / "learn.out");
  const nlohmann::json before = unsecured_status(domain, dir);
  const AttackResult r = attack(domain, std::nullopt, 3s);
  const nlohmann::json after = unsecured_status(domain, dir);
  const int learned = after["learn_episodes"].get<int>() - before["learn_episodes"].get<int>();
  std::cout << "without security: " << r.episodes_answered << " of " << r.episodes_forged << " forged episodes answered and "
            << learned << " learned, " << r.requests_answered << " of " << r.requests_sent
            << " forged control requests answered, " << r.samples_read << " samples read\n";
  EXPECT_GT(learned, 0);
  EXPECT_GT(r.episodes_answered, 0);
  EXPECT_GT(r.requests_answered, 0);
  EXPECT_GT(r.samples_read, 0);
  EXPECT_GT(r.writers_matched, 0u);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// An attacker with no certificate, or with a foreign CA's identity allowed everything, on a
// secured domain while a secured victim agent learns.
void expect_shut_out(int domain, const std::string& name, const std::optional<dds::SecurityIdentity>& who) {
  const fs::path dir = temp_dir(name);
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  run_json(secured("agent", agent_args(domain, 20)), dir / "warmup.out");
  const nlohmann::json before = status(domain, dir);
  Process victim(secured("agent", agent_args(domain, 100)), dir / "victim.out");
  const AttackResult r = attack(domain, who, 4s);
  std::cout << name << ": " << r.episodes_answered << " of " << r.episodes_forged << " forged episodes answered, "
            << r.requests_answered << " of " << r.requests_sent << " forged control requests answered, " << r.samples_read
            << " samples read\n";
  EXPECT_EQ(r.samples_read, 0);
  EXPECT_EQ(r.episodes_answered, 0);
  EXPECT_EQ(r.requests_answered, 0);
  EXPECT_EQ(r.writers_matched, 0u);
  ASSERT_EQ(victim.wait(120s), 0) << victim.output();
  const nlohmann::json v = nlohmann::json::parse(last_line(dir / "victim.out"), nullptr, false);
  EXPECT_EQ(v["episodes"], 100);
  EXPECT_EQ(v["bad_actions"], 0);
  const nlohmann::json after = status(domain, dir);
  EXPECT_EQ(after["learn_episodes"].get<int>() - before["learn_episodes"].get<int>(), 100) << after.dump();
  EXPECT_EQ(after["rejected_total"], before["rejected_total"]) << after.dump();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Security, ParticipantWithoutCertificateSeesNothingAndIsNotHeard) {
  expect_shut_out(82, "no-certificate", std::nullopt);
}

TEST(Security, ParticipantOfAnotherCaSeesNothingAndIsNotHeard) {
  expect_shut_out(83, "foreign-ca", foreign_allowed_everything());
}

// With no victim running, nothing the shut-out attacker sends may move a single counter.
TEST(Security, ShutOutAttackLeavesTheServerUnchanged) {
  const int domain = 84;
  const fs::path dir = temp_dir("unchanged");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  run_json(secured("agent", agent_args(domain, 20)), dir / "learn.out");
  const nlohmann::json before = status(domain, dir);
  attack(domain, std::nullopt, 2s);
  attack(domain, foreign_allowed_everything(), 2s);
  expect_unchanged(before, status(domain, dir));
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// Access control refuses, in the participant itself, every writer its permissions do not
// grant; a granted one still matches the secured server.
void expect_refused(const std::function<void()>& create, const char* what) {
  try {
    create();
    ADD_FAILURE() << what << " was created";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("Not Allowed By Security"), std::string::npos) << what << ": " << e.what();
  }
}

TEST(Security, AgentCertificateCannotPublishActionsOrControlRequests) {
  const int domain = 85;
  const fs::path dir = temp_dir("agent-permissions");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  dds::Participant p(domain, identity("vbrl", "agent"));
  expect_refused([&] { dds::Writer<vbrl_msg_ActionCommand>(p, topics::kAction, topics::control_loop_qos(), "*"); }, "action writer");
  expect_refused([&] { dds::Writer<vbrl_msg_ActionCommand>(p, topics::kAction, topics::control_loop_qos()); }, "action writer");
  expect_refused([&] { dds::Writer<vbrl_msg_ControlRequest>(p, topics::kControlRequest, topics::control_qos()); },
                 "control request writer");
  expect_refused([&] { dds::Writer<vbrl_msg_ServerStatus>(p, topics::kStatus, topics::status_qos()); }, "status writer");
  expect_refused([&] { dds::Writer<vbrl_msg_Mission>(p, topics::kMission, topics::control_loop_qos()); }, "mission writer");
  expect_refused([&] { dds::Writer<vbrl_msg_ControlReply>(p, topics::kControlReply, topics::control_qos()); },
                 "control reply writer");
  dds::Writer<vbrl_msg_StateReport> reports(p, topics::kState, topics::control_loop_qos());
  EXPECT_TRUE(dds::wait_for_match(reports, 1, 10s)) << "the agent's own report writer must match the server";
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// Permissions files are not secret, but a grant holds only for its subject: an agent's
// certificate and key with the server's signed permissions make no participant.
TEST(Security, AnotherRolesPermissionsDoNotFitAnAgentCertificate) {
  const fs::path vbrl = security_dir("vbrl"), mixed = temp_dir("mixed-role");
  fs::create_directories(mixed / "agent");
  for (const char* f : {"ca.pem", "governance.p7s"}) fs::copy_file(vbrl / f, mixed / f);
  for (const char* f : {"cert.pem", "key.pem"}) fs::copy_file(vbrl / "agent" / f, mixed / "agent" / f);
  fs::copy_file(vbrl / "server" / "permissions.p7s", mixed / "agent" / "permissions.p7s");
  EXPECT_THROW(dds::Participant(88, dds::SecurityIdentity{mixed.string(), "agent"}), dds::DdsError);
}

TEST(Security, ObserverOnlyReadsStatus) {
  const int domain = 86;
  const fs::path dir = temp_dir("observer");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  dds::Participant p(domain, identity("vbrl", "observer"));
  expect_refused([&] { dds::Writer<vbrl_msg_StateReport>(p, topics::kState, topics::control_loop_qos()); }, "report writer");
  expect_refused([&] { dds::Reader<vbrl_msg_ActionCommand>(p, topics::kAction, topics::control_loop_qos(), {}, "*"); },
                 "action reader");
  std::atomic<int> statuses{0};
  dds::Reader<vbrl_msg_ServerStatus> reader(p, topics::kStatus, topics::status_qos(), [&](const auto&) { ++statuses; });
  for (int i = 0; i < 200 && statuses == 0; ++i) std::this_thread::sleep_for(50ms);
  EXPECT_GT(statuses.load(), 0) << "the observer reads the secured server's status";
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// Only the referee role calls a real robot's episodes, and an agent hears it; an agent's
// certificate cannot publish calls.
TEST(Security, OnlyTheRefereeRoleCallsEpisodes) {
  const int domain = 89;
  dds::Participant agent(domain, identity("vbrl", "agent"));
  expect_refused([&] { dds::Writer<vbrl_msg_RefereeCall>(agent, topics::kReferee, topics::referee_qos()); }, "referee writer");
  RefereeListener listener(agent, {"robo", ""});
  // The referee in its own process (one process holds one identity per domain): calls "ready"
  // every 0.2 s, while the secured handshake completes, then a goal.
  const fs::path dir = temp_dir("referee-secured");
  Process referee(secured("referee", {"/bin/sh", "-c",
                                      "(for i in $(seq 40); do printf r; sleep 0.2; done; printf g; sleep 2) | " + bin("referee") +
                                          " --domain " + std::to_string(domain) + " --robot robo --id keys-secured keys"}),
                  dir / "referee.out");
  std::optional<RefereeSignal> heard;
  for (int i = 0; i < 1000 && heard != RefereeSignal::kGoal; ++i) {
    heard = listener.next();
    if (!heard) std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(referee.wait(30s), 0) << referee.output();
  EXPECT_EQ(listener.referee(), "keys-secured");
  EXPECT_EQ(heard, RefereeSignal::kGoal);
}

// ---- Roles mean what they say (issue 30, point 7) ------------------------------------------------

// A request written, repeated every 300 ms as qctl does, until its reply comes in `partition`:
// the reply, or nullopt after 20 s.
std::optional<vbrl_msg_ControlReply> ask_until_answered(dds::Writer<vbrl_msg_ControlRequest>& writer,
                                                        dds::Reader<vbrl_msg_ControlReply>& replies, vbrl_msg_ControlRequest request) {
  std::optional<vbrl_msg_ControlReply> got;
  std::string error;
  for (int tries = 0; tries < 200 && !got; ++tries) {
    if (tries % 6 == 0) writer.write(request);
    std::this_thread::sleep_for(50ms);
    replies.take_each([&](const vbrl_msg_ControlReply& r) {
      if (r.request_id != request.request_id) return;
      got = vbrl_msg_ControlReply{};
      got->ok = r.ok;
      std::memcpy(got->error, r.error, sizeof got->error);
    });
  }
  return got;
}

// A dashboard's certificate may ask for reads only: it cannot publish on vbrl/control_change,
// and a save or load it sends on vbrl/control_request, which it may publish on, is refused by
// the server with the reason and counted (control_wrong_topic); nothing is written or loaded.
// Its replies come in its own partitions (vbrl-dashboard-*), and it cannot read qctl's.
TEST(Security, DashboardCertificateCannotSaveOrLoad) {
  const int domain = 90;
  const fs::path dir = temp_dir("dashboard-role");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  run_json(secured("agent", agent_args(domain, 20)), dir / "learn.out");
  ASSERT_EQ(run(secured("control", {bin("qctl"), "--domain", std::to_string(domain), "save", "--path", "kept.sqlite"}),
                dir / "save.out", 60s),
            0)
      << read_file(dir / "save.out");
  const nlohmann::json before = status(domain, dir);
  dds::Participant p(domain, identity("vbrl", "dashboard"));
  expect_refused([&] { dds::Writer<vbrl_msg_ControlRequest>(p, topics::kControlChange, topics::control_qos()); },
                 "control change writer");
  for (const char* partition : {"vbrl-qctl-*", "*", ""}) {
    expect_refused([&] { dds::Reader<vbrl_msg_ControlReply>(p, topics::kControlReply, topics::control_qos(), {}, partition); },
                   "control reply reader outside vbrl-dashboard-*");
  }
  const std::string partition = "vbrl-dashboard-test-" + std::to_string(::getpid());
  dds::Writer<vbrl_msg_ControlRequest> writer(p, topics::kControlRequest, topics::control_qos());
  dds::Reader<vbrl_msg_ControlReply> replies(p, topics::kControlReply, topics::control_qos(), {}, partition);
  ASSERT_TRUE(dds::wait_for_match(writer, 1, 20s)) << "the dashboard's read path matches the secured server";
  std::uint64_t id = 1;
  for (const auto& [kind, path] : std::vector<std::pair<std::uint8_t, std::string>>{
           {vbrl_msg_REQ_SAVE, "dashboard.sqlite"}, {vbrl_msg_REQ_SAVE, ""}, {vbrl_msg_REQ_LOAD, "kept.sqlite"}}) {
    vbrl_msg_ControlRequest r{};
    to_wire(r.client_id, "dashboard-test");
    r.request_id = id++;
    r.kind = kind;
    to_wire(r.path, path);
    to_wire(r.reply_partition, partition);
    const std::optional<vbrl_msg_ControlReply> reply = ask_until_answered(writer, replies, r);
    ASSERT_TRUE(reply) << "no reply to kind " << int(kind);
    EXPECT_FALSE(reply->ok);
    EXPECT_NE(std::string(reply->error).find("is read-only"), std::string::npos) << reply->error;
  }
  vbrl_msg_ControlRequest read{};
  to_wire(read.client_id, "dashboard-test");
  read.request_id = id++;
  read.kind = vbrl_msg_REQ_STATUS;
  to_wire(read.reply_partition, partition);
  const std::optional<vbrl_msg_ControlReply> status_reply = ask_until_answered(writer, replies, read);
  ASSERT_TRUE(status_reply);
  EXPECT_TRUE(status_reply->ok) << "the dashboard reads: " << status_reply->error;
  // The figure: 99 saves written in 4 s by a dashboard certificate. Now a save every
  // 40 ms for 4 s, each under a new name, answered or not: no file.
  int sent = 0, answered = 0;
  const auto until = std::chrono::steady_clock::now() + 4s;
  while (std::chrono::steady_clock::now() < until) {
    vbrl_msg_ControlRequest r{};
    to_wire(r.client_id, "dashboard-test");
    r.request_id = id++;
    r.kind = vbrl_msg_REQ_SAVE;
    to_wire(r.path, "flood-" + std::to_string(++sent) + ".sqlite");
    to_wire(r.reply_partition, partition);
    writer.write(r);
    std::this_thread::sleep_for(40ms);
    replies.take_each([&](const vbrl_msg_ControlReply& reply) { answered += !reply.ok; });
  }
  int written = 0;
  for (const auto& entry : fs::directory_iterator(dir)) written += entry.path().filename().string().rfind("flood-", 0) == 0;
  EXPECT_EQ(written, 0);
  EXPECT_GT(answered, 0);
  EXPECT_FALSE(fs::exists(dir / "dashboard.sqlite"));
  const nlohmann::json after = status(domain, dir);
  EXPECT_GE(after["control_wrong_topic"].get<int>(), 3 + answered) << after.dump();
  EXPECT_EQ(after["table_hash"], before["table_hash"]);
  std::cout << "dashboard certificate: no change writer; " << sent << " saves sent in 4 s on the read topic, " << answered
            << " answered refused, " << written << " files written; control_wrong_topic " << after["control_wrong_topic"]
            << ", control_rate_limited " << after["control_rate_limited"] << "\n";
  EXPECT_EQ(server.stop(), 0) << server.output();
  EXPECT_NE(server.output().find("vbrl/control_request is read-only"), std::string::npos);
}

// The control role saves and loads through qctl on a secured domain (vbrl/control_change).
TEST(Security, ControlCertificateSavesAndLoads) {
  const int domain = 91;
  const fs::path dir = temp_dir("control-role");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  run_json(secured("agent", agent_args(domain, 20)), dir / "learn.out");
  const nlohmann::json saved =
      run_json(secured("control", {bin("qctl"), "--domain", std::to_string(domain), "save", "--path", "control.sqlite", "--json"}),
               dir / "save.out");
  EXPECT_EQ(saved["saved"], "control.sqlite") << saved.dump();
  EXPECT_TRUE(fs::exists(dir / "control.sqlite"));
  const nlohmann::json loaded =
      run_json(secured("control", {bin("qctl"), "--domain", std::to_string(domain), "load", "control.sqlite", "--json"}),
               dir / "load.out");
  EXPECT_EQ(loaded["loaded"], "control.sqlite") << loaded.dump();
  const nlohmann::json st = status(domain, dir);
  EXPECT_EQ(st["control_refused"], 0) << st.dump();
  EXPECT_EQ(st["control_wrong_topic"], 0) << st.dump();
  EXPECT_EQ(st["table_hash"], loaded["table_hash"]);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// deploy/security.sh --add-agent: agent identity `name` added to vbrl's CA directory (once per
// test program); its exit status.
int add_agent_identity(const std::string& name, const fs::path& dir) {
  const fs::path vbrl = security_dir("vbrl");
  if (fs::exists(vbrl / name)) return 0;
  return run({std::string(VBRL_SOURCE_DIR) + "/deploy/security.sh", "--add-agent", vbrl.string(), name}, dir / "add-agent.out", 60s);
}

// argv run with VBRL_SECURITY naming vbrl's agent identity `agent`.
std::vector<std::string> as_agent(const std::string& agent, std::vector<std::string> argv) {
  argv.insert(argv.begin(), {"/usr/bin/env", "VBRL_SECURITY=" + security_dir("vbrl").string() + ":" + agent});
  return argv;
}

// Each agent identity reads vbrl/action only in its own reply partitions (vbrl-reply-NAME-*):
// robot7's certificate can open no reader in robot8's partitions, nor one in every partition,
// nor one whose pattern would match both; the reader it may open in its own matches nothing and
// receives nothing while robot8 learns, then robot7's own agent learns and that reader hears it.
TEST(Security, AnAgentIdentityReadsOnlyItsOwnActions) {
  const int domain = 92;
  const fs::path vbrl = security_dir("vbrl"), dir = temp_dir("agent-partitions");
  ASSERT_EQ(add_agent_identity("robot8", dir), 0) << read_file(dir / "add-agent.out");
  // The agents report on vbrl/state (--single), so their answers come on vbrl/action, the topic
  // whose partitions are checked here (test_batch.cpp checks vbrl/action_batch's).
  const auto as = [&](const std::string& agent, std::vector<std::string> argv) {
    argv.push_back("--single");
    return as_agent(agent, std::move(argv));
  };
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  dds::Participant robot7(domain, identity("vbrl", "robot7"));
  for (const char* partition : {"vbrl-reply-robot8-*", "*", "", "vbrl-reply-robot[78]-*", "vbrl-reply-agent-*", "vbrl-*"}) {
    expect_refused([&] { dds::Reader<vbrl_msg_ActionCommand>(robot7, topics::kAction, topics::control_loop_qos(), {}, partition); },
                   "robot7's action reader in another's partitions");
  }
  std::atomic<int> heard{0};
  dds::Reader<vbrl_msg_ActionCommand> own(robot7, topics::kAction, topics::control_loop_qos(), [&](const auto&) { ++heard; },
                                          topics::identity_reply_prefix("robot7") + "*");
  Process victim(as("robot8", agent_args(domain, 200)), dir / "robot8.out");
  std::atomic<bool> learning{true};
  std::atomic<std::uint32_t> most_matched{0};
  std::thread watch([&] {
    while (learning) {
      most_matched = std::max(most_matched.load(), own.matched());
      std::this_thread::sleep_for(20ms);
    }
  });
  const int victim_rc = victim.wait(120s);
  learning = false;
  watch.join();
  ASSERT_EQ(victim_rc, 0) << victim.output();
  const nlohmann::json v = nlohmann::json::parse(last_line(dir / "robot8.out"), nullptr, false);
  EXPECT_EQ(v["episodes"], 200) << v.dump();
  EXPECT_EQ(v["bad_actions"], 0);
  EXPECT_GT(v["exchanges"].get<int>(), 500) << "robot8's actions went out while robot7 listened";
  EXPECT_EQ(most_matched.load(), 0u) << "robot7's reader matched a writer while robot8 learned";
  EXPECT_EQ(heard.load(), 0) << "robot7's certificate read robot8's actions";
  const nlohmann::json mine = run_json(as("robot7", agent_args(domain, 50)), dir / "robot7.out");
  EXPECT_EQ(mine["episodes"], 50) << "robot7's own agent learns in its own partition";
  EXPECT_GT(heard.load(), 0) << "the reader robot7 may open hears robot7's own actions";
  std::cout << "robot7's reader: " << heard.load() << " actions heard, all robot7's own; none of robot8's "
            << v["exchanges"] << " exchanges\n";
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// Missions go to the requester's reply partition, and agent identity NAME reads vbrl/mission
// only in vbrl-reply-NAME-*: robot7's certificate can open no mission reader in robot8's
// partitions, in every partition or in the default one. robot7 then names robot8's reply
// partition in reports and mission requests of its own ids while robot8 learns: the server
// refuses each (that partition's writers reach robot8's readers and none of robot7's) and counts
// it; robot8 learns on, untouched (every episode it played learned, none other), and robot7's
// own agent learns in its partition.
TEST(Security, AnAgentIdentityReadsOnlyItsOwnMissionsAndCannotAnswerIntoAnothers) {
  const int domain = 153;
  const fs::path dir = temp_dir("agent-missions");
  ASSERT_EQ(add_agent_identity("robot8", dir), 0) << read_file(dir / "add-agent.out");
  Process server(secured("server", server_args(domain, dir)), dir / "qserver.out");
  dds::Participant robot7(domain, identity("vbrl", "robot7"));
  for (const char* partition : {"vbrl-reply-robot8-*", "*", "", "vbrl-reply-robot[78]-*", "vbrl-reply-agent-*"}) {
    expect_refused([&] { dds::Reader<vbrl_msg_Mission>(robot7, topics::kMission, topics::control_loop_qos(), {}, partition); },
                   "robot7's mission reader outside its own partitions");
  }
  std::atomic<int> heard{0};
  dds::Reader<vbrl_msg_Mission> own(robot7, topics::kMission, topics::control_loop_qos(), [&](const auto&) { ++heard; },
                                    topics::identity_reply_prefix("robot7") + "*");
  dds::Writer<vbrl_msg_StateReport> reports(robot7, topics::kState, topics::control_loop_qos());
  dds::Writer<vbrl_msg_MissionRequest> requests(robot7, topics::kMissionRequest, topics::control_loop_qos());
  ASSERT_TRUE(dds::wait_for_match(reports, 1, 20s) && dds::wait_for_match(requests, 1, 20s));
  Process victim(as_agent("robot8", agent_args(domain, 100000000)), dir / "robot8.out");  // until stopped
  // robot8's process answers in vbrl-reply-robot8-<host>-<its pid>.
  std::string victims = topics::identity_reply_partition("robot8");
  victims.replace(victims.rfind('-') + 1, std::string::npos, std::to_string(victim.pid()));
  std::this_thread::sleep_for(3s);  // robot8 learning, its readers matched by the server's writers
  int sent = 0;
  for (std::uint32_t round = 1; round <= 40; ++round) {
    for (int i = 0; i < 10; ++i, sent += 2) {
      vbrl_msg_StateReport r{};
      to_wire(r.agent_id, "robot7-forged-" + std::to_string(i));
      to_wire(r.reply_partition, victims);
      r.episode = round;
      r.state = 10;
      r.state_layout = StateLayout::paper().code();
      r.mode = vbrl_msg_MODE_LEARN;
      reports.write(r);
      vbrl_msg_MissionRequest q{};
      to_wire(q.agent_id, "robot7-forged-m" + std::to_string(i));
      to_wire(q.reply_partition, victims);
      q.episode = round;
      requests.write(q);
    }
    std::this_thread::sleep_for(50ms);
  }
  std::this_thread::sleep_for(1s);  // robot8 learns on after the attack
  ASSERT_EQ(victim.stop(), 0) << victim.output();
  const nlohmann::json v = nlohmann::json::parse(last_line(dir / "robot8.out"), nullptr, false);
  EXPECT_GT(v["episodes"].get<int>(), 100) << v.dump();
  EXPECT_EQ(v["bad_actions"], 0);
  EXPECT_EQ(v["bad_missions"], 0);
  const nlohmann::json st = status(domain, dir);
  const auto refused = st["rejected"].value("reply partition read by other participants, not the sender", 0);
  std::cout << "robot7 naming robot8's partition " << victims << ": " << refused << " of " << sent
            << " reports and mission requests refused; robot8 played " << v["episodes"] << " episodes\n";
  EXPECT_EQ(refused, sent) << st.dump();
  EXPECT_EQ(st["learn_episodes"], v["episodes"]) << "the server learned from other episodes than robot8's: " << st.dump();
  EXPECT_EQ(heard.load(), 0) << "robot7's mission reader heard another's missions";
  const nlohmann::json mine = run_json(as_agent("robot7", agent_args(domain, 50)), dir / "robot7.out");
  EXPECT_EQ(mine["episodes"], 50) << "robot7's own agent gets its missions in its own partition";
  EXPECT_GT(heard.load(), 0) << "the mission reader robot7 may open hears robot7's own missions";
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// The switch itself: DIR:ROLE or nothing, and a missing file named before Cyclone sees it.
// Every sample leaves encrypted (deploy/security.sh's governance: each submessage encrypted with
// AES-GCM, the payload inside it): a raw socket on `lo` sees every packet of a secured agent
// and server learning, and none holds the agent's id, which every report and action carries;
// the same run unsecured shows it, so the capture would see it. A raw socket needs
// CAP_NET_RAW: without it the test is skipped, saying so.
class LoopbackCapture {
 public:
  LoopbackCapture() : fd_(::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL))) {
    if (fd_ < 0) return;
    sockaddr_ll at{};
    at.sll_family = AF_PACKET;
    at.sll_protocol = htons(ETH_P_ALL);
    at.sll_ifindex = int(if_nametoindex("lo"));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    timeval wait{0, 100000};  // 100 ms: the reading thread checks for stop that often
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
    reader_ = std::thread([this] { read_packets(); });
  }
  ~LoopbackCapture() { stop(); }
  bool open() const { return fd_ >= 0; }
  // Stops capturing; returns {packets seen, packets holding `marker`}.
  std::pair<int, int> stop() {
    stop_ = true;
    if (reader_.joinable()) reader_.join();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return {packets_, hits_};
  }
  void look_for(const std::string& marker) { marker_ = marker; }

 private:
  void read_packets() {
    std::vector<char> buf(65536);
    while (!stop_) {
      const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
      if (n <= 0) continue;
      ++packets_;
      if (std::string_view(buf.data(), std::size_t(n)).find(marker_) != std::string_view::npos) ++hits_;
    }
  }
  int fd_;
  std::string marker_;
  std::atomic<bool> stop_{false};
  int packets_ = 0, hits_ = 0;
  std::thread reader_;
};

// Packets on `lo` while sim_agent (ids "<prefix>-N") learns 50 episodes against a fresh server,
// secured or not; returns {packets, packets holding the prefix}.
std::pair<int, int> capture_learning(int domain, bool secure, const std::string& prefix) {
  const fs::path dir = temp_dir(secure ? "wire-secured" : "wire-plain");
  std::vector<std::string> server = server_args(domain, dir), agent = agent_args(domain, 50);
  agent.insert(agent.end(), {"--id-prefix", prefix});
  if (secure) server = secured("server", server), agent = secured("agent", agent);
  LoopbackCapture capture;
  capture.look_for(prefix);
  Process qserver(server, dir / "qserver.out");
  const nlohmann::json learn = run_json(agent, dir / "learn.out");
  EXPECT_EQ(learn["episodes"], 50) << learn.dump();
  EXPECT_EQ(qserver.stop(), 0) << qserver.output();
  return capture.stop();
}

TEST(Security, NoSampleLeavesInClear) {
  if (!LoopbackCapture().open()) GTEST_SKIP() << "no raw socket on lo (needs CAP_NET_RAW): the wire is not looked at";
  const std::string prefix = "wire-" + std::to_string(::getpid());
  const auto [plain_packets, plain_hits] = capture_learning(207, false, prefix + "p");
  EXPECT_GT(plain_hits, 100) << "the capture must see an unsecured agent's id (" << plain_packets << " packets)";
  const auto [packets, hits] = capture_learning(208, true, prefix + "s");
  EXPECT_GT(packets, 1000);
  EXPECT_EQ(hits, 0) << hits << " of " << packets << " packets hold the secured agent's id in clear";
}

TEST(Security, VbrlSecurityIsDirColonRole) {
  ::setenv("VBRL_SECURITY", "", 1);
  EXPECT_FALSE(dds::security_from_env().has_value());
  ::setenv("VBRL_SECURITY", "/etc/vbrl-security:agent", 1);
  const auto id = dds::security_from_env();
  ASSERT_TRUE(id.has_value());
  EXPECT_EQ(id->dir, "/etc/vbrl-security");
  EXPECT_EQ(id->role, "agent");
  for (const char* bad : {"/etc/vbrl-security", "/etc/vbrl-security:", ":agent"}) {
    ::setenv("VBRL_SECURITY", bad, 1);
    EXPECT_THROW(dds::security_from_env(), dds::DdsError) << bad;
  }
  ::unsetenv("VBRL_SECURITY");
}

TEST(Security, AMissingIdentityFileIsNamed) {
  const dds::SecurityIdentity wrong_role{security_dir("vbrl").string(), "pilot"};
  try {
    dds::Participant p(87, wrong_role);
    ADD_FAILURE() << "a participant was created with the identity of a role that does not exist";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find(security_dir("vbrl").string() + "/pilot/cert.pem"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vbrl::test
