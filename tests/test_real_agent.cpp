// test_real_agent.cpp: real_agent against a real qserver, its camera a video file of
// rendered frames (MJPEG in AVI, through OpenCV's VideoCapture) and its motors a UDP socket
// on loopback; plus the failures a user meets first (no camera, bad motor sink).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "robot_agent/camera_renderer.h"
#include "robot_agent/motor_line.h"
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
        if (n > 0) lines_.emplace_back(buf, std::size_t(n));
      }
    });
  }
  ~UdpListener() {
    done_ = true;
    thread_.join();
    ::close(fd_);
  }
  int port() const { return port_; }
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
  std::vector<std::string> lines_;
  std::thread thread_;
};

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
  EXPECT_EQ(summary["frames"], 90);
  EXPECT_EQ(summary["end"], "end of video");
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
  EXPECT_EQ(run({bin("real_agent"), "--domain", "108", "--camera", (dir / "missing.avi").string(), "--motors", "udp://127.0.0.1:9"}, out, 30s), 3);
  EXPECT_NE(read_file(out).find("no such file"), std::string::npos) << read_file(out);
  write_video(dir / "camera.avi");
  const fs::path bad = dir / "bad_motors.out";
  EXPECT_EQ(run({bin("real_agent"), "--domain", "108", "--camera", (dir / "camera.avi").string(), "--motors", "nonsense"}, bad, 30s), 1);
  EXPECT_NE(read_file(bad).find("motor sink nonsense"), std::string::npos) << read_file(bad);
}

}  // namespace
}  // namespace vbrl::test
