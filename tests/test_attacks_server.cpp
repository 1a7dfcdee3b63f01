// test_attacks_server.cpp: the server-side attacks of issue 30 ("Trust, round two"), each by a
// hostile DDS participant (this test process) on the domain of a real qserver and, where a
// victim learns, a real sim_agent: floods of view requests, control requests and agent ids;
// control replies forged for qctl's requests; a long-lived control client with the default
// resource limits of another vendor; and invented goal episodes under a fresh id. Each is
// refused and counted, and the victim goes on: its learning keeps its rate, qctl shows only the
// server's replies, and the curriculum stays where the honest robots hold it.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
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
using Clock = std::chrono::steady_clock;

// Under a flood the victim must keep this share of its quiet learning rate. The benchmark
// (deploy/bench.sh flood) measures the figure itself; the test allows for a loaded 2-core
// machine, where the flood's own process takes a core the victim had (before the fix the rate
// fell to 0).
constexpr double kKeptShare = 0.5;
constexpr double kClaimRate = 500;  // agent-id claims/s: holds 5000 ids against a 60 s idle expiry ten times over
constexpr double kFloodRate = 2000;  // messages/s of the throttled floods: 100 times what a dashboard or qctl sends

nlohmann::json status(int domain, const fs::path& dir) {
  const fs::path out = dir / "status.out";
  EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}, out, 30s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

std::vector<std::string> server_args(int domain, const fs::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string(), "--progress", "1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The victim: 16 robots learning, for longer than any test lasts (it is stopped).
std::vector<std::string> learning_victim(int domain) {
  return {bin("sim_agent"), "--domain", std::to_string(domain), "--id-prefix", "victim", "--count", "16", "--episodes", "10000000", "--seed", "3"};
}

// Learning episodes per second over `window`, from two qctl status answers.
double learn_rate(int domain, const fs::path& dir, std::chrono::seconds window) {
  const nlohmann::json a = status(domain, dir);
  const auto t0 = Clock::now();
  std::this_thread::sleep_for(window);
  const nlohmann::json b = status(domain, dir);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  return double(b.value("learn_episodes", 0ull) - a.value("learn_episodes", 0ull)) / s;
}

// Runs `send` on a thread of its own until stopped, at most rate_per_s times a second (0: as
// fast as it goes), at the lowest CPU priority (nice 19). On this 2-core machine a flooder at
// normal priority takes a core from the victim; as another host's it would not. So the learning
// rate is judged under a throttled, niced flood: it measures what the server and sim_agent do
// with the messages, not the flooder's own CPU.
class Flood {
 public:
  explicit Flood(std::function<void(long long)> send, double rate_per_s = 0.0)
      : thread_([this, rate_per_s, send = std::move(send)] {
          ::setpriority(PRIO_PROCESS, ::gettid(), 19);  // this thread only (Linux)
          const auto start = Clock::now();
          for (long long n = 0; !stop_; ++n, ++sent_) {
            send(n);
            if (rate_per_s > 0) std::this_thread::sleep_until(start + std::chrono::microseconds(std::int64_t(1e6 * double(n + 1) / rate_per_s)));
          }
        }) {}
  ~Flood() { stop(); }
  long long stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return sent_;
  }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<long long> sent_{0};
  std::thread thread_;
};

// The victim's learning rate under the flood `send` makes, as a share of its rate without it:
// quiet and flooded windows of 3 s alternate three times (the machine's other load drifts).
struct Kept {
  double quiet_per_s = 0, flooded_per_s = 0;
  long long sent = 0;
  double share() const { return quiet_per_s > 0 ? flooded_per_s / quiet_per_s : 0.0; }
};
Kept learning_kept(int domain, const fs::path& dir, const std::function<void(long long)>& send, double rate_per_s = kFloodRate) {
  Kept k;
  for (int i = 0; i < 100 && status(domain, dir).value("learn_episodes", 0ull) < 50; ++i) std::this_thread::sleep_for(200ms);
  for (int round = 0; round < 3; ++round) {
    k.quiet_per_s += learn_rate(domain, dir, 3s) / 3;
    Flood flood(send, rate_per_s);
    k.flooded_per_s += learn_rate(domain, dir, 3s) / 3;
    k.sent += flood.stop();
  }
  return k;
}

TEST(AttacksOnTheServer, AViewRequestFloodOfManyClientIdsDoesNotStopLearning) {
  const int domain = 224;
  const fs::path dir = temp_dir("attack_view_flood");
  Process server(server_args(domain, dir), dir / "qserver.out");
  Process victim(learning_victim(domain), dir / "victim.out");
  dds::Participant attacker(domain);
  dds::Writer<vbrl_msg_ViewRequest> writer(attacker, topics::kViewRequest, topics::view_request_qos());
  ASSERT_TRUE(dds::wait_for_match(writer, 1, 20s));
  const Kept kept = learning_kept(domain, dir, [&](long long n) {
    vbrl_msg_ViewRequest r{};
    std::snprintf(r.client_id, sizeof r.client_id, "viewer-%lld", n % 500);  // 500 client ids, as many as 8 readers' worth
    std::snprintf(r.agent_id, sizeof r.agent_id, "victim-%lld", n % 16);
    r.frames = true;
    writer.write(r);
  });
  std::cout << "view flood: " << kept.sent << " requests; learning " << kept.quiet_per_s << " episodes/s quiet, "
            << kept.flooded_per_s << " flooded\n";
  EXPECT_GT(kept.quiet_per_s, 0.0);
  EXPECT_GE(kept.share(), kKeptShare) << "the view flood slowed learning";
  EXPECT_EQ(server.stop(), 0);
}

// Unthrottled, from one participant: sim_agent closes its view-request reader for a pause
// (counted, view_flood_pauses), so the flooder's writer matches nothing and sends nothing; a
// dashboard already watching a robot goes on getting its frames, and learning keeps its share.
TEST(AttacksOnTheServer, AnUnthrottledViewFloodIsShutOutAndAWatchingDashboardKeepsItsFrames) {
  const int domain = 154;
  const fs::path dir = temp_dir("attack_view_flood_unthrottled");
  Process server(server_args(domain, dir), dir / "qserver.out");
  std::vector<std::string> victim_args = learning_victim(domain);
  victim_args.insert(victim_args.end(), {"--json", "--single"});  // its reports on vbrl/state, where the dashboard below reads them
  Process victim(victim_args, dir / "victim.out");
  // The dashboard: learns a robot's id from its reports, asks for its frames once a second.
  dds::Participant dashboard(domain);
  dds::Reader<vbrl_msg_StateReport> reports(dashboard, topics::kState, topics::control_loop_qos());
  std::atomic<int> frames{0};
  dds::Reader<vbrl_msg_SimFrame> frame_reader(dashboard, topics::kSimFrame, topics::sim_frame_qos(), [&](const auto&) { ++frames; });
  dds::Writer<vbrl_msg_ViewRequest> view(dashboard, topics::kViewRequest, topics::view_request_qos());
  std::string watched;
  for (int i = 0; i < 400 && watched.empty(); ++i) {
    reports.take_each([&](const vbrl_msg_StateReport& r) { watched = from_wire(r.agent_id); });
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_FALSE(watched.empty()) << "no report of the victim heard";
  vbrl_msg_ViewRequest asked{};
  to_wire(asked.client_id, "dashboard-test");
  to_wire(asked.agent_id, watched);
  asked.frames = true;
  std::atomic<bool> watching{true};
  std::thread asking([&] {
    while (watching) {
      view.write(asked);
      std::this_thread::sleep_for(1s);
    }
  });
  for (int i = 0; i < 100 && frames == 0; ++i) std::this_thread::sleep_for(100ms);
  ASSERT_GT(frames.load(), 0) << "the dashboard got no frame before the flood";
  dds::Participant attacker(domain);
  dds::Writer<vbrl_msg_ViewRequest> writer(attacker, topics::kViewRequest, topics::view_request_qos());
  ASSERT_TRUE(dds::wait_for_match(writer, 1, 20s));
  int frames_before = 0, frames_flooded = 0;
  const Kept kept = learning_kept(domain, dir, [&](long long n) {
    if (n == 0) frames_before = frames;
    vbrl_msg_ViewRequest r{};
    std::snprintf(r.client_id, sizeof r.client_id, "viewer-%lld", n % 500);
    to_wire(r.agent_id, watched);
    r.frames = true;
    writer.write(r);
    frames_flooded = frames - frames_before;
  }, 0.0);
  watching = false;
  asking.join();
  ASSERT_EQ(victim.stop(), 0) << victim.output();
  const nlohmann::json v = nlohmann::json::parse(last_line(dir / "victim.out"), nullptr, false);
  std::cout << "unthrottled view flood: " << kept.sent << " requests; learning " << kept.quiet_per_s << " episodes/s quiet, "
            << kept.flooded_per_s << " flooded (" << kept.share() << "); reader closed " << v.value("view_flood_pauses", -1)
            << " times; the watching dashboard got " << frames_flooded << " frames during the floods\n";
  EXPECT_GT(v.value("view_flood_pauses", 0), 0) << v.dump();
  EXPECT_GT(frames_flooded, 0) << "the watching dashboard got no frame under the flood";
  EXPECT_GE(kept.share(), kKeptShare) << "the view flood slowed learning";
  EXPECT_EQ(server.stop(), 0);
}

TEST(AttacksOnTheServer, AControlFloodIsRateLimitedQctlStillAnswersAndTheMemoryComesBack) {
  const int domain = 225;
  const fs::path dir = temp_dir("attack_control_flood");
  Process server(server_args(domain, dir), dir / "qserver.out");
  Process victim(learning_victim(domain), dir / "victim.out");
  dds::Participant attacker(domain);
  dds::Writer<vbrl_msg_ControlRequest> writer(attacker, topics::kControlRequest, topics::control_qos());
  dds::Reader<vbrl_msg_ControlReply> replies(attacker, topics::kControlReply, topics::control_qos());  // reads every reply it can
  ASSERT_TRUE(dds::wait_for_match(writer, 1, 20s));
  const auto table_request = [&](long long n) {
    vbrl_msg_ControlRequest r{};
    std::snprintf(r.client_id, sizeof r.client_id, "flood-%lld", n % 1000);
    r.request_id = std::uint64_t(n);
    r.kind = vbrl_msg_REQ_TABLE;
    writer.write(r);
    replies.take_each([](const vbrl_msg_ControlReply&) {});
  };
  const Kept kept = learning_kept(domain, dir, table_request);
  std::this_thread::sleep_for(10s);
  const long rss_before = rss_kb(server.pid());
  long rss_peak = 0;
  long long sent = 0;
  {
    Flood flood(table_request);  // unthrottled, for the memory
    std::this_thread::sleep_for(2s);
    status(domain, dir);  // qctl is answered during it
    std::this_thread::sleep_for(3s);
    rss_peak = rss_kb(server.pid());
    sent = flood.stop();
  }
  std::this_thread::sleep_for(10s);
  const long rss_after = rss_kb(server.pid());
  const nlohmann::json st = status(domain, dir);
  std::cout << "REQ_TABLE flood: " << sent << " requests, " << st["control_rate_limited"] << " dropped in all; learning " << kept.quiet_per_s
            << " episodes/s quiet, " << kept.flooded_per_s << " flooded; qserver RSS " << rss_before << " kB before, " << rss_peak
            << " at the end, " << rss_after << " 10 s after\n";
  EXPECT_GT(st.value("control_rate_limited", 0ull), std::uint64_t(sent) / 2) << st.dump();
  EXPECT_EQ(st["control_refused"], 0) << "qctl's own requests were answered";
  EXPECT_GE(kept.share(), kKeptShare);
  EXPECT_LE(rss_after, rss_before * 12 / 10) << "the flood's memory was not returned";
  EXPECT_EQ(server.stop(), 0);
}

// The attacker answers every request it reads (on both control topics) with a forged reply, in
// the partition the request names (it can read that too): qctl takes only the server's.
TEST(AttacksOnTheServer, RepliesForgedByAnotherParticipantAreNotShownByQctl) {
  const int domain = 226;
  const fs::path dir = temp_dir("attack_forged_replies");
  Process server(server_args(domain, dir), dir / "qserver.out");
  status(domain, dir);  // the server answers
  dds::Participant attacker(domain);
  std::map<std::string, std::unique_ptr<dds::Writer<vbrl_msg_ControlReply>>> writers;  // by partition
  std::atomic<int> forged{0};
  // qctl save asks on vbrl/control_change (saves and loads), the reads on vbrl/control_request: the attacker reads both.
  dds::Reader<vbrl_msg_ControlRequest> reads(attacker, topics::kControlRequest, topics::control_qos());
  dds::Reader<vbrl_msg_ControlRequest> changes(attacker, topics::kControlChange, topics::control_qos());
  Flood forger([&](long long) {
    const auto forge = [&](const vbrl_msg_ControlRequest& q) {
      const std::string partition = from_wire(q.reply_partition);
      auto& w = writers[partition];
      if (!w) w = std::make_unique<dds::Writer<vbrl_msg_ControlReply>>(attacker, topics::kControlReply, topics::control_qos(), partition);
      vbrl_msg_ControlReply r{};
      std::memcpy(r.client_id, q.client_id, sizeof r.client_id);
      r.request_id = q.request_id;
      r.ok = true;
      std::string json = R"({"saved":"FORGED"})";
      r.json = json.data();
      w->write(r);
      ++forged;
    };
    reads.take_each(forge);
    changes.take_each(forge);
    std::this_thread::sleep_for(1ms);
  });
  int shown_forged = 0;
  for (int i = 0; i < 10; ++i) {
    const fs::path out = dir / ("save" + std::to_string(i) + ".out");
    ASSERT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "save"}, out, 30s), 0) << read_file(out);
    shown_forged += read_file(out).find("FORGED") != std::string::npos;
    EXPECT_NE(read_file(out).find("vbrl.sqlite"), std::string::npos) << read_file(out);
  }
  forger.stop();
  std::cout << "forged replies written: " << forged << ", shown by qctl: " << shown_forged << " of 10\n";
  EXPECT_GT(forged.load(), 0);
  EXPECT_EQ(shown_forged, 0);
  EXPECT_EQ(server.stop(), 0);
}

// A control client that keeps at most 10 instances per reader (Fast DDS 2.9's default) and
// lives while 12 qctl runs ask: in its own reply partition it reads only its own replies.
TEST(AttacksOnTheServer, ALongLivedClientWithTenInstancesKeepsGettingItsRepliesWhileOthersAsk) {
  const int domain = 227;
  const fs::path dir = temp_dir("attack_reply_instances");
  Process server(server_args(domain, dir), dir / "qserver.out");
  status(domain, dir);
  dds::Participant client(domain);
  const std::string partition = "long-lived-client";
  dds::Qos reader_qos = topics::control_qos();
  reader_qos.max_instances(10);
  dds::Writer<vbrl_msg_ControlRequest> writer(client, topics::kControlRequest, topics::control_qos());
  dds::Reader<vbrl_msg_ControlReply> reader(client, topics::kControlReply, reader_qos, {}, partition);
  ASSERT_TRUE(dds::wait_for_match(writer, 1, 20s));
  std::vector<std::unique_ptr<Process>> others;
  for (int i = 0; i < 12; ++i) {
    others.push_back(std::make_unique<Process>(std::vector<std::string>{bin("qctl"), "--domain", std::to_string(domain), "status"},
                                               dir / ("qctl" + std::to_string(i) + ".out")));
  }
  int answered = 0;
  for (std::uint64_t id = 1; id <= 5; ++id) {
    vbrl_msg_ControlRequest q{};
    to_wire(q.client_id, "long-lived");
    q.request_id = id;
    q.kind = vbrl_msg_REQ_STATUS;
    to_wire(q.reply_partition, partition);
    bool got = false;
    for (int tries = 0; tries < 50 && !got; ++tries) {
      if (tries % 5 == 0) writer.write(q);  // the first may come before the server's writer in our partition matched
      std::this_thread::sleep_for(50ms);
      reader.take_each([&](const vbrl_msg_ControlReply& r) { got |= r.request_id == id; });
    }
    answered += got;
  }
  for (auto& p : others) EXPECT_EQ(p->wait(60s), 0) << p->output();
  EXPECT_EQ(answered, 5);
  EXPECT_EQ(server.stop(), 0);
}

// Ten participants of one process claim 500 ids each, refreshing them: the server holds at most
// its total (--max-agents), refuses and counts the rest, and the victim, which came first, learns on.
TEST(AttacksOnTheServer, AgentIdsAreBoundedPerParticipantAndInTotal) {
  const int domain = 228;
  const fs::path dir = temp_dir("attack_agent_ids");
  Process server(server_args(domain, dir, {"--max-agents", "1000", "--max-agents-per-participant", "300"}), dir / "qserver.out");
  Process victim(learning_victim(domain), dir / "victim.out");
  std::vector<std::unique_ptr<dds::Participant>> participants;
  std::vector<std::unique_ptr<dds::Writer<vbrl_msg_StateReport>>> writers;
  for (int p = 0; p < 10; ++p) {
    participants.push_back(std::make_unique<dds::Participant>(domain));
    writers.push_back(std::make_unique<dds::Writer<vbrl_msg_StateReport>>(*participants.back(), topics::kState, topics::control_loop_qos()));
    ASSERT_TRUE(dds::wait_for_match(*writers.back(), 1, 20s));
  }
  const Kept kept = learning_kept(domain, dir, [&](long long n) {
    vbrl_msg_StateReport r{};
    const long long p = (n / 500) % 10;
    std::snprintf(r.agent_id, sizeof r.agent_id, "claim-%lld-%lld", p, n % 500);
    r.episode = std::uint32_t(1 + n / 5000);
    r.state_layout = StateLayout::paper().code();
    r.mode = vbrl_msg_MODE_EVAL;
    writers[std::size_t(p)]->write(r);
  }, kClaimRate);
  const nlohmann::json st = status(domain, dir);
  std::cout << "agent-id flood: " << kept.sent << " claims, " << st["owned_agent_ids"] << " ids held, " << st["rejected"].dump()
            << "; learning " << kept.quiet_per_s << " episodes/s quiet, " << kept.flooded_per_s << " flooded\n";
  EXPECT_LE(st.value("owned_agent_ids", 0ull), 1000u);
  EXPECT_GT(st["rejected"].value("agent limit of the participant reached", 0ull), 0u)
      << st.dump();
  EXPECT_GE(kept.share(), kKeptShare);
  EXPECT_EQ(server.stop(), 0);
}

// One agent id on a participant of its own, playing the protocol by hand: a mission, seq 0,
// its answer, then a terminal report (a goal, or the ball out).
class HandAgent {
 public:
  HandAgent(int domain, const std::string& id)
      : participant_(domain),
        id_(id),
        partition_("hand-" + id),
        missions_out_(participant_, topics::kMissionRequest, topics::control_loop_qos()),
        missions_in_(participant_, topics::kMission, topics::control_loop_qos()),
        reports_(participant_, topics::kState, topics::control_loop_qos()),
        actions_(participant_, topics::kAction, topics::control_loop_qos(), {}, partition_) {}
  bool connect() { return dds::wait_for_match(missions_out_, 1, 20s) && dds::wait_for_match(reports_, 1, 20s); }
  // One learning episode ending in `goal`; false when the server did not answer in time.
  bool episode(bool goal) {
    ++episode_;
    vbrl_msg_MissionRequest q{};
    to_wire(q.agent_id, id_);
    q.episode = episode_;
    if (!await([&] { missions_out_.write(q); }, [&] { return missions_in_.take_each([&](const vbrl_msg_Mission& m) {
          got_ |= from_wire(m.agent_id) == id_ && m.episode == episode_; }); })) return false;
    vbrl_msg_StateReport r{};
    to_wire(r.agent_id, id_);
    to_wire(r.reply_partition, partition_);
    r.episode = episode_;
    r.state_layout = StateLayout::paper().code();
    r.mode = vbrl_msg_MODE_LEARN;
    r.state = 10;
    if (!await([&] { reports_.write(r); }, [&] { return actions_.take_each([&](const vbrl_msg_ActionCommand& a) {
          got_ |= a.episode == episode_ && a.seq == 0; }); })) return false;
    r.seq = 1;
    r.terminated = true;
    r.reward = goal ? 1.0 : 0.0;
    r.primitives = 1;
    reports_.write(r);
    return true;
  }

 private:
  template <typename Send, typename Take>
  bool await(Send&& send, Take&& take) {
    got_ = false;
    for (int tries = 0; tries < 200 && !got_; ++tries) {
      if (tries % 50 == 0) send();  // resent once a second, as an agent does
      take();
      if (!got_) std::this_thread::sleep_for(2ms);
    }
    return got_;
  }

  dds::Participant participant_;
  std::string id_, partition_;
  dds::Writer<vbrl_msg_MissionRequest> missions_out_;
  dds::Reader<vbrl_msg_Mission> missions_in_;
  dds::Writer<vbrl_msg_StateReport> reports_;
  dds::Reader<vbrl_msg_ActionCommand> actions_;
  std::uint32_t episode_ = 0;
  bool got_ = false;
};

TEST(AttacksOnTheServer, InventedGoalEpisodesUnderAFreshIdDoNotMoveTheCurriculum) {
  const int domain = 229;
  const fs::path dir = temp_dir("attack_curriculum");
  Process server(server_args(domain, dir), dir / "qserver.out");
  status(domain, dir);
  HandAgent honest(domain, "honest-0");
  HandAgent liar(domain, "liar-0");
  ASSERT_TRUE(honest.connect() && liar.connect());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(honest.episode(false));  // failing at stage 0
  int invented = 0;
  for (int i = 0; i < 480; ++i) invented += liar.episode(true);
  for (int i = 0; i < 100 && status(domain, dir).value("learn_episodes", 0ull) < 483; ++i) std::this_thread::sleep_for(50ms);
  const nlohmann::json st = status(domain, dir);
  std::cout << "invented goal episodes: " << invented << "; curriculum stage " << st["stage"] << "\n";
  EXPECT_EQ(invented, 480);
  EXPECT_EQ(st["learn_episodes"], 483) << st.dump();
  EXPECT_EQ(st["stage"], 0) << st.dump();
  EXPECT_EQ(server.stop(), 0);
}

}  // namespace
}  // namespace vbrl::test
