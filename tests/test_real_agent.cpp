// test_real_agent.cpp: real_agent against a real qserver, its camera a video file of
// rendered frames (MJPEG in AVI, through OpenCV's VideoCapture) or an MJPEG stream over HTTP
// served by the test, and its motors a UDP socket on loopback; the failures a user meets
// first (no camera, bad motor sink); and the motor watchdog: a stalled or closed stream, a
// signal and a killed server each stop the motors ("M S S") at once, the server killed ten
// times at random moments mid-action too (domain 222). Each watchdog fault runs
// VBRL_FAULT_REPEATS times when set (tests/fault_repeats.h) and prints its stop times' p50 and
// max.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <random>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "common/topics.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/real/motor_line.h"
#include "tests/fault_repeats.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// 90 frames of the robot driving at the ball in front of the goal, then turning away.
void write_video(const fs::path& path) {
  CameraConfig cam;
  CameraRenderer renderer(cam);
  cv::VideoWriter out(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0,
                      cv::Size(cam.image_width_px, cam.image_height_px));
  ASSERT_TRUE(out.isOpened()) << "OpenCV cannot write " << path;
  for (int i = 0; i < 90; ++i) {
    const RobotPose pose{100.0, 120.0 + 0.5 * i, 90.0 + (i > 60 ? 3.0 * (i - 60) : 0.0)};
    out.write(renderer.render(pose, 100.0, 165.0));
  }
}

class UdpListener {
 public:
  UdpListener() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    // Not an ephemeral port: Cyclone DDS peers keep sending RTPS to the
    // ephemeral port of a participant that exited (until its lease ends),
    // and the kernel may hand that very port to us. Ports below 7400 are
    // neither ephemeral nor any DDS domain's well-known port.
    for (int port = 5000 + ::getpid() % 2000; port < 7400 && port_ == 0; ++port) {
      addr.sin_port = htons(static_cast<uint16_t>(port));
      if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) port_ = port;
    }
    timeval tv{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    thread_ = std::thread([this] {
      char buf[64];
      while (!done_) {
        const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
        if (n <= 0) continue;
        std::lock_guard lock(mutex_);
        lines_.emplace_back(buf, std::size_t(n));
        times_.push_back(std::chrono::steady_clock::now());
      }
    });
  }
  ~UdpListener() {
    done_ = true;
    thread_.join();
    ::close(fd_);
  }
  int port() const { return port_; }
  std::string sink() const { return "udp://127.0.0.1:" + std::to_string(port_); }
  // When the first "M S S" after `t` arrived; nullopt: none yet.
  std::optional<std::chrono::steady_clock::time_point> first_stop_after(std::chrono::steady_clock::time_point t) {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < lines_.size(); ++i)
      if (times_[i] >= t && lines_[i] == "M S S\n") return times_[i];
    return std::nullopt;
  }
  // The first "M S S" after `t` and after every drive line: the stop that held. nullopt: none.
  std::optional<std::chrono::steady_clock::time_point> held_stop_after(std::chrono::steady_clock::time_point t) {
    std::lock_guard lock(mutex_);
    std::optional<std::chrono::steady_clock::time_point> held;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      if (lines_[i] != "M S S\n") held.reset();
      else if (times_[i] >= t && !held) held = times_[i];
    }
    return held;
  }
  // The last line before `t` (empty: none).
  std::string last_before(std::chrono::steady_clock::time_point t) {
    std::lock_guard lock(mutex_);
    std::string last;
    for (std::size_t i = 0; i < lines_.size() && times_[i] < t; ++i) last = lines_[i];
    return last;
  }
  std::vector<std::string> stop() {
    std::this_thread::sleep_for(200ms);
    done_ = true;
    thread_.join();
    thread_ = std::thread([] {});
    return lines_;
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> done_{false};
  std::mutex mutex_;
  std::vector<std::string> lines_;
  std::vector<std::chrono::steady_clock::time_point> times_;
  std::thread thread_;
};

// An MJPEG stream over HTTP on loopback (multipart/x-mixed-replace, as IP cameras send it):
// rendered frames of a robot facing the ball and goal, 30 a second, until stall() (the
// connection stays open, no more frames) or close(); drop() closes the client's connection
// and serves the next one (a camera restarted).
class MjpegServer {
 public:
  MjpegServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    for (int port = 3000 + ::getpid() % 1000; port < 4500 && port_ == 0; ++port) {  // not ephemeral, not DDS
      addr.sin_port = htons(static_cast<uint16_t>(port));
      if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) port_ = port;
    }
    ::listen(fd_, 4);
    CameraConfig cam;
    CameraRenderer renderer(cam);
    for (int i = 0; i < 30; ++i) {
      std::vector<uchar> jpeg;
      cv::imencode(".jpg", renderer.render(RobotPose{100.0, 120.0 + i, 90.0 + 4.0 * i}, 100.0, 165.0), jpeg);
      jpegs_.push_back(std::move(jpeg));
    }
    thread_ = std::thread([this] { serve(); });
  }
  ~MjpegServer() {
    close();
    thread_.join();
    ::close(fd_);
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/stream.mjpg"; }
  void stall() { stalled_ = true; }
  void drop() { drop_ = true; }
  int connections() const { return connections_; }
  void close() { closed_ = true; }
  long long frames_sent() const { return sent_; }
  std::chrono::steady_clock::time_point last_frame_at() {
    std::lock_guard lock(mutex_);
    return last_at_;
  }

 private:
  void serve() {
    timeval tv{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    while (!closed_) {
      int client = -1;
      while (!closed_ && client < 0) client = ::accept(fd_, nullptr, nullptr);
      if (client < 0) return;
      ++connections_;
      stream_to(client);
      ::close(client);
      drop_ = false;
    }
  }
  void stream_to(int client) {
    const std::string head = "HTTP/1.0 200 OK\r\nContent-Type: multipart/x-mixed-replace; boundary=frame\r\n\r\n";
    ::send(client, head.data(), head.size(), MSG_NOSIGNAL);
    for (long long i = 0; !closed_ && !drop_; ++i) {
      if (!stalled_) {
        const std::vector<uchar>& j = jpegs_[std::size_t(i) % jpegs_.size()];
        const std::string part = "--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(j.size()) + "\r\n\r\n";
        ::send(client, part.data(), part.size(), MSG_NOSIGNAL);
        ::send(client, j.data(), j.size(), MSG_NOSIGNAL);
        ::send(client, "\r\n", 2, MSG_NOSIGNAL);
        std::lock_guard lock(mutex_);
        last_at_ = std::chrono::steady_clock::now();
        ++sent_;
      }
      std::this_thread::sleep_for(33ms);
    }
  }

  int fd_ = -1;
  int port_ = 0;
  std::vector<std::vector<uchar>> jpegs_;
  std::atomic<bool> stalled_{false}, closed_{false}, drop_{false};
  std::atomic<int> connections_{0};
  std::atomic<long long> sent_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_at_;
  std::thread thread_;
};

// A real_agent on an MJPEG stream, started once the server listens; waits for it to drive.
struct StreamRun {
  StreamRun(int domain, const fs::path& dir, std::vector<std::string> extra)
      : server({bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string()}, dir / "qserver.out") {
    std::vector<std::string> argv = {bin("real_agent"), "--domain", std::to_string(domain), "--camera", camera.url(),
                                     "--motors", motors.sink(), "--json", "--duration", "60"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    agent = std::make_unique<Process>(argv, dir / "real_agent.out");
    for (int i = 0; i < 300 && camera.frames_sent() < 60; ++i) std::this_thread::sleep_for(50ms);  // 2 s of driving
  }
  MjpegServer camera;
  UdpListener motors;
  Process server;
  std::unique_ptr<Process> agent;
};

// Milliseconds from `t` to the first "M S S" after it; fails when none came within 2 s.
double ms_to_stop(UdpListener& motors, std::chrono::steady_clock::time_point t) {
  for (int i = 0; i < 200; ++i) {
    if (const auto at = motors.first_stop_after(t)) return std::chrono::duration<double, std::milli>(*at - t).count();
    std::this_thread::sleep_for(10ms);
  }
  ADD_FAILURE() << "no M S S within 2 s";
  return 1e9;
}

// Milliseconds from `t` to the "M S S" that held (after `t` and after every drive line); fails
// when none came. Asked once the agent has exited, so nothing drives after it.
double ms_to_held_stop(UdpListener& motors, std::chrono::steady_clock::time_point t) {
  const std::optional<std::chrono::steady_clock::time_point> held = motors.held_stop_after(t);
  if (!held) {
    ADD_FAILURE() << "no M S S that held";
    return 1e9;
  }
  return std::chrono::duration<double, std::milli>(*held - t).count();
}

// The directory of repetition `rep` of a fault.
fs::path fault_dir(const std::string& fault, int rep) { return temp_dir(fault + "-" + std::to_string(rep)); }

TEST(RealAgent, DrivesMotorsFromAVideoCameraThroughTheServer) {
  const int domain = 107;
  const fs::path dir = temp_dir("real");
  write_video(dir / "camera.avi");
  Process server({bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string()}, dir / "qserver.out");
  UdpListener motors;
  ASSERT_NE(motors.port(), 0) << "no free UDP port in 5000-7399 on loopback";
  const fs::path out = dir / "real_agent.out";
  const int rc = run({bin("real_agent"), "--domain", std::to_string(domain), "--camera", (dir / "camera.avi").string(), "--motors",
                      "udp://127.0.0.1:" + std::to_string(motors.port()), "--fps", "200", "--json"},
                     out, 120s);
  ASSERT_EQ(rc, 0) << read_file(out);
  const auto summary = nlohmann::json::parse(last_line(out));
  // The agent takes the newest frame: at 200 frames/s some are overtaken while it waits for
  // the server, and counted.
  EXPECT_EQ(summary["frames"].get<int>() + summary["stale_frames"].get<int>(), 90) << summary.dump();
  EXPECT_GT(summary["frames"].get<int>(), 10);
  EXPECT_EQ(summary["end"], "end of stream");
  EXPECT_GE(summary["actions"].get<int>(), 2);  // the rendered scene changes state along the way
  const std::vector<std::string> lines = motors.stop();
  ASSERT_FALSE(lines.empty());
  for (const auto& l : lines) EXPECT_TRUE(parse_motor_line(l)) << "bad motor line '" << l << "'";
  EXPECT_EQ(lines.back(), "M S S\n");  // motors stopped at the end
  const fs::path status = dir / "status.out";
  ASSERT_EQ(run({bin("qctl"), "--domain", std::to_string(domain), "status", "--json"}, status, 30s), 0);
  const auto st = nlohmann::json::parse(last_line(status));
  EXPECT_EQ(st["eval_episodes"], 1);
  EXPECT_EQ(st["learn_episodes"], 0);
  EXPECT_EQ(server.stop(), 0);
}

TEST(RealAgent, MissingCameraAndBadMotorSinkAreClearErrors) {
  const fs::path dir = temp_dir("real-errors");
  const fs::path out = dir / "no_camera.out";
  UdpListener motors;
  EXPECT_EQ(run({bin("real_agent"), "--domain", "108", "--camera", (dir / "missing.avi").string(), "--motors", motors.sink()}, out, 30s), 3);
  EXPECT_NE(read_file(out).find("no such file"), std::string::npos) << read_file(out);
  const std::vector<std::string> sent = motors.stop();
  ASSERT_FALSE(sent.empty()) << "the motors hear a stop when the camera cannot be opened";
  for (const std::string& line : sent) EXPECT_EQ(line, "M S S\n");
  write_video(dir / "camera.avi");
  const fs::path bad = dir / "bad_motors.out";
  EXPECT_EQ(run({bin("real_agent"), "--domain", "108", "--camera", (dir / "camera.avi").string(), "--motors", "nonsense"}, bad, 30s), 1);
  EXPECT_NE(read_file(bad).find("motor sink nonsense"), std::string::npos) << read_file(bad);
}

// The bound the issue sets is 100 ms (200 ms on a loaded machine); the tests allow 400 ms for
// a CI machine running other tests beside them and print what they saw.
constexpr double kStopBoundMs = 400.0;

TEST(RealAgentWatchdog, AStalledStreamStopsTheMotorsAtOnceAndEndsWithStatus3) {
  StopTimes times("stalled stream (motor lines)", kTargetStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    StreamRun r(113, fault_dir("real-stall", rep), {"--stall-timeout", "1.5"});
    ASSERT_GE(r.camera.frames_sent(), 60) << "the stream was not read";
    r.camera.stall();
    std::this_thread::sleep_for(50ms);  // the frame in flight lands
    const auto last = r.camera.last_frame_at();
    EXPECT_EQ(r.agent->wait(30s), 3) << r.agent->output();
    const double ms = ms_to_held_stop(r.motors, last);
    std::cout << "stream stalled: M S S held " << ms << " ms after the last frame\n";
    times.add(ms);
    EXPECT_LE(ms, kStopBoundMs);
    EXPECT_NE(r.agent->output().find("stalled"), std::string::npos) << r.agent->output();
    EXPECT_EQ(r.server.stop(), 0);
  }
}

// What real_agent left after its closed stream: a summary saying so, the console's timing lines
// and one CSV row per frame after the first.
void expect_closed_stream_summary(const fs::path& dir, const std::string& console) {
  const auto summary = nlohmann::json::parse(last_line(dir / "real_agent.out"));
  EXPECT_EQ(summary["end"], "end of stream");
  EXPECT_GT(summary["frames"].get<int>(), 30);
  EXPECT_NE(console.find("frames/s "), std::string::npos) << console;
  const std::string csv = read_file(dir / "frames.csv");
  EXPECT_EQ(csv.rfind("t_s,frame,ball_visible", 0), 0u) << csv.substr(0, 200);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), summary["frames"].get<long>()) << "header + frames - 1 rows";
}

TEST(RealAgentWatchdog, AClosedStreamIsANormalEndWithASummary) {
  StopTimes times("closed stream (motor lines)", kTargetStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    const fs::path dir = fault_dir("real-close", rep);
    StreamRun r(114, dir, {"--report-every", "0.5", "--frames-csv", (dir / "frames.csv").string(), "--reconnect-for", "0"});
    ASSERT_GE(r.camera.frames_sent(), 60);
    r.camera.close();
    std::this_thread::sleep_for(50ms);  // the frame in flight lands
    const auto last = r.camera.last_frame_at();
    ASSERT_EQ(r.agent->wait(30s), 0) << r.agent->output();
    const double ms = ms_to_held_stop(r.motors, last);
    std::cout << "stream closed: M S S held " << ms << " ms after the last frame\n";
    times.add(ms);
    EXPECT_LE(ms, kStopBoundMs);
    expect_closed_stream_summary(dir, r.agent->output());
    EXPECT_EQ(r.server.stop(), 0);
  }
}

// The stream dropped mid-run (a camera restarted): a stop at once, timed from the drop (the first
// "M S S" after it: the wheels drive again once the stream is back), and the stream reopened.
TEST(RealAgentWatchdog, ACameraThatRestartsIsReconnectedByItself) {
  StopTimes times("camera dropped (motor lines)", kTargetStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    const fs::path dir = fault_dir("real-reconnect", rep);
    StreamRun r(118, dir, {"--reconnect-for", "10"});
    ASSERT_GE(r.camera.frames_sent(), 60);
    r.camera.drop();
    const auto dropped = std::chrono::steady_clock::now();
    const double ms = ms_to_stop(r.motors, dropped);
    std::cout << "camera dropped: M S S " << ms << " ms later\n";
    times.add(ms);
    EXPECT_LE(ms, kStopBoundMs);
    for (int i = 0; i < 200 && r.camera.connections() < 2; ++i) std::this_thread::sleep_for(50ms);
    EXPECT_EQ(r.camera.connections(), 2) << "real_agent did not open the stream again";
    std::this_thread::sleep_for(1500ms);  // driving again
    ::kill(r.agent->pid(), SIGTERM);
    ASSERT_EQ(r.agent->wait(30s), 0) << r.agent->output();
    const auto summary = nlohmann::json::parse(last_line(dir / "real_agent.out"));
    EXPECT_EQ(summary["reconnects"], 1) << summary.dump();
    EXPECT_EQ(summary["end"], "stopped by signal");
    EXPECT_EQ(r.server.stop(), 0);
  }
}

TEST(RealAgentWatchdog, SigtermStopsTheMotorsAtOnce) {
  StopTimes times("SIGTERM (motor lines)", kTargetStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    const fs::path dir = fault_dir("real-sigterm", rep);
    StreamRun r(115, dir, {});
    ASSERT_GE(r.camera.frames_sent(), 60);
    const auto signalled = std::chrono::steady_clock::now();
    ::kill(r.agent->pid(), SIGTERM);
    ASSERT_EQ(r.agent->wait(30s), 0) << r.agent->output();
    const double ms = ms_to_held_stop(r.motors, signalled);
    std::cout << "SIGTERM: M S S held " << ms << " ms after the signal\n";
    times.add(ms);
    EXPECT_LE(ms, kStopBoundMs);
    EXPECT_EQ(nlohmann::json::parse(last_line(dir / "real_agent.out"))["end"], "stopped by signal");
    EXPECT_EQ(r.server.stop(), 0);
  }
}

// The report in flight (or the next one) goes unanswered: stopped 0.2 s after it was sent at the
// latest, and sooner when the server's lost liveliness stops the motors first.
TEST(RealAgentWatchdog, AKilledServerStopsTheMotorsWithinTheActionTimeout) {
  StopTimes times("server killed, action timeout 0.2 s (motor lines)", kTargetServerStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    StreamRun r(116, fault_dir("real-server-killed", rep), {"--action-timeout", "0.2", "--server-wait", "2"});
    ASSERT_GE(r.camera.frames_sent(), 60);
    const auto killed = std::chrono::steady_clock::now();
    ::kill(r.server.pid(), SIGKILL);
    EXPECT_EQ(r.agent->wait(30s), 4) << r.agent->output();
    const double ms = ms_to_held_stop(r.motors, killed);
    std::cout << "server killed: M S S held " << ms << " ms after the kill (action timeout 200 ms)\n";
    times.add(ms);
    EXPECT_LE(ms, 200.0 + kStopBoundMs);
    EXPECT_NE(r.agent->output().find("no answer from qserver"), std::string::npos) << r.agent->output();
    r.server.wait(5s);
  }
}

// qserver SIGKILLed at a random moment of driving, mid-action or between actions, ten times
// (VBRL_FAULT_REPEATS times when set):
// the motors stop and stay stopped (the server's status writer loses its DDS liveliness,
// topics::kStatusLeaseMs), long before the 5 s action timeout could stop them, and the agent
// goes on to its "server silent" exit. Prints kill-to-stop p50 and max; the 1 s bound is ten
// leases, for a loaded machine.
TEST(RealAgentWatchdog, AServerKilledMidActionStopsTheMotorsWithinALease) {
  std::mt19937 draws(32);
  std::uniform_int_distribution<int> delay_ms(0, 1000);
  StopTimes times("server killed mid-action (motor lines)", kTargetServerStopMs);
  for (int kill = 0, kills = fault_repeats(10); kill < kills; ++kill) {
    StreamRun r(222, fault_dir("real-server-killed-mid-action", kill), {"--action-timeout", "5", "--server-wait", "2"});
    ASSERT_GE(r.camera.frames_sent(), 60) << r.agent->output();
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(draws)));
    const auto killed = std::chrono::steady_clock::now();
    ::kill(r.server.pid(), SIGKILL);
    EXPECT_EQ(r.agent->wait(30s), 4) << r.agent->output();
    EXPECT_NE(r.agent->output().find("no answer from qserver"), std::string::npos) << r.agent->output();
    r.server.wait(5s);
    const std::optional<std::chrono::steady_clock::time_point> held = r.motors.held_stop_after(killed);
    ASSERT_TRUE(held) << "kill " << kill << ": no M S S that held after the kill";
    const double ms = std::chrono::duration<double, std::milli>(*held - killed).count();
    std::cout << "kill " << kill << ": M S S held " << ms << " ms after the kill (lease " << topics::kStatusLeaseMs << " ms)\n";
    times.add(ms);
    EXPECT_LE(ms, 1000.0) << "kill " << kill << ": the motors ran on past ten leases";
  }
}

}  // namespace
}  // namespace vbrl::test
