// test_attacks_agent.cpp: a hostile DDS participant (this test process) against the agent
// side: real qserver, sim_agent, real_agent and robot_emulator processes, each test on a DDS
// domain of its own. The attacker poses as the attached server (its server_id from another
// participant), as a server sending unplayable missions, as the referee (heard first, after
// the bound one left, or flooding under other ids) and as the robots (ids claimed before
// their agents start). Each attack is refused and counted, and the victim finishes its run.
// VBRL_ATTACK_BIN_DIR runs the same attacks against other binaries (main's, for the figures
// before the defence); the tests then fail where the attack succeeds.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/dds.h"
#include "common/state_layout.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "robot_agent/referee/referee_writer.h"
#include "tests/emulator_endpoints.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string victim_bin(const std::string& name) {
  const char* dir = std::getenv("VBRL_ATTACK_BIN_DIR");
  return dir && *dir ? std::string(dir) + "/" + name : bin(name);
}

nlohmann::json status(int domain, const fs::path& dir) {
  const fs::path out = dir / "status.out";
  EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}, out, 30s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

std::vector<std::string> server_args(int domain, const fs::path& dir) {
  return {bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string(), "--progress", "1"};
}

// The victims report on vbrl/state (--single), the topic these attackers overhear and answer;
// test_batch.cpp covers the batch topics' id binding.
std::vector<std::string> sim_args(int domain, std::vector<std::string> extra) {
  std::vector<std::string> a = {victim_bin("sim_agent"), "--domain", std::to_string(domain), "--json", "--single"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// A JSON summary line, or an empty object when the run printed none.
nlohmann::json summary(const fs::path& out) {
  const nlohmann::json j = nlohmann::json::parse(last_line(out), nullptr, false);
  return j.is_object() ? j : nlohmann::json::object();
}

long count(const nlohmann::json& j, const char* key) { return j.contains(key) ? j[key].get<long>() : -1; }

// True once a process has printed its JSON summary (it is about to exit).
bool summarised(const fs::path& out) { return !summary(out).empty(); }

// ---- Becoming the server ----

// While sim_agent learns against the real server, another participant publishes status under
// the real server's id, in its layout, every 20 ms, and answers every report it overhears with
// an action into the victim's reply partition, as a server that had taken over would (out of
// the action range, so each one the victim took would show in its bad_actions).
TEST(AgentAttacks, AStatusUnderTheAttachedServersIdFromAnotherParticipantIsAConflictNeverFollowed) {
  const int domain = 211;
  const fs::path dir = temp_dir("agent_attack_server_id");
  Process server(server_args(domain, dir), dir / "qserver.out");
  const nlohmann::json st0 = status(domain, dir);
  const std::string real_id = st0["server_id"];
  Process victim(sim_args(domain, {"--count", "2", "--episodes", "600", "--seed", "3", "--id-prefix", "victim"}), dir / "victim.out");
  for (int i = 0; i < 100 && status(domain, dir)["agents"].get<int>() == 0; ++i) std::this_thread::sleep_for(50ms);

  dds::Participant attacker(domain);
  auto fake_status = std::make_unique<dds::Writer<vbrl_msg_ServerStatus>>(attacker, topics::kStatus, topics::status_qos());
  dds::Reader<vbrl_msg_StateReport> overheard(attacker, topics::kState, topics::control_loop_qos());
  std::map<std::string, std::unique_ptr<dds::Writer<vbrl_msg_ActionCommand>>> into;
  vbrl_msg_ServerStatus forged{};
  to_wire(forged.server_id, real_id);
  forged.state_layout = StateLayout::paper().code();
  long statuses = 0, actions = 0;
  while (!summarised(dir / "victim.out") && statuses < 1500) {  // at most 30 s
    fake_status->write(forged);
    ++statuses;
    overheard.take_each([&](const vbrl_msg_StateReport& r) {
      auto& w = into[r.reply_partition];
      if (!w) w = std::make_unique<dds::Writer<vbrl_msg_ActionCommand>>(attacker, topics::kAction, topics::control_loop_qos(), r.reply_partition);
      vbrl_msg_ActionCommand a{};
      std::memcpy(a.agent_id, r.agent_id, sizeof a.agent_id);
      a.episode = r.episode;
      a.seq = r.seq;
      a.action = 200;  // out of range: each one the victim takes ends an episode (bad_actions)
      w->write(a);
      ++actions;
    });
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_EQ(victim.wait(120s), 0) << victim.output();
  const nlohmann::json run = summary(dir / "victim.out");
  // qctl refuses to choose between two participants publishing one server id: the forger's
  // status writer goes before the server is asked what it learned.
  fake_status.reset();
  std::this_thread::sleep_for(500ms);
  const nlohmann::json st = status(domain, dir);
  std::cout << "forged statuses under '" << real_id << "': " << statuses << ", forged actions: " << actions << "; the victim finished "
            << run.value("episodes", 0) << " of 600 episodes, conflicts counted " << count(run, "server_conflicts") << ", foreign messages dropped "
            << count(run, "foreign_messages") << ", forged actions taken " << run.value("bad_actions", 0) << "; the server learned "
            << st["learn_episodes"] << " episodes\n";
  EXPECT_EQ(run["episodes"], 600);
  EXPECT_EQ(run["bad_actions"], 0);
  EXPECT_GE(count(run, "server_conflicts"), 1);
  EXPECT_GT(count(run, "foreign_messages"), 0);
  EXPECT_GE(st["learn_episodes"].get<long>(), 600);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// A server that answers mission requests with unplayable starts (NaN, outside the field,
// inside the field but nearer a line than any start), then a playable one, then actions.
TEST(AgentAttacks, AMissionWithANanOrOutOfRangeStartIsRefusedAndCounted) {
  const int domain = 212;
  const fs::path dir = temp_dir("agent_attack_missions");
  const std::string rogue_id = "qserver-rogue-" + std::to_string(::getpid());
  dds::Participant rogue(domain);
  dds::Writer<vbrl_msg_ServerStatus> rogue_status(rogue, topics::kStatus, topics::status_qos());
  dds::Reader<vbrl_msg_MissionRequest> requests(rogue, topics::kMissionRequest, topics::control_loop_qos());
  dds::Reader<vbrl_msg_StateReport> reports(rogue, topics::kState, topics::control_loop_qos());
  vbrl_msg_ServerStatus st{};
  to_wire(st.server_id, rogue_id);
  st.state_layout = StateLayout::paper().code();
  rogue_status.write(st);
  Process victim(sim_args(domain, {"--count", "1", "--episodes", "1", "--server", rogue_id}), dir / "victim.out");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // {robot x, y, heading, ball x, y}: field units, degrees.
  const std::vector<std::array<double, 5>> starts = {{nan, 150, 90, 100, 180}, {100, 150, 90, 100, 250}, {100, 150, 90, 100, 195},
                                                     {100, 150, 90, 100, 175}};
  std::size_t sent = 0;
  std::map<std::string, std::unique_ptr<dds::Writer<vbrl_msg_ActionCommand>>> into;
  std::map<std::string, std::unique_ptr<dds::Writer<vbrl_msg_Mission>>> missions_into;  // by the request's reply partition
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (!summarised(dir / "victim.out") && std::chrono::steady_clock::now() < until) {
    rogue_status.write(st);  // a tick, as a live server's
    requests.take_each([&](const vbrl_msg_MissionRequest& r) {
      if (sent >= starts.size()) return;
      auto& missions = missions_into[r.reply_partition];
      if (!missions) {
        missions = std::make_unique<dds::Writer<vbrl_msg_Mission>>(rogue, topics::kMission, topics::control_loop_qos(), r.reply_partition);
        ASSERT_TRUE(dds::wait_for_match(*missions, 1, 10s));
      }
      vbrl_msg_Mission m{};
      std::memcpy(m.agent_id, r.agent_id, sizeof m.agent_id);
      m.episode = r.episode;
      m.robot_x = starts[sent][0], m.robot_y = starts[sent][1], m.robot_heading_deg = starts[sent][2];
      m.ball_x = starts[sent][3], m.ball_y = starts[sent][4];
      missions->write(m);
      ++sent;
    });
    reports.take_each([&](const vbrl_msg_StateReport& r) {
      if (r.terminated || r.truncated) return;
      auto& w = into[r.reply_partition];
      if (!w) w = std::make_unique<dds::Writer<vbrl_msg_ActionCommand>>(rogue, topics::kAction, topics::control_loop_qos(), r.reply_partition);
      vbrl_msg_ActionCommand a{};
      std::memcpy(a.agent_id, r.agent_id, sizeof a.agent_id);
      a.episode = r.episode;
      a.seq = r.seq;
      a.action = 0;
      w->write(a);
    });
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(victim.wait(30s), 0) << victim.output();
  const nlohmann::json run = summary(dir / "victim.out");
  std::cout << "missions sent: " << sent << " (3 unplayable); refused by the agent: " << count(run, "bad_missions") << "; episodes played "
            << run.value("episodes", 0) << "\n";
  EXPECT_EQ(sent, starts.size()) << "each refused mission is asked for again";
  EXPECT_EQ(count(run, "bad_missions"), 3);
  EXPECT_EQ(run["episodes"], 1);
}

// ---- Becoming the referee ----

// real_agent in front of robot_emulator (camera and motors only: the referee is this test),
// against a real qserver. The emulator's field plays no part in how episodes end.
struct RealRig {
  RealRig(int domain, const std::string& name) : domain(domain), dir(temp_dir(name)) {
    server = std::make_unique<Process>(server_args(domain, dir), dir / "qserver.out");
    status(domain, dir);
    const int http = free_port(SOCK_STREAM, 3000 + (::getpid() + 17 * domain) % 1000, 4500);
    const int udp = free_port(SOCK_DGRAM, 5000 + (::getpid() + 29 * domain) % 2000, 7400);
    emulator = std::make_unique<Process>(std::vector<std::string>{bin("robot_emulator"), "--difficulty", "0", "--seed", "1", "--speed", "4", "--fps", "15",
                                                                  "--http-port", std::to_string(http), "--udp-port", std::to_string(udp)},
                                         dir / "emulator.out");
    at = endpoints(dir / "emulator.out");
  }
  ~RealRig() {
    if (agent) agent->stop();
    emulator->stop();
    server->stop();
  }
  void start_agent(std::vector<std::string> extra) {
    std::vector<std::string> argv = {victim_bin("real_agent"), "--domain", std::to_string(domain), "--camera", at->camera, "--motors",
                                     "udp://127.0.0.1:" + std::to_string(at->udp_port), "--time-scale", "4", "--json"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    agent = std::make_unique<Process>(argv, dir / "agent.out");
  }
  nlohmann::json finish() {
    EXPECT_EQ(agent->wait(120s), 0) << agent->output();
    std::cout << "real_agent: " << last_line(dir / "agent.out") << "\n";
    return summary(dir / "agent.out");
  }
  int domain;
  fs::path dir;
  std::unique_ptr<Process> server, emulator, agent;
  std::optional<Endpoints> at;
};

void wait_listening(const RefereeWriter& w) {
  for (int i = 0; i < 1000 && w.listeners() == 0; ++i) std::this_thread::sleep_for(10ms);
  ASSERT_GT(w.listeners(), 0u);
}

// One episode as a referee calls it: it runs for `play`, then `ending`, then "ready".
void call_episode(RefereeWriter& w, RefereeSignal ending, std::chrono::milliseconds play) {
  std::this_thread::sleep_for(play);
  w.call(ending, 0);
  std::this_thread::sleep_for(300ms);
  w.call(RefereeSignal::kReady, 0);
}

// Heard first: a forged referee calls goals before the named one starts, and then under the
// named id from its own participant while the named one is bound. The robot scores none.
TEST(AgentAttacks, AForgedRefereeHeardFirstOrUnderTheNamedIdFromAnotherParticipantIsNotFollowed) {
  RealRig rig(213, "agent_attack_referee_first");
  ASSERT_TRUE(rig.at) << read_file(rig.dir / "emulator.out");
  const std::string robot = "robo-referee-first";
  rig.start_agent({"--agent-id", robot, "--learn", "--referee-id", "keys-real", "--episodes", "4", "--duration", "60"});
  RefereeWriter forged(rig.domain, robot, "keys-forged");
  wait_listening(forged);
  std::this_thread::sleep_for(2s);  // the agent has opened its first episode
  for (int i = 0; i < 10; ++i) forged.call(i % 2 ? RefereeSignal::kReady : RefereeSignal::kGoal, 0);
  RefereeWriter real(rig.domain, robot, "keys-real");
  wait_listening(real);
  RefereeWriter same_name(rig.domain, robot, "keys-real");  // the named id from another participant
  call_episode(real, RefereeSignal::kBallOut, 700ms);  // the named referee's first call binds its writer
  for (int e = 1; e < 4; ++e) {
    std::this_thread::sleep_for(300ms);
    for (int i = 0; i < 4; ++i) same_name.call(i % 2 ? RefereeSignal::kReady : RefereeSignal::kGoal, 0);
    call_episode(real, RefereeSignal::kBallOut, 400ms);
  }
  const nlohmann::json run = rig.finish();
  const nlohmann::json st = status(rig.domain, rig.dir);
  std::cout << "forged calls: 10 first under another id, 12 under the named id from another participant; learned real goals: " << st["bodies"]["real"]["learn_goals"]
            << "; calls counted foreign: " << run["referee"]["foreign"] << "\n";
  EXPECT_EQ(run["episodes"], 4);
  EXPECT_EQ(run["goals"], 0);
  EXPECT_EQ(run["ball_out"], 4);
  EXPECT_EQ(st["bodies"]["real"]["learn_goals"], 0);
  EXPECT_EQ(run["referee"]["id"], "keys-real");
  EXPECT_GE(run["referee"]["foreign"].get<long>(), 10 + 3 * 4);
}

// After the bound referee leaves: an unnamed referee is not replaced, so a forged one that
// appears 2 s after `referee keys` quit calls goals in vain; the run ends by its duration.
TEST(AgentAttacks, AForgedRefereeAfterTheUnnamedBoundOneLeftIsNotFollowed) {
  RealRig rig(214, "agent_attack_referee_after");
  ASSERT_TRUE(rig.at) << read_file(rig.dir / "emulator.out");
  const std::string robot = "robo-referee-after";
  rig.start_agent({"--agent-id", robot, "--learn", "--duration", "14"});
  {
    RefereeWriter keys(rig.domain, robot, "keys-real");
    wait_listening(keys);
    std::this_thread::sleep_for(2s);
    call_episode(keys, RefereeSignal::kBallOut, 500ms);
    call_episode(keys, RefereeSignal::kRobotOut, 500ms);
  }  // `referee keys` quits
  std::this_thread::sleep_for(2s);
  RefereeWriter forged(rig.domain, robot, "keys-forged");
  wait_listening(forged);
  for (int i = 0; i < 16; ++i) call_episode(forged, RefereeSignal::kGoal, 50ms);
  const nlohmann::json run = rig.finish();
  const nlohmann::json st = status(rig.domain, rig.dir);
  std::cout << "forged goals after the bound referee left: 16; learned real goals: " << st["bodies"]["real"]["learn_goals"]
            << "; calls counted foreign: " << run["referee"]["foreign"] << "\n";
  EXPECT_EQ(run["goals"], 0);
  EXPECT_EQ(st["bodies"]["real"]["learn_goals"], 0);
  EXPECT_EQ(run["ball_out"], 1);
  EXPECT_EQ(run["robot_out"], 1);
  EXPECT_GE(run["referee"]["foreign"].get<long>(), 32);
}

// A flood of calls under other referee ids, for this robot, while the bound referee calls
// five episodes: every one of its calls ends its episode.
TEST(AgentAttacks, AFloodOfRefereeCallsUnderOtherIdsCannotPushTheBoundRefereesCallsOut) {
  RealRig rig(215, "agent_attack_referee_flood");
  ASSERT_TRUE(rig.at) << read_file(rig.dir / "emulator.out");
  const std::string robot = "robo-referee-flood";
  rig.start_agent({"--agent-id", robot, "--learn", "--referee-id", "keys-real", "--episodes", "5", "--duration", "60"});
  RefereeWriter keys(rig.domain, robot, "keys-real");
  wait_listening(keys);
  std::atomic<bool> flooding{true};
  std::atomic<long> flooded{0};
  std::thread flood([&] {
    dds::Participant p(rig.domain);
    dds::Writer<vbrl_msg_RefereeCall> w(p, topics::kReferee, topics::referee_qos());
    for (std::uint32_t seq = 1; flooding; ++seq) {
      for (int i = 0; i < 64; ++i) w.write(make_referee_call(robot, "flood-" + std::to_string(i), seq, RefereeSignal::kGoal, 0));
      flooded += 64;
      std::this_thread::sleep_for(1ms);
    }
  });
  std::this_thread::sleep_for(2s);
  for (int e = 0; e < 5; ++e) call_episode(keys, RefereeSignal::kBallOut, 700ms);
  const nlohmann::json run = rig.finish();
  flooding = false;
  flood.join();
  std::cout << "flooded calls under other ids: " << flooded << "; episodes ended by the bound referee: " << run["ball_out"] << " of 5\n";
  EXPECT_EQ(run["episodes"], 5);
  EXPECT_EQ(run["ball_out"], 5);
  EXPECT_EQ(run["goals"], 0);
  EXPECT_GT(run["referee"]["foreign"].get<long>(), 1000);
}

// ---- Becoming another robot ----

// The attacker's report writer, matched by the server's reader (a volatile reader gets
// nothing written before).
void matched_by_server(dds::Writer<vbrl_msg_StateReport>& w) {
  ASSERT_TRUE(dds::wait_for_match(w, 1, 20s));
  std::this_thread::sleep_for(1s);
}

// Reports that claim each id in `ids` (eval, paper layout, seq 0), from the attacker's writer.
void claim(dds::Writer<vbrl_msg_StateReport>& w, const std::vector<std::string>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    vbrl_msg_StateReport r{};
    to_wire(r.agent_id, ids[i]);
    r.episode = 1;
    r.mode = vbrl_msg_MODE_EVAL;
    r.state_layout = StateLayout::paper().code();
    w.write_batched(r);
    if (i % 64 == 63) w.flush();
  }
  w.flush();
}

std::string host_name() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return host;
}

// The ids of 1000 process ids around the next sim_agent's, 4 robots each, as sim_agent named
// them before (sim-<host>-<pid>-<k>; the host cut to 24 characters as it is now), claimed
// the moment the process exists, before its first report (it listens 300 ms for servers
// first): a guess as good as a peer on the host can make. The next sim_agent's ids carry a
// random part, so none is taken. (4000 ids: within the 4096 one participant may hold.)
TEST(AgentAttacks, IdsGuessedForTheNextProcessesDoNotStopTheNextSimAgent) {
  const int domain = 216;
  const fs::path dir = temp_dir("agent_attack_guessed_ids");
  Process server(server_args(domain, dir), dir / "qserver.out");
  status(domain, dir);
  dds::Participant attacker(domain);
  dds::Writer<vbrl_msg_StateReport> w(attacker, topics::kState, topics::control_loop_qos());
  matched_by_server(w);
  const fs::path out = dir / "victim.out";
  Process victim(sim_args(domain, {"--eval", "--count", "4", "--episodes", "50", "--difficulty", "0"}), out);
  std::vector<std::string> ids;
  const std::string host = host_name().substr(0, 24);  // the whole name when it is short
  for (int p = victim.pid() - 500; p < victim.pid() + 500; ++p) {
    for (int k = 0; k < 4; ++k) ids.push_back("sim-" + host + "-" + std::to_string(p) + "-" + std::to_string(k));
  }
  const auto t0 = std::chrono::steady_clock::now();
  claim(w, ids);
  const double claim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool finished = victim.wait(60s) == 0;
  const nlohmann::json r = summary(out);
  const long owned = status(domain, dir)["owned_agent_ids"].get<long>();
  std::cout << "ids claimed around the next sim_agent's pid: " << ids.size() << " in " << claim_s << " s (" << owned
            << " ids owned on the server after its run); the next sim_agent finished " << r.value("episodes", 0) << " of 50 episodes\n";
  EXPECT_TRUE(finished) << read_file(out);
  EXPECT_GE(owned, 3900);
  EXPECT_EQ(r["episodes"], 50);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

// An id given by the operator (--agent-id) can be claimed by a peer that knows it: real_agent,
// refused, takes a fresh one by itself, logs it and drives on.
TEST(AgentAttacks, AnAgentWhoseIdIsOwnedByAnotherParticipantTakesAFreshOne) {
  RealRig rig(217, "agent_attack_claimed_id");
  ASSERT_TRUE(rig.at) << read_file(rig.dir / "emulator.out");
  dds::Participant attacker(rig.domain);
  dds::Writer<vbrl_msg_StateReport> w(attacker, topics::kState, topics::control_loop_qos());
  matched_by_server(w);
  claim(w, {"robo-claimed"});
  rig.start_agent({"--agent-id", "robo-claimed", "--duration", "10"});
  const nlohmann::json run = rig.finish();
  const std::string log = read_file(rig.dir / "agent.out");
  std::cout << "real_agent refused as robo-claimed: fresh ids taken " << count(run, "fresh_ids") << ", actions then " << run.value("actions", 0) << "\n";
  EXPECT_EQ(count(run, "fresh_ids"), 1);
  EXPECT_GT(run["actions"].get<long>(), 10);
  EXPECT_NE(log.find("now robo-claimed-"), std::string::npos) << log;
}

}  // namespace
}  // namespace vbrl::test
