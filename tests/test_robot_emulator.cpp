// test_robot_emulator.cpp: robot_emulator as the robot real_agent drives. Its MJPEG stream is
// read by OpenCV's VideoCapture and the blob detector finds ball and goal in it; motor lines
// over UDP and over its pty move the robot in the ground-truth log, malformed, truncated and
// oversized ones are counted and never applied, and the wheels stop by themselves 0.2 s after
// the last line. Then the closed loop: a table learned by sim_agent through qserver on domain
// 117, real_agent on the emulator's camera and motor port, and the emulator counts goals.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <regex>
#include <sstream>

#include "common/vision/blob_detector.h"
#include "common/vision/lens_undistort.h"
#include "common/vision/scene_palette.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/emulator/camera_look.h"
#include "robot_agent/emulator/emulated_camera.h"
#include "robot_agent/emulator/field_markings.h"
#include "robot_agent/emulator/line_latency.h"
#include "robot_agent/sim/sim_body.h"
#include "robot_agent/sim/sim_world.h"
#include "tests/emulator_endpoints.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kDomain = 117;

class UdpSender {
 public:
  explicit UdpSender(int port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<uint16_t>(port));
    ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  }
  ~UdpSender() { ::close(fd_); }
  void send(const std::string& datagram) { ASSERT_EQ(::send(fd_, datagram.data(), datagram.size(), 0), ssize_t(datagram.size())); }

 private:
  int fd_;
};

struct Row {
  double t_s;
  int episode;
  double x, y, heading;
  std::string motor;
};

std::vector<Row> read_log(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() != 11) continue;
    rows.push_back({std::stod(f[0]), std::stoi(f[1]), std::stod(f[2]), std::stod(f[3]), std::stod(f[4]), f[8]});
  }
  return rows;
}

TEST(RobotEmulator, StreamsACameraAndAppliesOnlyGoodMotorLines) {
  const fs::path dir = temp_dir("emulator");
  const int http = free_port(SOCK_STREAM, 3000 + ::getpid() % 1000, 4500);
  const int udp = free_port(SOCK_DGRAM, 5000 + ::getpid() % 2000, 7400);
  ASSERT_NE(http * udp, 0) << "no free loopback ports below the ephemeral range";
  Process emulator({bin("robot_emulator"), "--difficulty", "0", "--seed", "5", "--http-port", std::to_string(http), "--udp-port",
                    std::to_string(udp), "--pty", "--log", (dir / "truth.csv").string(), "--json"},
                   dir / "emulator.out");
  const std::optional<Endpoints> at = endpoints(dir / "emulator.out");
  ASSERT_TRUE(at) << read_file(dir / "emulator.out");
  EXPECT_EQ(at->camera, "http://127.0.0.1:" + std::to_string(http) + "/stream.mjpg");
  EXPECT_EQ(at->udp_port, udp);
  ASSERT_FALSE(at->pty.empty());

  // The camera: an MJPEG stream OpenCV reads, in which the detector sees the ball and goal
  // of a d = 0 start (the ball in front of the goal, the robot facing both).
  cv::VideoCapture camera(at->camera, cv::CAP_FFMPEG);
  ASSERT_TRUE(camera.isOpened()) << "VideoCapture cannot open " << at->camera;
  cv::Mat frame;
  int read = 0;
  for (int i = 0; i < 10; ++i) read += camera.read(frame);
  EXPECT_EQ(read, 10);
  ASSERT_EQ(frame.cols, 320);
  ASSERT_EQ(frame.rows, 240);
  BlobDetector detector;
  const ImageFeatures seen = detector.detect(frame);
  EXPECT_TRUE(seen.ball.visible);
  EXPECT_TRUE(seen.goal.visible);
  camera.release();

  // Bad lines first: none may drive the wheels (their commands all have a B in them).
  UdpSender motors(udp);
  for (const std::string& bad : {std::string("M B F"), std::string("m B B\n"), std::string("M B B\r\n"), std::string("M B B\nM F F\n"),
                                 std::string(200, 'M'), std::string("M  B B\n")}) {
    motors.send(bad);
  }
  {
    const int pty = ::open(at->pty.c_str(), O_WRONLY | O_NOCTTY);
    ASSERT_GE(pty, 0) << "cannot open the emulator's pty " << at->pty;
    const std::string stream = "M B B" + std::string(100, 'x') + "\nM F F\n";  // one oversized line, one good one
    ASSERT_EQ(::write(pty, stream.data(), stream.size()), ssize_t(stream.size()));
    ::close(pty);
  }
  std::this_thread::sleep_for(300ms);  // the pty's one good line expires
  // Then drive forward for 1 s, a line every 50 ms, and go silent.
  int good = 1;
  for (int i = 0; i < 20; ++i, ++good) {
    motors.send("M F F\n");
    std::this_thread::sleep_for(50ms);
  }
  std::this_thread::sleep_for(600ms);
  ASSERT_EQ(emulator.stop(), 0) << emulator.output();
  const nlohmann::json summary = last_json_line(dir / "emulator.out");
  std::cout << "emulator summary: " << summary.dump() << "\n";
  EXPECT_EQ(summary["motor_lines_applied"], good);
  EXPECT_EQ(summary["bad_lines"], 7);
  EXPECT_GE(summary["frames_sent"].get<int>(), 10);
  EXPECT_GE(summary["watchdog_stops"].get<int>(), 1);

  const std::vector<Row> rows = read_log(dir / "truth.csv");
  ASSERT_GT(rows.size(), 30u);
  EXPECT_EQ(rows.size(), summary["frames"].get<std::size_t>());
  double moved = 0;
  for (const Row& r : rows) {
    EXPECT_EQ(r.motor.find('B'), std::string::npos) << "a bad line was applied at t = " << r.t_s << " s: " << r.motor;
    if (r.episode == rows.front().episode) moved = std::max(moved, std::hypot(r.x - rows.front().x, r.y - rows.front().y));
  }
  std::cout << "robot moved " << moved << " field units under M F F\n";
  EXPECT_GT(moved, 5.0) << "M F F lines did not move the robot";
  EXPECT_EQ(rows.back().motor, "M S S") << "the wheels did not stop 0.2 s after the last line";
}

// A raw HTTP client of the camera: connects, asks for the stream, and notes when each part's
// boundary arrives.
class StreamClient {
 public:
  explicit StreamClient(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<uint16_t>(port));
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    const std::string request = "GET /stream.mjpg HTTP/1.0\r\n\r\n";
    ::send(fd_, request.data(), request.size(), MSG_NOSIGNAL);
    timeval tv{0, 50000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    opened_ = std::chrono::steady_clock::now();
  }
  ~StreamClient() { ::close(fd_); }
  bool connected() const { return connected_; }
  // Reads for `how_long`; the arrival times of parts (seconds since the connection).
  std::vector<double> read_for(std::chrono::milliseconds how_long) {
    const auto until = std::chrono::steady_clock::now() + how_long;
    char buf[65536];
    while (std::chrono::steady_clock::now() < until) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n == 0) break;
      if (n < 0) continue;
      text_.append(buf, std::size_t(n));
      for (std::size_t at; (at = text_.find("--frame\r\n", scanned_)) != std::string::npos; scanned_ = at + 1) {
        parts_.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count());
      }
      if (text_.size() > 16) {  // keep only a tail that could hold a split boundary
        scanned_ = scanned_ > text_.size() - 16 ? scanned_ - (text_.size() - 16) : 0;
        text_.erase(0, text_.size() - 16);
      }
    }
    return parts_;
  }

 private:
  int fd_;
  bool connected_ = false;
  std::chrono::steady_clock::time_point opened_;
  std::string text_;
  std::size_t scanned_ = 0;
  std::vector<double> parts_;
};

// Faults of the camera link: half the frames dropped, each sent 100-150 ms late, none after
// 1.5 s of emulated time while the connection stays open.
TEST(RobotEmulator, CameraFaultsDropDelayAndStallFrames) {
  const fs::path dir = temp_dir("emulator-faults");
  const int http = free_port(SOCK_STREAM, 3000 + (::getpid() + 250) % 1000, 4500);
  const int udp = free_port(SOCK_DGRAM, 5000 + (::getpid() + 500) % 2000, 7400);
  ASSERT_NE(http * udp, 0);
  Process emulator({bin("robot_emulator"), "--wait-client", "--http-port", std::to_string(http), "--udp-port", std::to_string(udp),
                    "--drop-frames", "0.5", "--latency-ms", "100", "--jitter-ms", "50", "--stall-after", "1.5", "--json"},
                   dir / "emulator.out");
  ASSERT_TRUE(endpoints(dir / "emulator.out")) << read_file(dir / "emulator.out");
  StreamClient client(http);
  ASSERT_TRUE(client.connected());
  const std::vector<double> parts = client.read_for(3000ms);
  ASSERT_EQ(emulator.stop(), 0) << emulator.output();
  const nlohmann::json summary = last_json_line(dir / "emulator.out");
  std::cout << "faults: " << summary.dump() << "\nparts " << parts.size() << ", first at " << (parts.empty() ? -1 : parts.front())
            << " s, last at " << (parts.empty() ? -1 : parts.back()) << " s\n";
  // 45 frames in 1.5 s, about half of them dropped (binomial: 13..32 with odds of a billion to one).
  const int offered = 45 - summary["frames_dropped"].get<int>();
  EXPECT_GE(summary["frames_dropped"].get<int>(), 8);
  EXPECT_LE(summary["frames_dropped"].get<int>(), 37);
  EXPECT_GE(summary["frames_stalled"].get<int>(), 30);  // 1.5 s of the 3 s read
  ASSERT_FALSE(parts.empty());
  EXPECT_GE(parts.front(), 0.09) << "the first frame came before the latency";
  EXPECT_LE(parts.back(), 1.5 + 0.15 + 0.5) << "a frame came after the stall";
  EXPECT_NEAR(double(parts.size()), offered, 3.0);
}

// The whole chain on one machine: learn, then drive the emulated robot with real_agent.
TEST(RobotEmulator, RealAgentScoresOnTheEmulatorWithALearnedTable) {
  const auto began = std::chrono::steady_clock::now();
  const fs::path dir = temp_dir("emulator-loop");
  const std::string domain = std::to_string(kDomain);
  Process server({bin("qserver"), "--domain", domain, "--store", (dir / "vbrl.sqlite").string()}, dir / "qserver.out");
  const fs::path learn = dir / "learn.out";
  ASSERT_EQ(run({bin("sim_agent"), "--domain", domain, "--count", "8", "--episodes", "3000", "--seed", "1", "--json"}, learn, 120s), 0)
      << read_file(learn);
  const double learn_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::cout << "learned 3000 episodes in " << learn_s << " s: " << last_line(learn) << "\n";

  const int http = free_port(SOCK_STREAM, 3000 + (::getpid() + 500) % 1000, 4500);
  const int udp = free_port(SOCK_DGRAM, 5000 + (::getpid() + 1000) % 2000, 7400);
  ASSERT_NE(http * udp, 0);
  Process emulator({bin("robot_emulator"), "--difficulty", "0", "--seed", "7", "--episodes", "3", "--wait-client", "--http-port",
                    std::to_string(http), "--udp-port", std::to_string(udp), "--log", (dir / "truth.csv").string(), "--json"},
                   dir / "emulator.out");
  const std::optional<Endpoints> at = endpoints(dir / "emulator.out");
  ASSERT_TRUE(at) << read_file(dir / "emulator.out");
  Process agent({bin("real_agent"), "--domain", domain, "--camera", at->camera, "--motors", "udp://127.0.0.1:" + std::to_string(udp),
                 "--duration", "30", "--json"},
                dir / "real_agent.out");
  const int agent_rc = agent.wait(60s);
  EXPECT_EQ(agent_rc, 0) << agent.output();
  const int emulator_rc = emulator.stop();  // done after 3 episodes (then SIGINT finds it exited), or stopped now
  EXPECT_EQ(emulator_rc, 0) << emulator.output();
  const nlohmann::json summary = last_json_line(dir / "emulator.out");
  std::cout << "real_agent: " << last_line(dir / "real_agent.out") << "\nemulator: " << summary.dump() << "\n";
  EXPECT_GE(summary["goals"].get<int>(), 1) << "real_agent scored no goal on the emulator\n" << emulator.output();
  EXPECT_GT(summary["motor_lines_applied"].get<int>(), 10);
  EXPECT_EQ(summary["bad_lines"], 0);
  EXPECT_EQ(server.stop(), 0);
  std::cout << "closed loop took " << std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count() << " s\n";
}


// The look's parts one at a time, on synthetic frames, with noise, blur, cast and gradient off.
LookConfig plain_look() {
  LookConfig c;
  c.floor_gradient = 0;
  c.noise_sigma = 0;
  c.blur_kernel = 0;
  c.colour_shift = {0, 0, 0};
  return c;
}

// Row of the first white pixel from the top in column u (the image is white above an edge).
int edge_row(const cv::Mat& image, int u) {
  for (int v = 0; v < image.rows; ++v) {
    if (image.at<cv::Vec3b>(v, u)[0] < 128) return v;
  }
  return image.rows;
}

TEST(CameraLook, ABarrelLensBowsAStraightEdgeAwayFromTheCentre) {
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.rowRange(0, 60).setTo(cv::Scalar(255, 255, 255));  // a straight edge at v = 60, above the centre
  LookConfig straight = plain_look();
  CameraLook flat(straight, 1);
  const cv::Mat& same = flat.apply(frame);
  EXPECT_EQ(edge_row(same, 160), 60);
  EXPECT_EQ(edge_row(same, 2), 60);
  LookConfig barrel = plain_look();
  barrel.lens_k1 = -0.12;
  CameraLook bent(barrel, 1);
  const cv::Mat& out = bent.apply(frame);
  std::cout << "barrel lens: edge at row " << edge_row(out, 160) << " in the middle, " << edge_row(out, 2) << " at the side\n";
  EXPECT_GT(edge_row(out, 2), edge_row(out, 160) + 2);  // the ends come towards the centre row (120)
}

// real_agent --lens-k1 (lens_undistort.h) takes the emulator's barrel lens out: the edge the
// lens bowed is straight again, and a goal near the image's side is found where the plain
// frame has it (JPEG at quality 100, nothing else of the look).
TEST(LensUndistort, TakesTheEmulatorsBarrelLensOut) {
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.rowRange(0, 60).setTo(cv::Scalar(255, 255, 255));
  LookConfig barrel = plain_look();
  barrel.lens_k1 = -0.12;
  barrel.jpeg_quality = 100;
  CameraLook bent(barrel, 1);
  LensUndistort straighten(-0.12);
  const cv::Mat& edge = straighten.apply(bent.apply(frame));
  std::cout << "undistorted: edge at row " << edge_row(edge, 160) << " in the middle, " << edge_row(edge, 2) << " at the side\n";
  EXPECT_NEAR(edge_row(edge, 160), 60, 1);
  EXPECT_NEAR(edge_row(edge, 2), 60, 1);
  // Newton's inverse of s = r (1 - k1 r^2).
  for (double s : {0.1, 0.5, 1.0}) EXPECT_NEAR(straighten.distorted_radius(s) * (1 + 0.12 * std::pow(straighten.distorted_radius(s), 2)), s, 1e-12);
  // A goal seen whole near the image's right side, 180 away: its ends and end heights come back.
  CameraRenderer renderer(CameraConfig{});
  const RobotPose robot{100, 20, 99};
  const cv::Mat plain = renderer.render(robot, -100, -100).clone();
  BlobDetector detector;
  const BlobFeatures truth = detector.detect(plain).goal;
  ASSERT_TRUE(truth.visible);
  const cv::Mat distorted = bent.apply(plain).clone();
  const BlobFeatures lensed = detector.detect(distorted).goal, mended = detector.detect(straighten.apply(distorted)).goal;
  std::cout << "goal min_x / max_x / left / right height: plain " << truth.min_x_px << " / " << truth.max_x_px << " / "
            << truth.left_height_px << " / " << truth.right_height_px << ", lensed " << lensed.min_x_px << " / " << lensed.max_x_px
            << " / " << lensed.left_height_px << " / " << lensed.right_height_px << ", undistorted " << mended.min_x_px << " / "
            << mended.max_x_px << " / " << mended.left_height_px << " / " << mended.right_height_px << "\n";
  const double lensed_error = std::abs(lensed.min_x_px - truth.min_x_px) + std::abs(lensed.max_x_px - truth.max_x_px);
  const double mended_error = std::abs(mended.min_x_px - truth.min_x_px) + std::abs(mended.max_x_px - truth.max_x_px);
  EXPECT_GT(lensed_error, 3.0);  // the lens does move the goal's ends
  EXPECT_LE(mended_error, 2.0);
  EXPECT_NEAR(mended.left_height_px, truth.left_height_px, 1.5);
  EXPECT_NEAR(mended.right_height_px, truth.right_height_px, 1.5);
  EXPECT_THROW(LensUndistort(0.5), std::invalid_argument);
}

TEST(CameraLook, DimLightAndAVignetteDarkenTheCornersMost) {
  const cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
  LookConfig room = plain_look();
  room.light_gain = 0.7;
  room.vignette = 0.35;
  CameraLook look(room, 1);
  const cv::Mat& out = look.apply(grey);
  const int centre = out.at<cv::Vec3b>(120, 160)[1], corner = out.at<cv::Vec3b>(0, 0)[1];
  EXPECT_NEAR(centre, 200 * 0.7, 2);
  EXPECT_NEAR(corner, 200 * 0.7 * (1 - 0.35), 3);
}

// The simulator's robot seen through the emulator's camera (SimRobotConfig::look, what
// learn_in_process --eval-look uses): the same episode seed gives the same frames; the hard
// look's frames differ from the drawn ones but still show the ball and goal; the robot
// emulator's stream is the same camera (EmulatedCamera::jpeg decodes to what the look gives).
TEST(EmulatedCameraLook, ASimulatedRobotSeesThroughTheEmulatorsCameraReproducibly) {
  SimRobotConfig drawn;
  drawn.vision = VisionMode::kRender;
  SimRobotConfig hard = drawn;
  hard.look = emulated_camera_look(drawn.camera, hard_camera(), 0.0);
  const StartConfig start{RobotPose{100.0, 100.0, 90.0}, 100.0, 130.0};  // ball and goal ahead
  SimBody plain(drawn), one(hard), two(hard), other(hard);
  const Sight p = plain.reset(start, 5), a = one.reset(start, 5), b = two.reset(start, 5), c = other.reset(start, 6);
  ASSERT_TRUE(p.features.ball.visible && p.features.goal.visible);
  ASSERT_TRUE(a.features.ball.visible && a.features.goal.visible);
  EXPECT_EQ(a.features.ball.area_px2, b.features.ball.area_px2);
  EXPECT_EQ(a.features.goal.left_height_px, b.features.goal.left_height_px);
  EXPECT_NE(a.features.goal.area_px2, p.features.goal.area_px2);  // the look changed the pixels
  EXPECT_NE(a.features.goal.area_px2, c.features.goal.area_px2);  // another seed, other noise
  for (int i = 0; i < 20; ++i) {
    const WheelCommand turn = wheel_command(3);  // any action, the same for both
    const Sight x = one.primitive(turn), y = two.primitive(turn);
    EXPECT_EQ(x.features.ball.area_px2, y.features.ball.area_px2) << "primitive " << i;
    EXPECT_EQ(x.features.goal.area_px2, y.features.goal.area_px2) << "primitive " << i;
  }
  CameraRenderer renderer(drawn.camera);
  const cv::Mat& frame = renderer.render(start.robot, start.ball_x, start.ball_y);
  EmulatedCamera stream(drawn.camera, hard_camera(), 9);
  EmulatedCameraLook look(drawn.camera, hard_camera(), 9, 0.0);
  const cv::Mat decoded = cv::imdecode(stream.jpeg(frame, start.robot), cv::IMREAD_COLOR);
  EXPECT_EQ(cv::norm(decoded, look.apply(frame, start.robot), cv::NORM_INF), 0.0);
}

TEST(FieldMarkings, LinesArePaintedOnTheFloorOnlyNeverOverTheBall) {
  CameraConfig camera;
  CameraRenderer renderer(camera);
  const RobotPose robot{100, 80, 90};  // facing the goal, the half-way line 20 ahead
  const cv::Mat rendered = renderer.render(robot, 100, 110).clone();
  cv::Mat ball_before;
  cv::inRange(rendered, palette::kBall, palette::kBall, ball_before);
  FieldMarkings markings(camera);
  const cv::Mat& lined = markings.draw(rendered, robot);
  cv::Mat white, ball_after;
  cv::inRange(lined, cv::Scalar(235, 235, 235), cv::Scalar(235, 235, 235), white);
  cv::inRange(lined, palette::kBall, palette::kBall, ball_after);
  std::cout << "field lines: " << cv::countNonZero(white) << " white pixels, ball " << cv::countNonZero(ball_before) << " pixels\n";
  EXPECT_GT(cv::countNonZero(white), 200);
  EXPECT_GT(cv::countNonZero(ball_before), 100);
  EXPECT_EQ(cv::countNonZero(ball_after), cv::countNonZero(ball_before));
}

TEST(EmulatedWheels, UnequalWheelErrorsMakeTheRobotDriftAsTheKinematicsSay) {
  PhysicsConfig physics;
  physics.left_wheel_gain = 0.95;
  physics.right_wheel_gain = 1.05;
  SimWorld world(physics);
  world.reset({{100, 60, 90}, 20, 20});  // ball out of the way
  for (int i = 0; i < 30; ++i) world.step({MotorCommand::kForward, MotorCommand::kForward});
  // omega = (v_r - v_l) / track = (31.5 - 28.5) / 16 rad/s, for 1 s: 10.74 degrees to the left.
  EXPECT_NEAR(world.robot().heading_deg - 90.0, 3.0 / 16.0 * 180.0 / 3.14159265358979, 0.01);
}

TEST(LineLatency, TimesTheFirstLineAfterEachFrameAndCountsFramesLeftUnanswered) {
  LineLatency latency;
  const auto t0 = LineLatency::Clock::now();
  using std::chrono::microseconds;
  latency.line_received(t0);  // before any frame: nothing to time
  for (int i = 0; i < 100; ++i) {
    const auto sent = t0 + std::chrono::milliseconds(10 * i);
    latency.frame_sent(sent);
    if (i % 10 == 9) continue;  // every tenth frame gets no line before the next one
    latency.line_received(sent + microseconds(1000 + 10 * i));
    latency.line_received(sent + microseconds(5000));  // a repeat: not a new answer
  }
  const LineLatency::Figures f = latency.figures();
  EXPECT_EQ(f.answered, 90);
  EXPECT_EQ(f.unanswered, 9);  // the last frame is still pending, not yet unanswered
  EXPECT_NEAR(f.p50_ms, 1.0 + 0.01 * 49, 0.011);  // the 45th of 90 latencies 1.00, 1.01, ... (i = 0..98, no i % 10 == 9)
  EXPECT_NEAR(f.max_ms, 1.98, 1e-9);
}

}  // namespace
}  // namespace vbrl::test
