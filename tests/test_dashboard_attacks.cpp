// test_dashboard_attacks.cpp: issue 30's attacks on vbrl_dashboard, each against a real
// qserver, a real sim_agent and the dashboard (DDS domain 161, page on port 4417), by an
// attacker on the same domain and the same address: each is refused and counted
// (GET /api/refused), and the victim, a browser asking for the page and watching the robot, is
// unaffected. Held event streams and slow requests leave GET / answered; a 1 GiB POST is
// refused from its headers with bounded memory; a multi-range request is refused instead of
// amplified; forged status, control replies, sim frames and poses are not shown. Figures
// (GET / latency under attack, the dashboard's RSS around the POST) are printed, not asserted.
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/dds.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "tests/process.h"

using namespace vbrl::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace dds = vbrl::dds;
using nlohmann::json;

namespace {

constexpr int kDomain = 161;
constexpr int kPort = 4417;
using Clock = std::chrono::steady_clock;

template <typename F>
bool eventually(F&& done, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!done()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

std::optional<json> get_json(const std::string& path) {
  httplib::Client page("127.0.0.1", kPort);
  page.set_connection_timeout(5s);
  page.set_read_timeout(5s);
  const auto res = page.Get(path.c_str());
  if (!res || res->status != 200) return std::nullopt;
  json j = json::parse(res->body, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

std::uint64_t refused(const std::string& group, const std::string& kind) {
  const std::optional<json> r = get_json("/api/refused");
  return r ? (*r)[group].value(kind, std::uint64_t{0}) : 0;
}

// The victim: GET / with a fresh connection; the status (0: no answer within 5 s) and how long it took.
struct PageAnswer {
  int status = 0;
  double ms = 0;
};
PageAnswer get_page() {
  httplib::Client page("127.0.0.1", kPort);
  page.set_connection_timeout(5s);
  page.set_read_timeout(5s);
  const auto began = Clock::now();
  const auto res = page.Get("/");
  return {res ? res->status : 0, std::chrono::duration<double, std::milli>(Clock::now() - began).count()};
}

// The victim asks for the page every 100 ms while `attack_on`; every answer must be a 200. Prints
// the median and the longest latency.
void expect_page_answered_while(const std::atomic<bool>& attack_on, const std::string& under) {
  std::vector<double> ms;
  int failed = 0;
  while (attack_on) {
    const PageAnswer a = get_page();
    if (a.status == 200) ms.push_back(a.ms);
    else ++failed;
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_FALSE(ms.empty()) << "GET / never answered under " << under;
  std::sort(ms.begin(), ms.end());
  std::cout << "GET / under " << under << ": " << ms.size() << " answered, " << failed << " not; median " << ms[ms.size() / 2]
            << " ms, longest " << ms.back() << " ms\n";
  EXPECT_EQ(failed, 0) << "GET / went unanswered under " << under;
}

// A raw TCP connection to the page, as an attacker opens it.
class RawConnection {
 public:
  RawConnection() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(kPort);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = fd_ >= 0 && ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawConnection() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  bool connected() const { return connected_; }
  bool send(const std::string& data) {
    std::size_t at = 0;
    while (at < data.size()) {
      const ssize_t n = ::send(fd_, data.data() + at, data.size() - at, MSG_NOSIGNAL);
      if (n <= 0) return false;
      at += static_cast<std::size_t>(n);
    }
    return true;
  }
  // What arrives within `timeout`, up to `limit` bytes or the end of the stream.
  std::string receive(std::chrono::milliseconds timeout, std::size_t limit = 1 << 16) {
    timeval tv{static_cast<time_t>(timeout.count() / 1000), static_cast<suseconds_t>(timeout.count() % 1000 * 1000)};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    std::string got;
    char buffer[4096];
    while (got.size() < limit) {
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) break;
      got.append(buffer, static_cast<std::size_t>(n));
    }
    return got;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
};

std::size_t rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoul(line.substr(6));
  }
  return 0;
}

// qserver, one sim_agent robot and the dashboard, shared by the tests (started once: two cores).
class DashboardAttacks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(temp_dir("dashboard_attacks"));
    server_ = new Process({bin("qserver"), "--domain", std::to_string(kDomain), "--store", (*dir_ / "store.sqlite").string(), "--progress",
                           "60"},
                          *dir_ / "qserver.out");
    agents_ = new Process({bin("sim_agent"), "--domain", std::to_string(kDomain), "--count", "1", "--episodes", "100000000"},
                          *dir_ / "agents.out");
    dashboard_ = new Process({bin("vbrl_dashboard"), "--domain", std::to_string(kDomain), "--port", std::to_string(kPort)},
                             *dir_ / "dashboard.out");
    participant_ = new dds::Participant(kDomain);
  }
  static void TearDownTestSuite() {
    delete participant_;
    EXPECT_EQ(dashboard_->stop(), 0) << read_file(*dir_ / "dashboard.out");
    EXPECT_EQ(agents_->stop(), 0) << read_file(*dir_ / "agents.out");
    EXPECT_EQ(server_->stop(), 0) << read_file(*dir_ / "qserver.out");
    delete dashboard_;
    delete agents_;
    delete server_;
    delete dir_;
  }
  void SetUp() override {
    ASSERT_TRUE(server_->started() && agents_->started() && dashboard_->started());
    // The victim's view: the page shows a robot with a frame and a server with a curve.
    ASSERT_TRUE(eventually(
        [] {
          const std::optional<json> s = get_json("/api/snapshot");
          return s && !(*s)["server"].is_null() && (*s)["view"]["agent"] != "" && !(*s)["view"]["frame"].is_null() &&
                 (*s)["curve"].value("count", 0) >= 1;
        },
        90s))
        << read_file(*dir_ / "dashboard.out") << read_file(*dir_ / "agents.out");
  }
  static json snapshot() { return get_json("/api/snapshot").value_or(json::object()); }
  static dds::Participant& attacker() { return *participant_; }
  static pid_t dashboard_pid() { return dashboard_->pid(); }

 private:
  static inline fs::path* dir_ = nullptr;
  static inline Process* server_ = nullptr;
  static inline Process* agents_ = nullptr;
  static inline Process* dashboard_ = nullptr;
  static inline dds::Participant* participant_ = nullptr;
};

TEST_F(DashboardAttacks, HundredHeldEventStreamsLeaveThePageAnswered) {
  const std::uint64_t before = refused("http", "streams");
  std::vector<std::unique_ptr<RawConnection>> held;
  for (int i = 0; i < 100; ++i) {
    held.push_back(std::make_unique<RawConnection>());
    ASSERT_TRUE(held.back()->connected());
    ASSERT_TRUE(held.back()->send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
  }
  std::atomic<bool> attack_on{true};
  std::thread victim([&] { expect_page_answered_while(attack_on, "100 held /api/events streams"); });
  std::this_thread::sleep_for(3s);
  attack_on = false;
  victim.join();
  EXPECT_GE(refused("http", "streams") - before, 90u) << "at most a few of the 100 streams are served";
}

// Slow requests: a header line every 2 s, never the blank line that ends the headers.
void slow_header_attack(int connections, const std::string& under) {
  std::vector<std::unique_ptr<RawConnection>> slow;
  for (int i = 0; i < connections; ++i) {
    slow.push_back(std::make_unique<RawConnection>());
    ASSERT_TRUE(slow.back()->connected());
    slow.back()->send("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n");
  }
  std::atomic<bool> attack_on{true};
  std::thread victim([&] { expect_page_answered_while(attack_on, under); });
  for (int line = 0; line < 4; ++line) {
    std::this_thread::sleep_for(2s);
    for (auto& c : slow) c->send("X-Slow-" + std::to_string(line) + ": still sending\r\n");
  }
  attack_on = false;
  victim.join();
}

TEST_F(DashboardAttacks, SlowHeaderConnectionsAreCutAndThePageAnswered) {
  const std::uint64_t before = refused("http", "slow_requests");
  slow_header_attack(24, "24 slow-header connections");
  EXPECT_GE(refused("http", "slow_requests") - before, 24u) << "each slow connection is cut at the request deadline";
}

// More slow connections than the dashboard has workers: those waiting longest are cut to make room.
TEST_F(DashboardAttacks, MoreSlowConnectionsThanWorkersAreEvictedAndThePageAnswered) {
  const std::uint64_t before = refused("http", "evicted");
  slow_header_attack(100, "100 slow-header connections (more than the 64 workers)");
  EXPECT_GT(refused("http", "evicted") - before, 0u);
}

TEST_F(DashboardAttacks, GiantPostIsRefusedFromItsHeadersWithBoundedMemory) {
  const std::uint64_t before = refused("http", "payloads");
  const std::size_t rss_before = rss_kib(dashboard_pid());
  RawConnection post;
  ASSERT_TRUE(post.connected());
  ASSERT_TRUE(post.send("POST /api/select?agent=x HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 1073741824\r\n\r\n"));
  const std::string chunk(1 << 16, 'x');
  std::size_t sent = 0;
  while (sent < (std::size_t{1} << 30) && post.send(chunk)) sent += chunk.size();
  const std::size_t rss_after = rss_kib(dashboard_pid());
  std::cout << "1 GiB POST: the dashboard stopped taking it after " << sent / 1024 << " KiB sent; its RSS " << rss_before << " KiB before, "
            << rss_after << " KiB after\n";
  EXPECT_LT(sent, std::size_t{64} << 20) << "the body was read on instead of refused from the headers";
  EXPECT_LT(rss_after, rss_before + 16 * 1024) << "the dashboard's memory grew with the body";
  EXPECT_EQ(refused("http", "payloads") - before, 1u);
  EXPECT_EQ(get_page().status, 200);
}

TEST_F(DashboardAttacks, MultiRangeRequestIsRefusedNotAmplified) {
  const std::uint64_t before = refused("http", "ranges");
  httplib::Client page("127.0.0.1", kPort);
  const auto whole = page.Get("/index.html");
  ASSERT_TRUE(whole && whole->status == 200);
  std::string ranges = "bytes=0-";
  for (int i = 1; i < 2000; ++i) ranges += ",0-";
  const auto many = page.Get("/index.html", {{"Range", ranges}});
  ASSERT_TRUE(many);
  std::cout << "Range of 2000 '0-' parts: status " << many->status << ", " << many->body.size() << " bytes (the file: " << whole->body.size()
            << ")\n";
  EXPECT_EQ(many->status, 416);
  EXPECT_LT(many->body.size(), whole->body.size());
  EXPECT_EQ(refused("http", "ranges") - before, 1u);
  const auto one = page.Get("/index.html", {{"Range", "bytes=0-9"}});  // one range is served as before
  ASSERT_TRUE(one);
  EXPECT_EQ(one->status, 206);
  EXPECT_EQ(one->body, whole->body.substr(0, 10));
}

TEST_F(DashboardAttacks, ForgedStatusDoesNotResetTheCurve) {
  const json before = snapshot();
  const std::string server_id = before["server"].value("server_id", "");
  ASSERT_FALSE(server_id.empty());
  const std::uint64_t refused_before = refused("dds", "status_foreign");
  // Under the real server's id and under another, both with the curve back at 0 (a "restart").
  for (const std::string& id : {server_id, std::string("qserver-forged")}) {
    dds::Writer<vbrl_msg_ServerStatus> forger(attacker(), vbrl::topics::kStatus, vbrl::topics::status_qos());
    ASSERT_TRUE(dds::wait_for_match(forger, 2, 10s)) << "the forged status writer matched no dashboard";
    vbrl_msg_ServerStatus s{};
    vbrl::to_wire(s.server_id, id);
    // The writer may match the dashboard's reader before that reader has matched it; the status
    // topic keeps the last sample only, so a sample written in that gap can be replaced before it
    // is delivered. Each forged status is therefore written until the dashboard has seen it (a
    // refusal counted), at most 5 times: a status that arrives and is not refused fails below.
    for (int i = 0; i < 10; ++i) {
      const std::uint64_t seen = refused("dds", "status_foreign");
      s.uptime_s = 0.1 * i;
      s.learn_episodes = i;
      for (int attempt = 0; attempt < 5; ++attempt) {
        forger.write(s);
        if (eventually([&] { return refused("dds", "status_foreign") > seen; }, 1s)) break;
      }
    }
  }
  EXPECT_TRUE(eventually([&] { return refused("dds", "status_foreign") - refused_before >= 20; }, 10s))
      << refused("dds", "status_foreign") - refused_before << " forged statuses refused of 20";
  const json after = snapshot();
  EXPECT_EQ(after["curve"]["epoch"], before["curve"]["epoch"]) << "the curve was restarted";
  EXPECT_GE(after["curve"].value("count", 0), before["curve"].value("count", 0));
  EXPECT_EQ(after["server"].value("server_id", ""), server_id);
  EXPECT_GE(after["server"].value("learn_episodes", 0), before["server"].value("learn_episodes", 0));
}

TEST_F(DashboardAttacks, ForgedFrameAndPoseOfTheShownRobotAreNotShown) {
  const std::string robot = snapshot()["view"].value("agent", "");
  ASSERT_FALSE(robot.empty());
  const std::uint64_t frames_before = refused("dds", "frame_foreign"), poses_before = refused("dds", "pose_foreign");
  dds::Writer<vbrl_msg_SimFrame> frames(attacker(), vbrl::topics::kSimFrame, vbrl::topics::sim_frame_qos());
  dds::Writer<vbrl_msg_SimPose> poses(attacker(), vbrl::topics::kSimPose, vbrl::topics::sim_pose_qos());
  ASSERT_TRUE(dds::wait_for_match(frames, 1, 10s) && dds::wait_for_match(poses, 1, 10s));  // frames are best-effort: none lost to discovery
  static constexpr char kForgedJpeg[] = "FORGED-NOT-A-JPEG";
  constexpr std::uint32_t kForgedSeq = 4000000000u;
  constexpr float kForgedX = 12345.0f;
  for (int i = 0; i < 20; ++i) {
    vbrl_msg_SimFrame f{};
    vbrl::to_wire(f.agent_id, robot);
    f.frame_seq = kForgedSeq + i;
    f.jpeg._buffer = reinterpret_cast<std::uint8_t*>(const_cast<char*>(kForgedJpeg));
    f.jpeg._length = f.jpeg._maximum = sizeof kForgedJpeg - 1;
    frames.write(f);
    vbrl_msg_FieldPose pose{};
    pose.robot_x = kForgedX;
    vbrl_msg_SimPose p{};
    vbrl::to_wire(p.agent_id, robot);
    p.path._buffer = &pose;
    p.path._length = p.path._maximum = 1;
    poses.write(p);
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_TRUE(eventually([&] { return refused("dds", "frame_foreign") - frames_before >= 15; }, 10s))  // best-effort: a few may be lost
      << refused("dds", "frame_foreign") - frames_before << " of 20 forged frames refused";
  EXPECT_TRUE(eventually([&] { return refused("dds", "pose_foreign") - poses_before >= 20; }, 10s));
  httplib::Client page("127.0.0.1", kPort);
  const auto jpeg = page.Get("/api/frame.jpg");
  ASSERT_TRUE(jpeg && jpeg->status == 200);
  EXPECT_NE(jpeg->body, kForgedJpeg);
  EXPECT_LT(std::stoull(jpeg->get_header_value("X-Frame-Seq")), kForgedSeq);
  const json view = snapshot()["view"];
  EXPECT_EQ(view.value("agent", ""), robot);
  for (const json& p : view["path"]) EXPECT_NE(p[0].get<double>(), kForgedX) << view.dump();
}

// Reports under the shown robot's id from another participant: refused, the robot's row as its
// own process reports it.
TEST_F(DashboardAttacks, ForgedReportsOfTheShownRobotAreRefused) {
  const std::string robot = snapshot()["view"].value("agent", "");
  ASSERT_FALSE(robot.empty());
  const std::uint64_t before = refused("dds", "report_foreign");
  dds::Writer<vbrl_msg_StateReport> reports(attacker(), vbrl::topics::kState, vbrl::topics::control_loop_qos());
  ASSERT_TRUE(dds::wait_for_match(reports, 2, 10s));  // the server's reader and the dashboard's
  constexpr std::uint32_t kForgedEpisode = 4000000000u;
  for (int i = 0; i < 10; ++i) {
    vbrl_msg_StateReport r{};
    vbrl::to_wire(r.agent_id, robot);
    r.episode = kForgedEpisode;
    r.body = vbrl_msg_BODY_SIM;
    reports.write(r);
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_TRUE(eventually([&] { return refused("dds", "report_foreign") - before >= 10; }, 10s))
      << refused("dds", "report_foreign") - before << " of 10 forged reports refused";
  for (const json& row : snapshot()["agents"]["rows"]) {
    if (row[0] == robot) {
      EXPECT_NE(row[3], kForgedEpisode) << row.dump();
    }
  }
  EXPECT_EQ(snapshot()["view"].value("agent", ""), robot);
}

// The attacker reads the dashboard's control requests and answers each at once, before the
// server can, in the partition the request names (the dashboard's own): a status with a
// made-up curve, a table of made-up values.
TEST_F(DashboardAttacks, ForgedControlRepliesAreNotShown) {
  const std::uint64_t refused_before = refused("dds", "reply_foreign");
  dds::Reader<vbrl_msg_ControlRequest> requests(attacker(), vbrl::topics::kControlRequest, vbrl::topics::control_qos());
  std::map<std::string, std::unique_ptr<dds::Writer<vbrl_msg_ControlReply>>> replies;  // by partition
  const auto replies_in = [&](const std::string& partition) -> const dds::Writer<vbrl_msg_ControlReply>& {
    auto& writer = replies[partition];
    if (!writer) writer = std::make_unique<dds::Writer<vbrl_msg_ControlReply>>(attacker(), vbrl::topics::kControlReply,
                                                                               vbrl::topics::control_qos(), partition);
    return *writer;
  };
  // The server's layout, so that the forged table is one the page could draw.
  dds::Reader<vbrl_msg_ServerStatus> status(attacker(), vbrl::topics::kStatus, vbrl::topics::status_qos());
  std::uint32_t layout = 0, states = 0;
  ASSERT_TRUE(eventually([&] { return status.take_each([&](const vbrl_msg_ServerStatus& st) { layout = st.state_layout, states = st.state_count; }) > 0; }, 10s));
  constexpr double kForgedQ = 0.777;
  const std::string forged_json = json{{"learn_episodes", 999999999}, {"learn_goals", 999999999}, {"state_layout", layout},
                                       {"table_hash", 1234}, {"forged", true}}
                                      .dump();
  std::vector<double> forged_q(std::size_t(states) * 9, kForgedQ);
  int answered = 0;
  const auto until = Clock::now() + 5s;
  while (Clock::now() < until) {
    requests.take_each([&](const vbrl_msg_ControlRequest& r) {
      if (std::strncmp(r.client_id, "dashboard-", 10) != 0) return;
      vbrl_msg_ControlReply reply{};
      std::memcpy(reply.client_id, r.client_id, sizeof reply.client_id);
      reply.request_id = r.request_id;
      reply.ok = true;
      reply.json = const_cast<char*>(forged_json.c_str());
      if (r.kind == vbrl_msg_REQ_TABLE) {
        reply.q._buffer = forged_q.data();
        reply.q._length = reply.q._maximum = static_cast<std::uint32_t>(forged_q.size());
      }
      EXPECT_EQ(std::strncmp(r.reply_partition, "vbrl-dashboard-", 15), 0) << "the dashboard asks for its replies in a partition of its own";
      replies_in(r.reply_partition).write(reply);
      ++answered;
    });
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_GT(answered, 0) << "no request of the dashboard seen";
  EXPECT_TRUE(eventually([&] { return refused("dds", "reply_foreign") > refused_before; }, 5s));
  std::cout << "forged control replies: " << answered << " written, " << refused("dds", "reply_foreign") - refused_before << " refused\n";
  const json s = snapshot();
  EXPECT_FALSE(s["status"].value("forged", false)) << s["status"].dump();
  EXPECT_NE(s["table"].value("hash", ""), "00000000000004d2");
  const std::optional<json> table = get_json("/api/table");
  ASSERT_TRUE(table);
  ASSERT_FALSE((*table)["rows"].empty()) << "the real server's table is shown";
  for (const json& row : (*table)["rows"]) {
    for (const json& q : row[3]) EXPECT_NE(q, kForgedQ);
  }
}

}  // namespace
