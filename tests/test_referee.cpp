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
#include <regex>
#include <thread>

#include "common/dds.h"
#include "common/topics.h"
#include "robot_agent/referee/overhead_referee.h"
#include "robot_agent/referee/referee_writer.h"
#include "robot_agent/referee/referee_call.h"
#include "robot_agent/referee/referee_listener.h"
#include "tests/emulator_endpoints.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kListenerDomain = 132;
constexpr int kMixedDomain = 119;
constexpr int kOverheadDomain = 135;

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
  const std::string robo = "robo-" + std::to_string(::getpid());  // apart from any other run on the domain
  dds::Participant agent(kListenerDomain);
  RefereeListener listener(agent, {robo, ""});
  auto first = std::make_unique<RefereeWriter>(kListenerDomain, robo, "field-1");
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
  vbrl_msg_RefereeCall bad = make_referee_call(robo, "field-1", 50, RefereeSignal::kGoal, 0);
  bad.call = 200;
  raw.write(bad);
  bad = make_referee_call(robo, "field-1", 51, RefereeSignal::kGoal, 0);
  bad.field_time_s = std::numeric_limits<double>::infinity();
  raw.write(bad);
  raw.write(make_referee_call(robo, "field-1", 52, RefereeSignal::kGoal, 0));  // the bound id from another writer
  raw.write(make_referee_call(robo, "field-2", 1, RefereeSignal::kGoal, 0));   // a second referee while the first is there
  first->call(RefereeSignal::kBallOut, 3.0);
  EXPECT_EQ(hear(listener, 2), std::vector{RefereeSignal::kBallOut});
  const RefereeListener::Counts c = listener.counts();
  EXPECT_GE(c.other_robot, 1u);  // and any other run's on the domain
  EXPECT_GE(c.bad, 2u);  // (a bad sample is counted before its robot is looked at)
  EXPECT_EQ(c.foreign, 2u);
  EXPECT_EQ(c.taken, 3u);

  // The bound referee quits: it was not named, so no other takes its place.
  first.reset();
  RefereeWriter second(kListenerDomain, robo, "field-2");
  matched(second);
  for (int i = 0; i < 20; ++i) second.call(RefereeSignal::kGoal, 0);
  EXPECT_TRUE(hear(listener, 1).empty()) << "a referee heard after the unnamed bound one left is followed";
  EXPECT_EQ(listener.referee(), "field-1");
  EXPECT_GE(listener.counts().foreign, 20u);
}

TEST(RefereeListener, ANamedRefereeThatComesBackUnderANewWriterIsHeardAgain) {
  const std::string robo = "robo-back-" + std::to_string(::getpid());
  dds::Participant agent(kListenerDomain);
  RefereeListener listener(agent, {robo, "keys-back"});
  auto first = std::make_unique<RefereeWriter>(kListenerDomain, robo, "keys-back");
  matched(*first);
  first->call(RefereeSignal::kGoal, 0);
  EXPECT_EQ(hear(listener, 1), std::vector{RefereeSignal::kGoal});
  first.reset();
  RefereeWriter again(kListenerDomain, robo, "keys-back");  // the same program restarted: numbering from 1 again
  matched(again);
  std::vector<RefereeSignal> got;
  for (int i = 0; i < 100 && got.empty(); ++i) {  // until the first's writer is seen gone
    again.call(RefereeSignal::kReady, 0);
    got = hear(listener, 1);
  }
  ASSERT_FALSE(got.empty()) << "the named referee was not heard again";
  EXPECT_EQ(got.front(), RefereeSignal::kReady);
  EXPECT_EQ(listener.counts().rebound, 1u);
}

TEST(RefereeListener, APinnedRefereeIdIsTheOnlyOneHeardAndAFloodIsBounded) {
  const std::string pinned = "robo-pinned-" + std::to_string(::getpid());
  dds::Participant agent(kListenerDomain);
  RefereeListener listener(agent, {pinned, "keys-7"});
  RefereeWriter impostor(kListenerDomain, pinned, "keys-8");
  RefereeWriter keys(kListenerDomain, pinned, "keys-7");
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

ImageFeatures at(std::optional<cv::Point2d> ball, std::optional<cv::Point2d> robot) {
  ImageFeatures f;
  if (ball) f.ball = {true, 40, ball->x, ball->y};
  if (robot) f.goal = {true, 300, robot->x, robot->y};
  return f;
}

TEST(OverheadReferee, CallsConfirmedEndingsAndReadyWhenBothArePlacedAndStill) {
  OverheadRefereeConfig c;
  c.field_px = {40, 40, 400, 400};
  c.goal_px = {190, 10, 100, 30};
  OverheadReferee r(c);
  const cv::Point2d mid{240, 240}, robot{240, 300};
  EXPECT_EQ(r.see(at(mid, robot), 0.0), std::nullopt);
  EXPECT_EQ(r.see(at(cv::Point2d{240, 20}, robot), 0.1), std::nullopt) << "one frame in the mouth is not yet a goal";
  EXPECT_EQ(r.see(at(mid, robot), 0.2), std::nullopt);
  EXPECT_EQ(r.see(at(cv::Point2d{240, 20}, robot), 0.3), std::nullopt);
  EXPECT_EQ(r.see(at(cv::Point2d{240, 20}, robot), 0.4), RefereeSignal::kGoal);
  EXPECT_FALSE(r.in_episode());
  EXPECT_EQ(r.see(at(cv::Point2d{240, 20}, robot), 0.5), std::nullopt) << "the ball still in the goal is not placed";
  for (double t = 0.6; t < 1.05; t += 0.1) EXPECT_EQ(r.see(at(mid, cv::Point2d{240 + 20 * t, 300}), t), std::nullopt) << "the robot moves";
  std::optional<RefereeSignal> call;
  double t = 1.1;
  for (; t < 2.0 && !call; t += 0.1) call = r.see(at(mid, robot), t);
  EXPECT_EQ(call, RefereeSignal::kReady);
  EXPECT_GE(t, 1.1 + c.ready_s);
  EXPECT_EQ(r.see(at(std::nullopt, cv::Point2d{10, 300}), 3.0), std::nullopt);
  EXPECT_EQ(r.see(at(std::nullopt, cv::Point2d{10, 300}), 3.1), RefereeSignal::kRobotOut) << "a ball not seen calls nothing, a robot out does";
}

// The emulator's overhead camera through `referee camera`, against the emulator's own calls
// (the truth: the simulator's end rules). The test drives the robot forward while the camera
// referee has an episode under way and stops it until its "ready", as real_agent does.
TEST(OverheadReferee, TheCameraRefereeCallsTheEmulatorsEpisodes) {
  const fs::path dir = temp_dir("referee-camera");
  const std::string domain = std::to_string(kOverheadDomain);
  const int http = free_port(SOCK_STREAM, 3000 + (::getpid() + 900) % 1000, 4500);
  const int udp = free_port(SOCK_DGRAM, 5000 + (::getpid() + 1800) % 2000, 7400);
  ASSERT_NE(http * udp, 0);
  dds::Participant p(kOverheadDomain);
  RefereeListener truth(p, {"truth", ""}), seen(p, {"seen", ""});
  Process emulator({bin("robot_emulator"), "--overhead", "--referee", "--domain", domain, "--referee-robot", "truth", "--speed", "1",
                    "--difficulty", "0.5", "--seed", "4", "--time-limit", "30", "--http-port", std::to_string(http), "--udp-port",
                    std::to_string(udp)},
                   dir / "emulator.out");
  ASSERT_TRUE(endpoints(dir / "emulator.out"));
  std::smatch m;
  const std::string announced = read_file(dir / "emulator.out");
  ASSERT_TRUE(std::regex_search(announced, m, std::regex(R"(overhead (\S+) field (\S+) goal (\S+))"))) << announced;
  Process referee({bin("referee"), "--domain", domain, "--robot", "seen", "camera", "--camera", m[1], "--field", m[2], "--goal", m[3],
                   "--trace", (dir / "referee.csv").string()},
                  dir / "referee.out");
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(static_cast<uint16_t>(udp));
  struct Ending {
    RefereeSignal call;
    double t_s;
  };
  std::vector<Ending> truths, calls;
  bool driving = true;
  const auto began = std::chrono::steady_clock::now();
  const auto now_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(); };
  while (now_s() < 90 && truths.size() < 8) {
    while (const auto c = seen.next()) {
      driving = *c == RefereeSignal::kReady;
      if (!driving) calls.push_back({*c, now_s()});
    }
    while (const auto c = truth.next()) {
      if (*c != RefereeSignal::kReady && *c != RefereeSignal::kTimeUp) truths.push_back({*c, now_s()});
    }
    const std::string line = driving ? "M F F\n" : "M S S\n";
    ::sendto(fd, line.data(), line.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    std::this_thread::sleep_for(30ms);
  }
  ::close(fd);
  int matched = 0;
  for (const Ending& t : truths) {
    for (const Ending& c : calls) matched += c.call == t.call && std::abs(c.t_s - t.t_s) < 1.0;
  }
  std::cout << "the emulator ended " << truths.size() << " episodes (goal, ball or robot out); the camera referee called " << calls.size()
            << ", " << matched << " of them the same within 1 s\n";
  EXPECT_GE(truths.size(), 5u);
  EXPECT_GE(matched, int(0.8 * double(truths.size())));
  EXPECT_LE(calls.size(), truths.size() + 1);
  EXPECT_EQ(referee.stop(), 0) << referee.output();
  EXPECT_EQ(emulator.stop(), 0) << emulator.output();
}

// real_agent through the emulator: its JSON summary; `extra` adds to the command line.
nlohmann::json drive(const fs::path& dir, const std::string& name, const Endpoints& at, std::vector<std::string> extra) {
  std::vector<std::string> argv = {bin("real_agent"), "--domain", std::to_string(kMixedDomain), "--camera", at.camera,
                                   "--motors", "udp://127.0.0.1:" + std::to_string(at.udp_port), "--agent-id", "robo-mixed", "--time-scale", "6", "--json"};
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
