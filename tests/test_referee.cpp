// test_referee.cpp: the referee topic (vbrl/referee) from both ends, and a real robot that
// learns by it. The calls' checks; real_agent's listener on DDS domain 132, fed by this test's
// own writers: in order, only its robot's, one referee at a time (another is counted and
// ignored until the first has gone), repeats and malformed calls counted and dropped. Then
// the mixed run on domain 119: qserver, sim_agent learning, and real_agent --learn through
// robot_emulator's camera, motors and referee, on one table: the server counts real and
// simulated robots apart, and real_agent's greedy success through the emulator rises from
// the empty table's.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "common/dds.h"
#include "common/topics.h"
#include "robot_agent/referee/referee_writer.h"
#include "robot_agent/referee_call.h"
#include "robot_agent/referee_listener.h"
#include "tests/emulator_endpoints.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kListenerDomain = 132;
constexpr int kMixedDomain = 119;

TEST(RefereeCall, CallsAreCheckedFieldByField) {
  const vbrl_msg_RefereeCall good = make_referee_call("robo", "keys-1", 1, RefereeSignal::kGoal, 3.5);
  EXPECT_FALSE(referee_call_problem(good));
  vbrl_msg_RefereeCall c = good;
  c.call = 0;
  EXPECT_EQ(referee_call_problem(c), "unknown call 0");
  c.call = 6;
  EXPECT_EQ(referee_call_problem(c), "unknown call 6");
  c = good;
  c.call_seq = 0;
  EXPECT_TRUE(referee_call_problem(c));
  c = good;
  c.field_time_s = std::nan("");
  EXPECT_TRUE(referee_call_problem(c));
  c = good;
  c.robot[1] = '\n';
  EXPECT_EQ(referee_call_problem(c), "bad robot name");
  c = good;
  std::fill(std::begin(c.referee_id), std::end(c.referee_id), 'x');  // no terminating NUL
  EXPECT_EQ(referee_call_problem(c), "bad referee id");
  EXPECT_THROW(make_referee_call("", "keys", 1, RefereeSignal::kReady, 0), std::invalid_argument);
  EXPECT_THROW(make_referee_call("robo", "two words", 1, RefereeSignal::kReady, 0), std::invalid_argument);
  EXPECT_THROW(make_referee_call(std::string(64, 'r'), "keys", 1, RefereeSignal::kReady, 0), std::invalid_argument);
  EXPECT_EQ(outcome_of(RefereeSignal::kTimeUp), Outcome::kTruncated);
  EXPECT_EQ(outcome_of(RefereeSignal::kReady), std::nullopt);
  EXPECT_EQ(signal_for(Outcome::kRobotOut), RefereeSignal::kRobotOut);
}

// Takes calls from the listener until `want` arrived or 5 s passed.
std::vector<RefereeSignal> hear(RefereeListener& l, std::size_t want) {
  std::vector<RefereeSignal> got;
  for (auto until = std::chrono::steady_clock::now() + 5s; got.size() < want && std::chrono::steady_clock::now() < until;) {
    if (const auto s = l.next()) got.push_back(*s);
    else std::this_thread::sleep_for(5ms);
  }
  return got;
}

// Waits until the writer matches the listener's reader.
std::uint32_t readers(const RefereeWriter& w) { return w.listeners(); }
std::uint32_t readers(const dds::Writer<vbrl_msg_RefereeCall>& w) { return w.matched(); }
template <typename W>
void matched(const W& w) {
  for (int i = 0; i < 500 && readers(w) == 0; ++i) std::this_thread::sleep_for(10ms);
  ASSERT_GT(readers(w), 0u);
}

TEST(RefereeListener, HearsOneRefereeInOrderAndCountsTheRest) {
  dds::Participant agent(kListenerDomain);
  RefereeListener listener(agent, {"robo", ""});
  auto first = std::make_unique<RefereeWriter>(kListenerDomain, "robo", "field-1");
  matched(*first);
  first->call(RefereeSignal::kGoal, 1.0);
  first->call(RefereeSignal::kReady, 2.0);
  EXPECT_EQ(hear(listener, 2), (std::vector{RefereeSignal::kGoal, RefereeSignal::kReady}));
  EXPECT_EQ(listener.referee(), "field-1");

  // Another robot's calls, and malformed or repeated samples written raw by a hostile peer.
  dds::Participant peer(kListenerDomain);
  dds::Writer<vbrl_msg_RefereeCall> raw(peer, topics::kReferee, topics::referee_qos());
  matched(raw);
  RefereeWriter other_robot(kListenerDomain, "someone-else", "field-9");
  other_robot.call(RefereeSignal::kGoal, 0);
  vbrl_msg_RefereeCall bad = make_referee_call("robo", "field-1", 50, RefereeSignal::kGoal, 0);
  bad.call = 200;
  raw.write(bad);
  bad = make_referee_call("robo", "field-1", 51, RefereeSignal::kGoal, 0);
  bad.field_time_s = std::numeric_limits<double>::infinity();
  raw.write(bad);
  raw.write(make_referee_call("robo", "field-1", 52, RefereeSignal::kGoal, 0));  // the bound id from another writer
  raw.write(make_referee_call("robo", "field-2", 1, RefereeSignal::kGoal, 0));   // a second referee while the first is there
  first->call(RefereeSignal::kBallOut, 3.0);
  EXPECT_EQ(hear(listener, 2), std::vector{RefereeSignal::kBallOut});
  const RefereeListener::Counts c = listener.counts();
  EXPECT_EQ(c.other_robot, 1u);
  EXPECT_EQ(c.bad, 2u);
  EXPECT_EQ(c.foreign, 2u);
  EXPECT_EQ(c.taken, 3u);

  // The bound referee quits: the next one heard takes its place, numbering from 1 again.
  first.reset();
  RefereeWriter second(kListenerDomain, "robo", "field-2");
  matched(second);
  std::vector<RefereeSignal> got;
  for (int i = 0; i < 100 && got.empty(); ++i) {  // until the first's writer is seen gone
    second.call(RefereeSignal::kReady, 0);
    got = hear(listener, 1);
  }
  ASSERT_FALSE(got.empty()) << "the second referee was never heard";
  EXPECT_EQ(got.front(), RefereeSignal::kReady);
  EXPECT_EQ(listener.referee(), "field-2");
  second.call(RefereeSignal::kRobotOut, 0);
  EXPECT_EQ(hear(listener, 1), std::vector{RefereeSignal::kRobotOut});
}

TEST(RefereeListener, APinnedRefereeIdIsTheOnlyOneHeardAndAFloodIsBounded) {
  dds::Participant agent(kListenerDomain);
  RefereeListener listener(agent, {"robo-pinned", "keys-7"});
  RefereeWriter impostor(kListenerDomain, "robo-pinned", "keys-8");
  RefereeWriter keys(kListenerDomain, "robo-pinned", "keys-7");
  matched(keys);
  matched(impostor);
  impostor.call(RefereeSignal::kGoal, 0);
  EXPECT_TRUE(hear(listener, 1).empty());
  EXPECT_EQ(listener.counts().foreign, 1u);
  // 40 calls while the agent takes none: the reader keeps the newest 8 of the robot's
  // (topics::referee_qos), so what waits is bounded, and the last call is among them.
  for (int i = 1; i <= 40; ++i) keys.call(i % 2 ? RefereeSignal::kGoal : RefereeSignal::kReady, 0);
  std::this_thread::sleep_for(500ms);
  std::vector<RefereeSignal> heard;
  while (const auto s = listener.next()) heard.push_back(*s);
  ASSERT_FALSE(heard.empty());
  EXPECT_LE(heard.size(), RefereeListener::kMaxPending);
  EXPECT_EQ(heard.back(), RefereeSignal::kReady);  // call 40
}

// real_agent through the emulator: its JSON summary; `extra` adds to the command line.
nlohmann::json drive(const fs::path& dir, const std::string& name, const Endpoints& at, std::vector<std::string> extra) {
  std::vector<std::string> argv = {bin("real_agent"), "--domain", std::to_string(kMixedDomain), "--camera", at.camera,
                                   "--motors", "udp://127.0.0.1:" + std::to_string(at.udp_port), "--agent-id", "robo-mixed", "--json"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const fs::path out = dir / (name + ".out");
  EXPECT_EQ(run(argv, out, 240s), 0) << read_file(out);
  std::cout << name << ": " << last_line(out) << "\n";
  return last_json_line(out);
}

double success(const nlohmann::json& s) { return s["goals"].get<double>() / std::max(1.0, s["episodes"].get<double>()); }

TEST(MixedLearning, ARealRobotLearnsThroughTheEmulatorBesideSimulatedOnesOnOneTable) {
  const fs::path dir = temp_dir("referee-mixed");
  const std::string domain = std::to_string(kMixedDomain);
  Process server({bin("qserver"), "--domain", domain, "--store", (dir / "vbrl.sqlite").string(), "--preset", "beyond"}, dir / "qserver.out");
  const int http = free_port(SOCK_STREAM, 3000 + (::getpid() + 750) % 1000, 4500);
  const int udp = free_port(SOCK_DGRAM, 5000 + (::getpid() + 1500) % 2000, 7400);
  ASSERT_NE(http * udp, 0);
  // d = 0.3, 6 times real time, 15 frames/s of emulated time, 15 s episodes at most.
  Process emulator({bin("robot_emulator"), "--referee", "--domain", domain, "--referee-robot", "robo-mixed", "--difficulty", "0.3",
                    "--seed", "3", "--speed", "6", "--fps", "15", "--time-limit", "15", "--http-port", std::to_string(http),
                    "--udp-port", std::to_string(udp), "--json"},
                   dir / "emulator.out");
  const std::optional<Endpoints> at = endpoints(dir / "emulator.out");
  ASSERT_TRUE(at) << read_file(dir / "emulator.out");

  const nlohmann::json before = drive(dir, "greedy-before", *at, {"--referee", "--episodes", "10", "--duration", "120"});
  Process sims({bin("sim_agent"), "--domain", domain, "--count", "8", "--episodes", "4000", "--seed", "1", "--json"}, dir / "sim_agent.out");
  const nlohmann::json learning = drive(dir, "learning", *at, {"--learn", "--duration", "40"});
  ASSERT_EQ(sims.wait(240s), 0) << sims.output();
  const nlohmann::json after = drive(dir, "greedy-after", *at, {"--referee", "--episodes", "20", "--duration", "180"});

  const fs::path status = dir / "status.out";
  ASSERT_EQ(run({bin("qctl"), "--domain", domain, "status", "--json"}, status, 30s), 0) << read_file(status);
  const nlohmann::json bodies = last_json_line(status)["bodies"];
  std::cout << "server, by body: " << bodies.dump() << "\n";
  EXPECT_EQ(bodies["real"]["learn_episodes"], learning["episodes"]);
  EXPECT_EQ(bodies["real"]["learn_goals"], learning["goals"]);
  EXPECT_EQ(bodies["real"]["eval_episodes"].get<int>(), before["episodes"].get<int>() + after["episodes"].get<int>());
  EXPECT_EQ(bodies["sim"]["learn_episodes"], 4000);
  EXPECT_EQ(bodies["sim"]["eval_episodes"], 0);
  EXPECT_GE(learning["episodes"].get<int>(), 5);
  EXPECT_EQ(learning["referee"]["bad"], 0);
  EXPECT_EQ(before["episodes"], 10);
  EXPECT_EQ(after["episodes"], 20);
  EXPECT_GE(success(after), success(before) + 0.3) << "before " << before.dump() << "\nafter " << after.dump();
  EXPECT_EQ(emulator.stop(), 0);
  const nlohmann::json em = last_json_line(dir / "emulator.out");
  EXPECT_EQ(em["bad_lines"], 0);
  EXPECT_EQ(server.stop(), 0);
  const std::string log = read_file(dir / "qserver.out");
  EXPECT_NE(log.find("| real robots "), std::string::npos) << "the progress line never counted the real robot";
}

}  // namespace
}  // namespace vbrl::test
